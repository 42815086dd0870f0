#include <cmath>

#include "common/atomic_file.h"
#include "common/csv.h"
#include "common/error.h"
#include "common/orientation_truth.h"

namespace navbench {

void write_orientation_truth(const std::filesystem::path& path, const OrientationTruth& truth) {
  AtomicFileWriter out(path);
  std::string& text = out.buffer();
  text += "# navbench orientation answer key: sensor-to-ENU orientation (w first), optical position; valid_q/valid_p 0 where missing\n";
  text += csv_line({"t_s", "qw", "qx", "qy", "qz", "p_x_m", "p_y_m", "p_z_m", "scored", "valid_q", "valid_p"});
  for (const auto& s : truth.samples) {
    auto add = [&](double v) {
      append_csv_number(text, v);
      text += ',';
    };
    add(to_seconds(s.t_ns));
    const Quat q = s.q_nb.value_or(Quat(1, 0, 0, 0));
    add(q.w()), add(q.x()), add(q.y()), add(q.z());
    const Vec3 p = s.p_n_m.value_or(Vec3::Zero());
    add(p.x()), add(p.y()), add(p.z());
    text += s.scored ? "1," : "0,";
    text += s.q_nb ? "1," : "0,";
    text += s.p_n_m ? "1\n" : "0\n";
    out.flush_if_full();
  }
  out.commit();
}

OrientationTruth read_orientation_truth(const std::filesystem::path& path) {
  const CsvTable table = read_csv(path);
  const int t = table.column("t_s"), qw = table.column("qw"), qx = table.column("qx"), qy = table.column("qy"), qz = table.column("qz");
  const int px = table.column("p_x_m"), py = table.column("p_y_m"), pz = table.column("p_z_m");
  const int scored = table.column("scored"), valid_q = table.column("valid_q"), valid_p = table.column("valid_p");
  OrientationTruth truth;
  truth.samples.reserve(table.rows.size());
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    auto at = [&](int c) { return row[static_cast<std::size_t>(c)]; };
    const long line = table.row_lines[r];
    OrientationTruthSample s;
    if (!std::isfinite(at(t))) throw InputError(table.file, line, "t_s", "not a finite number");
    s.t_ns = from_seconds(at(t));
    if (!truth.samples.empty() && s.t_ns <= truth.samples.back().t_ns)
      throw InputError(table.file, line, "t_s", "times must increase");
    s.scored = at(scored) != 0.0;
    if (at(valid_q) != 0.0) {
      const Quat q(at(qw), at(qx), at(qy), at(qz));
      if (!q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > 1e-3)
        throw InputError(table.file, line, "qw", "orientation marked valid is not a unit quaternion");
      s.q_nb = q.normalized();
    }
    if (at(valid_p) != 0.0) {
      const Vec3 p(at(px), at(py), at(pz));
      if (!p.allFinite()) throw InputError(table.file, line, "p_x_m", "position marked valid is not finite");
      s.p_n_m = p;
    }
    truth.samples.push_back(s);
  }
  return truth;
}

}  // namespace navbench
