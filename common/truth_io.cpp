#include "common/truth_io.h"

#include <cmath>
#include <iterator>
#include <optional>
#include <string>

#include "common/atomic_file.h"
#include "common/csv.h"
#include "common/error.h"

namespace navbench {
namespace {

const std::vector<std::string> kTruthHeader = {
    "t_s",          "p_e_m",        "p_n_m",        "p_u_m",           "v_e_mps",   "v_n_mps",
    "v_u_mps",      "qw",           "qx",           "qy",              "qz",        "f_x_mps2",
    "f_y_mps2",     "f_z_mps2",     "omega_x_rads", "omega_y_rads",    "omega_z_rads",
    "temperature_degC", "stationary", "floor", "distance_m"};

}  // namespace

namespace {

// truth.csv and truth.tum share eight columns: each number is formatted once (formatting is
// most of the cost of writing ten minutes of truth) and copied to the files that want it.
void write_truth(const std::filesystem::path* csv_path, const std::filesystem::path* tum_path, const Truth& truth) {
  std::optional<AtomicFileWriter> csv, tum;
  if (csv_path) {
    csv.emplace(*csv_path);
    csv->buffer() += "# navbench truth: ENU position/velocity, board-to-ENU quaternion (w first),"
                     " specific force and angular rate in the board frame\n";
    csv->buffer() += csv_line(kTruthHeader);
  }
  if (tum_path) {
    tum.emplace(*tum_path);
    tum->buffer() += "# t x y z qx qy qz qw (ENU, board to ENU)\n";
  }
  // csv order; tum takes t, x, y, z, qx, qy, qz, qw: fields 0-3, 8-10, 7
  constexpr int kTumOrder[8] = {0, 1, 2, 3, 8, 9, 10, 7};
  std::string number[18];
  for (const auto& s : truth.samples) {
    const double fields[18] = {to_seconds(s.t_ns), s.p_n.x(),     s.p_n.y(),     s.p_n.z(),     s.v_n.x(),
                               s.v_n.y(),          s.v_n.z(),     s.q_nb.w(),    s.q_nb.x(),    s.q_nb.y(),
                               s.q_nb.z(),         s.f_b.x(),     s.f_b.y(),     s.f_b.z(),     s.omega_b.x(),
                               s.omega_b.y(),      s.omega_b.z(), s.temperature_degC};
    for (int i = 0; i < 18; ++i) {
      if (!csv && i > 10) break;
      number[i].clear();
      append_csv_number(number[i], fields[i]);
    }
    if (csv) {
      std::string& text = csv->buffer();
      for (const std::string& n : number) {
        text += n;
        text += ',';
      }
      text += s.stationary ? "1," : "0,";
      text += std::to_string(s.floor);
      text += ',';
      append_csv_number(text, s.distance_m);
      text += '\n';
      csv->flush_if_full();
    }
    if (tum) {
      std::string& text = tum->buffer();
      for (int i = 0; i < 8; ++i) {
        if (i) text += ' ';
        text += number[kTumOrder[i]];
      }
      text += '\n';
      tum->flush_if_full();
    }
  }
  if (csv) csv->commit();
  if (tum) tum->commit();
}

}  // namespace

void write_truth_csv(const std::filesystem::path& path, const Truth& truth) { write_truth(&path, nullptr, truth); }

void write_truth_tum(const std::filesystem::path& path, const Truth& truth) { write_truth(nullptr, &path, truth); }

void write_truth_files(const std::filesystem::path& csv_path, const std::filesystem::path& tum_path, const Truth& truth) {
  write_truth(&csv_path, &tum_path, truth);
}

TruthCsvReader::TruthCsvReader(const std::filesystem::path& path) : reader_(path) {
  // distance_m came later: files without it read as 0
  for (const auto& name : kTruthHeader) col_.push_back(name == "distance_m" && !reader_.has_column(name) ? -1 : reader_.column(name));
}

bool TruthCsvReader::next(TruthSample& s) {
  long line = 0;
  if (!reader_.next(row_, line)) {
    if (!last_t_ns_) throw InputError(reader_.file(), 0, "", "no truth samples");
    return false;
  }
  auto at = [&](int i) { return row_[static_cast<std::size_t>(col_[static_cast<std::size_t>(i)])]; };
  // a non-finite truth value would turn every score into NaN and pass as "undefined"
  for (std::size_t i = 0; i < col_.size(); ++i)
    if (col_[i] >= 0 && !std::isfinite(at(static_cast<int>(i))))
      throw InputError(reader_.file(), line, kTruthHeader[i], "not a finite number");
  s = TruthSample{};
  s.t_ns = from_seconds(at(0));
  s.p_n = {at(1), at(2), at(3)};
  s.v_n = {at(4), at(5), at(6)};
  s.q_nb = Quat(at(7), at(8), at(9), at(10)).normalized();
  s.f_b = {at(11), at(12), at(13)};
  s.omega_b = {at(14), at(15), at(16)};
  s.temperature_degC = at(17);
  s.stationary = at(18) != 0.0;
  s.floor = static_cast<int>(std::lround(at(19)));
  s.distance_m = col_[20] < 0 ? 0.0 : at(20);
  if (last_t_ns_ && s.t_ns <= *last_t_ns_) throw InputError(reader_.file(), line, "t_s", "time does not increase");
  last_t_ns_ = s.t_ns;
  return true;
}

Truth read_truth_csv(const std::filesystem::path& path) {
  TruthCsvReader reader(path);
  Truth truth;
  for (TruthSample s; reader.next(s);) truth.samples.push_back(s);
  return truth;
}

}  // namespace navbench
