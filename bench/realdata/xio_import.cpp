#include "bench/realdata/xio_import.h"

#include <cmath>

#include <fmt/format.h>

#include "common/csv.h"
#include "common/error.h"
#include "common/frames.h"

namespace navbench::realdata {

XioWalk read_xio_walk(const std::filesystem::path& file) {
  const CsvTable table = read_csv(file);
  const int t = table.column("Time (s)");
  const int g[3] = {table.column("Gyroscope X (deg/s)"), table.column("Gyroscope Y (deg/s)"), table.column("Gyroscope Z (deg/s)")};
  const int a[3] = {table.column("Accelerometer X (g)"), table.column("Accelerometer Y (g)"), table.column("Accelerometer Z (g)")};
  XioWalk walk;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    const long line = table.row_lines[r];
    if (r > 0 && row == table.rows[r - 1]) {
      ++walk.repeated_rows;
      continue;
    }
    ImuSample s;
    const double t_s = row[static_cast<std::size_t>(t)];
    if (!std::isfinite(t_s) || t_s < 0) throw InputError(table.file, line, "Time (s)", "must be a finite time >= 0");
    s.t_ns = from_seconds(t_s);
    if (!walk.recording.samples.empty() && s.t_ns <= walk.recording.samples.back().t_ns)
      throw InputError(table.file, line, "Time (s)", fmt::format("{} s does not follow the previous row's time", t_s));
    for (int i = 0; i < 3; ++i) {
      s.omega_b_rads[i] = row[static_cast<std::size_t>(g[i])] * kRadPerDeg;
      s.f_b_mps2[i] = row[static_cast<std::size_t>(a[i])] * kStandardGravity_mps2;
    }
    if (!s.omega_b_rads.allFinite() || !s.f_b_mps2.allFinite()) throw InputError(table.file, line, "", "a value is not finite");
    walk.recording.samples.push_back(s);
  }
  if (walk.recording.samples.size() < 2) throw InputError(table.file, 0, "", "fewer than two samples");
  const double span_s = to_seconds(walk.recording.samples.back().t_ns - walk.recording.samples.front().t_ns);
  walk.recording.session = {"x-io gait", kXioCitation, static_cast<double>(walk.recording.samples.size() - 1) / span_s, false};
  return walk;
}

}  // namespace navbench::realdata
