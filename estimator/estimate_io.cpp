#include "estimator/estimate_io.h"

#include <cmath>
#include <limits>
#include <fstream>

#include <fmt/format.h>

#include "common/error.h"

namespace navbench::estimator {

const char* track_kind_name(TrackKind kind) { return kind == TrackKind::kCausal ? "causal" : "smoothed"; }
const char* bias_datum_name(BiasDatum datum) { return datum == BiasDatum::kZeroInput ? "zero_input" : "mean_input"; }

namespace {

nlohmann::ordered_json vec_json(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
// A 1-sigma the data did not bound (an axis that never moved between the known positions)
// is infinite; JSON has no infinity, so it is written as null and read back as infinity.
nlohmann::ordered_json sigma_json(double s) { return std::isfinite(s) ? nlohmann::ordered_json(s) : nlohmann::ordered_json(nullptr); }
nlohmann::ordered_json sigma_json(const Vec3& v) { return {sigma_json(v.x()), sigma_json(v.y()), sigma_json(v.z())}; }
nlohmann::ordered_json sigma_json(const Mat3& m) {
  return {sigma_json(Vec3(m.row(0))), sigma_json(Vec3(m.row(1))), sigma_json(Vec3(m.row(2)))};
}
nlohmann::ordered_json mat_json(const Mat3& m) { return {vec_json(m.row(0)), vec_json(m.row(1)), vec_json(m.row(2))}; }

nlohmann::ordered_json triad_json(const TriadCalibration& t) {
  nlohmann::ordered_json j = {{"bias_counts", vec_json(t.bias_counts)},
                              {"bias_sigma_counts", sigma_json(t.bias_sigma_counts)},
                              {"scale_si_per_count", vec_json(t.scale_si_per_count)},
                              {"scale_sigma_si_per_count", sigma_json(t.scale_sigma_si_per_count)},
                              {"bias_datum", bias_datum_name(t.datum)}};
  if (t.misalignment) j["misalignment_rad"] = mat_json(*t.misalignment);
  if (t.misalignment_sigma) j["misalignment_sigma_rad"] = sigma_json(*t.misalignment_sigma);
  return j;
}

// Reading: every error names the file and the field, e.g. estimate.json: field 'calibration.accel.bias_counts'.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}
  [[noreturn]] void fail(const std::string& field, const std::string& what) const { throw InputError(file_, 0, field, what); }

  double number(const nlohmann::json& j, const std::string& field) const {
    if (!j.is_number()) fail(field, "expected a number");
    const double x = j.get<double>();
    if (!std::isfinite(x)) fail(field, "not finite");
    return x;
  }
  Vec3 vec(const nlohmann::json& j, const std::string& field) const {
    if (!j.is_array() || j.size() != 3) fail(field, "expected [x, y, z]");
    return {number(j[0], field + "[0]"), number(j[1], field + "[1]"), number(j[2], field + "[2]")};
  }
  Mat3 mat(const nlohmann::json& j, const std::string& field, bool sigmas = false) const {
    if (!j.is_array() || j.size() != 3) fail(field, "expected three rows [[..], [..], [..]]");
    Mat3 m;
    for (int r = 0; r < 3; ++r) {
      const auto& row = j[static_cast<std::size_t>(r)];
      const std::string name = fmt::format("{}[{}]", field, r);
      m.row(r) = (sigmas ? sigma_vec(row, name) : vec(row, name)).transpose();
    }
    return m;
  }
  // A 1-sigma: a non-negative number, or null for one the data did not bound (infinity).
  double sigma(const nlohmann::json& j, const std::string& field) const {
    if (j.is_null()) return std::numeric_limits<double>::infinity();
    const double s = number(j, field);
    if (s < 0) fail(field, "a 1-sigma cannot be negative");
    return s;
  }
  Vec3 sigma_vec(const nlohmann::json& j, const std::string& field) const {
    if (!j.is_array() || j.size() != 3) fail(field, "expected [x, y, z]");
    return {sigma(j[0], field + "[0]"), sigma(j[1], field + "[1]"), sigma(j[2], field + "[2]")};
  }
  void only_keys(const nlohmann::json& j, const std::string& field, std::initializer_list<const char*> known) const {
    if (!j.is_object()) fail(field, "expected an object");
    for (const auto& [key, value] : j.items()) {
      bool ok = false;
      for (const char* k : known) ok = ok || key == k;
      if (!ok) {
        std::string list;
        for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
        fail(field.empty() ? key : field + "." + key, "unknown key (known: " + list + ")");
      }
    }
  }
  TriadCalibration triad(const nlohmann::json& j, const std::string& field) const {
    only_keys(j, field, {"bias_counts", "bias_sigma_counts", "scale_si_per_count", "scale_sigma_si_per_count", "bias_datum",
                         "misalignment_rad", "misalignment_sigma_rad"});
    TriadCalibration t;
    for (const char* required : {"bias_counts", "scale_si_per_count"})
      if (!j.contains(required)) fail(field + "." + required, "missing");
    t.bias_counts = vec(j["bias_counts"], field + ".bias_counts");
    t.scale_si_per_count = vec(j["scale_si_per_count"], field + ".scale_si_per_count");
    if (j.contains("bias_sigma_counts")) t.bias_sigma_counts = sigma_vec(j["bias_sigma_counts"], field + ".bias_sigma_counts");
    if (j.contains("scale_sigma_si_per_count"))
      t.scale_sigma_si_per_count = sigma_vec(j["scale_sigma_si_per_count"], field + ".scale_sigma_si_per_count");
    if (j.contains("bias_datum")) {
      const auto& d = j["bias_datum"];
      if (d == "zero_input") t.datum = BiasDatum::kZeroInput;
      else if (d == "mean_input") t.datum = BiasDatum::kMeanInput;
      else fail(field + ".bias_datum", "expected \"zero_input\" or \"mean_input\"");
    }
    if (j.contains("misalignment_rad")) t.misalignment = mat(j["misalignment_rad"], field + ".misalignment_rad");
    if (j.contains("misalignment_sigma_rad")) t.misalignment_sigma = mat(j["misalignment_sigma_rad"], field + ".misalignment_sigma_rad", true);
    return t;
  }

 private:
  std::string file_;
};

}  // namespace

nlohmann::ordered_json estimate_json(const Estimate& estimate) {
  nlohmann::ordered_json j;
  j["track"] = estimate.primary_track() ? nlohmann::ordered_json(track_kind_name(estimate.primary_kind())) : nlohmann::ordered_json(nullptr);
  nlohmann::ordered_json cal = nlohmann::ordered_json::object();
  const Calibration& c = estimate.calibration;
  if (c.accel) cal["accel"] = triad_json(*c.accel);
  if (c.gyro) cal["gyro"] = triad_json(*c.gyro);
  if (c.mag) cal["mag"] = triad_json(*c.mag);
  if (c.gravity_n_mps2) cal["gravity_n_mps2"] = vec_json(*c.gravity_n_mps2);
  if (c.gravity_sigma_n_mps2) cal["gravity_sigma_n_mps2"] = sigma_json(*c.gravity_sigma_n_mps2);
  j["calibration"] = cal;
  nlohmann::ordered_json d = nlohmann::ordered_json::object();
  const Diagnostics& g = estimate.diagnostics;
  if (g.iterations) d["iterations"] = *g.iterations;
  if (g.converged) d["converged"] = *g.converged;
  if (g.cost) d["cost"] = *g.cost;
  if (g.condition) d["condition"] = *g.condition;
  if (g.axis_condition) d["axis_condition"] = vec_json(*g.axis_condition);
  if (g.worst_misfit_m) d["worst_misfit_m"] = *g.worst_misfit_m;
  if (g.start_heading_deg) d["start_heading_deg"] = *g.start_heading_deg;
  j["diagnostics"] = d;
  return j;
}

EstimateFile parse_estimate_json(const nlohmann::json& j, const std::string& file) {
  const Reader r(file);
  r.only_keys(j, "", {"track", "calibration", "diagnostics"});
  EstimateFile out;
  if (j.contains("track") && !j["track"].is_null()) {
    if (j["track"] == "causal") out.primary = TrackKind::kCausal;
    else if (j["track"] == "smoothed") out.primary = TrackKind::kSmoothed;
    else r.fail("track", "expected \"causal\" or \"smoothed\"");
  }
  if (j.contains("calibration")) {
    const auto& c = j["calibration"];
    r.only_keys(c, "calibration", {"accel", "gyro", "mag", "gravity_n_mps2", "gravity_sigma_n_mps2"});
    if (c.contains("accel")) out.calibration.accel = r.triad(c["accel"], "calibration.accel");
    if (c.contains("gyro")) out.calibration.gyro = r.triad(c["gyro"], "calibration.gyro");
    if (c.contains("mag")) out.calibration.mag = r.triad(c["mag"], "calibration.mag");
    if (c.contains("gravity_n_mps2")) out.calibration.gravity_n_mps2 = r.vec(c["gravity_n_mps2"], "calibration.gravity_n_mps2");
    if (c.contains("gravity_sigma_n_mps2"))
      out.calibration.gravity_sigma_n_mps2 = r.sigma_vec(c["gravity_sigma_n_mps2"], "calibration.gravity_sigma_n_mps2");
  }
  if (j.contains("diagnostics")) {
    const auto& d = j["diagnostics"];
    r.only_keys(d, "diagnostics", {"iterations", "converged", "cost", "condition", "axis_condition", "worst_misfit_m", "start_heading_deg"});
    Diagnostics& g = out.diagnostics;
    if (d.contains("iterations")) {
      if (!d["iterations"].is_number_integer() || d["iterations"].get<long>() < 0) r.fail("diagnostics.iterations", "expected a whole number >= 0");
      g.iterations = d["iterations"].get<int>();
    }
    if (d.contains("converged")) {
      if (!d["converged"].is_boolean()) r.fail("diagnostics.converged", "expected true or false");
      g.converged = d["converged"].get<bool>();
    }
    if (d.contains("cost")) g.cost = r.number(d["cost"], "diagnostics.cost");
    if (d.contains("condition")) g.condition = r.number(d["condition"], "diagnostics.condition");
    if (d.contains("axis_condition")) g.axis_condition = r.vec(d["axis_condition"], "diagnostics.axis_condition");
    if (d.contains("worst_misfit_m")) g.worst_misfit_m = r.number(d["worst_misfit_m"], "diagnostics.worst_misfit_m");
    if (d.contains("start_heading_deg")) g.start_heading_deg = r.number(d["start_heading_deg"], "diagnostics.start_heading_deg");
  }
  return out;
}

EstimateFile read_estimate_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), 0, "", "cannot open");
  const auto j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) throw InputError(path.string(), 0, "", "not valid JSON");
  return parse_estimate_json(j, path.string());
}

}  // namespace navbench::estimator
