#include "common/truth_io.h"

#include <cmath>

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

void write_truth_csv(const std::filesystem::path& path, const Truth& truth) {
  std::string text = "# navbench truth: ENU position/velocity, board-to-ENU quaternion (w first),"
                     " specific force and angular rate in the board frame\n";
  text += csv_line(kTruthHeader);
  for (const auto& s : truth.samples) {
    text += csv_line({csv_number(to_seconds(s.t_ns)), csv_number(s.p_n.x()), csv_number(s.p_n.y()),
                      csv_number(s.p_n.z()), csv_number(s.v_n.x()), csv_number(s.v_n.y()),
                      csv_number(s.v_n.z()), csv_number(s.q_nb.w()), csv_number(s.q_nb.x()),
                      csv_number(s.q_nb.y()), csv_number(s.q_nb.z()), csv_number(s.f_b.x()),
                      csv_number(s.f_b.y()), csv_number(s.f_b.z()), csv_number(s.omega_b.x()),
                      csv_number(s.omega_b.y()), csv_number(s.omega_b.z()),
                      csv_number(s.temperature_degC), s.stationary ? "1" : "0", std::to_string(s.floor),
                      csv_number(s.distance_m)});
  }
  write_file_atomic(path, text);
}

void write_truth_tum(const std::filesystem::path& path, const Truth& truth) {
  std::string text = "# t x y z qx qy qz qw (ENU, board to ENU)\n";
  for (const auto& s : truth.samples) {
    text += fmt::format("{} {} {} {} {} {} {} {}\n", csv_number(to_seconds(s.t_ns)),
                        csv_number(s.p_n.x()), csv_number(s.p_n.y()), csv_number(s.p_n.z()),
                        csv_number(s.q_nb.x()), csv_number(s.q_nb.y()), csv_number(s.q_nb.z()),
                        csv_number(s.q_nb.w()));
  }
  write_file_atomic(path, text);
}

Truth read_truth_csv(const std::filesystem::path& path) {
  const CsvTable table = read_csv(path);
  std::vector<int> col;
  // distance_m came later: files without it read as 0
  for (const auto& name : kTruthHeader) col.push_back(name == "distance_m" && !table.has_column(name) ? -1 : table.column(name));
  Truth truth;
  truth.samples.reserve(table.rows.size());
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    auto at = [&](int i) { return row[static_cast<std::size_t>(col[static_cast<std::size_t>(i)])]; };
    TruthSample s;
    s.t_ns = from_seconds(at(0));
    s.p_n = {at(1), at(2), at(3)};
    s.v_n = {at(4), at(5), at(6)};
    s.q_nb = Quat(at(7), at(8), at(9), at(10)).normalized();
    s.f_b = {at(11), at(12), at(13)};
    s.omega_b = {at(14), at(15), at(16)};
    s.temperature_degC = at(17);
    s.stationary = at(18) != 0.0;
    s.floor = static_cast<int>(std::lround(at(19)));
    s.distance_m = col[20] < 0 ? 0.0 : at(20);
    if (!truth.samples.empty() && s.t_ns <= truth.samples.back().t_ns)
      throw InputError(table.file, table.row_lines[r], "t_s", "time does not increase");
    truth.samples.push_back(s);
  }
  if (truth.samples.empty()) throw InputError(table.file, 0, "", "no truth samples");
  return truth;
}

}  // namespace navbench
