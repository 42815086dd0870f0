#include "common/track_io.h"

#include <charconv>
#include <iterator>
#include <optional>
#include <string>
#include <vector>
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/atomic_file.h"
#include "common/csv.h"
#include "common/error.h"

namespace navbench {
namespace {

bool has_attitude(const Track& track) {
  for (const auto& s : track.samples)
    if (!s.q_nb) return false;
  return !track.samples.empty();
}

// The covariance columns: the upper triangle of each symmetric 3 x 3 matrix, row by row.
constexpr const char* kPositionCov[6] = {"var_e_m2", "cov_en_m2", "cov_eu_m2", "var_n_m2", "cov_nu_m2", "var_u_m2"};
constexpr const char* kAttitudeCov[6] = {"var_th_e_rad2", "cov_th_en_rad2", "cov_th_eu_rad2", "var_th_n_rad2", "cov_th_nu_rad2", "var_th_u_rad2"};
constexpr int kRow[6] = {0, 0, 0, 1, 1, 2}, kCol[6] = {0, 1, 2, 1, 2, 2};

bool has_covariance(const Track& track, Boxed<Mat3> TrackSample::*member) {
  for (const auto& s : track.samples)
    if (!(s.*member)) return false;
  return !track.samples.empty();
}

Mat3 read_covariance(const CsvRowReader& csv, const std::vector<double>& row, long line, const char* const (&names)[6]) {
  Mat3 P;
  for (int i = 0; i < 6; ++i) {
    const double v = row[static_cast<std::size_t>(csv.column(names[i]))];
    if (!std::isfinite(v)) throw InputError(csv.file(), line, names[i], "not finite");
    P(kRow[i], kCol[i]) = P(kCol[i], kRow[i]) = v;
  }
  for (int i = 0; i < 3; ++i)
    if (!(P(i, i) > 0.0)) throw InputError(csv.file(), line, names[i == 0 ? 0 : i == 1 ? 3 : 5], "a variance must be > 0");
  return P;
}

void append_covariance(std::string& text, const Mat3& P) {
  for (int i = 0; i < 6; ++i) {
    text += ',';
    append_csv_number(text, P(kRow[i], kCol[i]));
  }
}

void check_sample(const std::string& file, long line, const TrackSample& s, const Track& track) {
  if (!s.p_n.allFinite()) throw InputError(file, line, "position", "not finite");
  if (!track.samples.empty() && s.t_ns <= track.samples.back().t_ns)
    throw InputError(file, line, "t", "time does not increase");
}

// Row by row: a 10.5-hour track is 2.8 M rows, read straight into its samples.
Track read_track_csv(const std::filesystem::path& path) {
  CsvRowReader csv(path);
  const int t = csv.column("t_s"), e = csv.column("p_e_m"), n = csv.column("p_n_m"), u = csv.column("p_u_m");
  const bool quat = csv.has_column("qw");
  const int qw = quat ? csv.column("qw") : -1, qx = quat ? csv.column("qx") : -1, qy = quat ? csv.column("qy") : -1,
            qz = quat ? csv.column("qz") : -1;
  const bool pos_cov = csv.has_column(kPositionCov[0]), att_cov = csv.has_column(kAttitudeCov[0]);
  Track track;
  std::vector<double> row;
  for (long line = 0; csv.next(row, line);) {
    auto at = [&](int c) { return row[static_cast<std::size_t>(c)]; };
    TrackSample s;
    s.t_ns = from_seconds(at(t));
    s.p_n = {at(e), at(n), at(u)};
    if (quat) s.q_nb = Quat(at(qw), at(qx), at(qy), at(qz)).normalized();
    if (pos_cov) s.P_p_m2 = read_covariance(csv, row, line, kPositionCov);
    if (att_cov) s.P_th_rad2 = read_covariance(csv, row, line, kAttitudeCov);
    check_sample(csv.file(), line, s, track);
    track.samples.push_back(std::move(s));
  }
  return track;
}

Track read_track_tum(const std::filesystem::path& path) {
  std::ifstream in(path);
  const std::string file = path.string();
  if (!in) throw InputError(file, 0, "", "cannot open track");
  static const char* kFields[8] = {"t", "x", "y", "z", "qx", "qy", "qz", "qw"};
  Track track;
  for_each_data_line(in, [&](long line_no, const std::string& line) {
    std::istringstream fields(line);
    double v[8];
    for (int i = 0; i < 8; ++i) {
      std::string word;
      if (!(fields >> word)) throw InputError(file, line_no, kFields[i], "value missing (TUM needs 8)");
      v[i] = parse_number(word, file, line_no, kFields[i]);
    }
    TrackSample s;
    s.t_ns = from_seconds(v[0]);
    s.p_n = {v[1], v[2], v[3]};
    s.q_nb = Quat(v[7], v[4], v[5], v[6]).normalized();
    check_sample(file, line_no, s, track);
    track.samples.push_back(s);
  });
  if (track.samples.empty()) throw InputError(file, 0, "", "no poses in track");
  return track;
}

}  // namespace

// Both writers stream through AtomicFileWriter: a 10.5 h track is 2.8 M lines, which as one
// string (and a vector of cell strings per line) cost more than the estimator's solve.
void write_track_csv(const std::filesystem::path& path, const Track& track) {
  const bool quat = has_attitude(track);
  const bool pos_cov = has_covariance(track, &TrackSample::P_p_m2), att_cov = quat && has_covariance(track, &TrackSample::P_th_rad2);
  AtomicFileWriter out(path);
  std::string& text = out.buffer();
  std::vector<std::string> header = {"t_s", "p_e_m", "p_n_m", "p_u_m"};
  if (quat) header.insert(header.end(), {"qw", "qx", "qy", "qz"});
  if (pos_cov) header.insert(header.end(), std::begin(kPositionCov), std::end(kPositionCov));
  if (att_cov) header.insert(header.end(), std::begin(kAttitudeCov), std::end(kAttitudeCov));
  text = csv_line(header);
  for (const auto& s : track.samples) {
    append_csv_number(text, to_seconds(s.t_ns));
    for (const double c : {s.p_n.x(), s.p_n.y(), s.p_n.z()}) {
      text += ',';
      append_csv_number(text, c);
    }
    if (quat)
      for (const double c : {s.q_nb->w(), s.q_nb->x(), s.q_nb->y(), s.q_nb->z()}) {
        text += ',';
        append_csv_number(text, c);
      }
    if (pos_cov) append_covariance(text, *s.P_p_m2);
    if (att_cov) append_covariance(text, *s.P_th_rad2);
    text += '\n';
    out.flush_if_full();
  }
  out.commit();
}

void write_track_tum(const std::filesystem::path& path, const Track& track) {
  // TUM requires an orientation; tracks without one are written with the identity.
  AtomicFileWriter out(path);
  std::string& text = out.buffer();
  text = "# t x y z qx qy qz qw (ENU)\n";
  for (const auto& s : track.samples) {
    const Quat q = s.q_nb.value_or(Quat::Identity());
    append_csv_number(text, to_seconds(s.t_ns));
    for (const double c : {s.p_n.x(), s.p_n.y(), s.p_n.z(), q.x(), q.y(), q.z(), q.w()}) {
      text += ' ';
      append_csv_number(text, c);
    }
    text += '\n';
    out.flush_if_full();
  }
  out.commit();
}

Track read_track(const std::filesystem::path& path) {
  Track track = path.extension() == ".csv" ? read_track_csv(path) : read_track_tum(path);
  if (track.samples.empty()) throw InputError(path.string(), 0, "", "no poses in track");
  return track;
}

}  // namespace navbench
