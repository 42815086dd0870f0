#include "estimator/imu_registry.h"

#include <optional>

#include "common/error.h"
#include "common/yaml_options.h"
#include "estimator/attitude/attitude_core.h"
#include "estimator/attitude/madgwick_reference.h"
#include "estimator/zupt/zupt_ins.h"

namespace navbench::estimator {
namespace {

// The orientation filters: one causal track sample per valid input sample; damaged samples
// are skipped.
class OrientationFilter : public ImuEstimator {
 public:
  Estimate finish() override {
    Estimate e;
    e.causal = std::move(track_);
    return e;
  }

 protected:
  void record(TimeNs t_ns, const Quat& q_nb) { track_.samples.push_back({t_ns, Vec3::Zero(), q_nb}); }

 private:
  Track track_;
};

class MadgwickEstimator final : public OrientationFilter {
 public:
  explicit MadgwickEstimator(const MadgwickOptions& options) : options_(options) {}
  void start(const ImuSession& session) override {
    if (!session.has_magnetometer) throw SolveError("Madgwick's MARG filter needs a magnetometer; this recording has none");
    filter_.emplace(options_, session.sample_rate_hz);
  }
  void feed(const ImuSample& s) override {
    if (!s.valid || !s.b_b_uT) return;
    if (!started_) {
      filter_->initialise(s.f_b_mps2, *s.b_b_uT);
      started_ = true;
    }
    filter_->update(s.omega_b_rads, s.f_b_mps2, *s.b_b_uT);
    record(s.t_ns, filter_->q_nb_enu());
  }

 private:
  MadgwickOptions options_;
  std::optional<MadgwickReference> filter_;
  bool started_ = false;
};

class AttitudeCoreEstimator final : public OrientationFilter {
 public:
  explicit AttitudeCoreEstimator(const AttitudeCoreOptions& options) : options_(options) {}
  void start(const ImuSession& session) override {
    dt_s_ = 1.0 / session.sample_rate_hz;
    core_.emplace(options_, dt_s_);
  }
  void feed(const ImuSample& s) override {
    if (!s.valid) return;
    const double dt_s = last_t_ns_ ? to_seconds(s.t_ns - *last_t_ns_) : dt_s_;
    last_t_ns_ = s.t_ns;
    core_->update(s.omega_b_rads, s.f_b_mps2, s.b_b_uT ? &*s.b_b_uT : nullptr, dt_s);
    record(s.t_ns, core_->q_nb());
  }

 private:
  AttitudeCoreOptions options_;
  std::optional<AttitudeCore> core_;
  std::optional<TimeNs> last_t_ns_;
  double dt_s_ = 0.0;
};

// The orientation filters of SI recordings (BROAD's IMU) lean on the gyro longer than the
// core's own defaults, which stay the VQF paper's heading time constant for the synthetic
// boards' noisier gyros (pdr's heading on the 10 minute walks is worse at 20 s: 13 -> 17 deg
// on walk_rectangle). Both values were chosen on the 11 shipped BROAD trials over a grid
// (mag_tau_s 9-30 s x disturbed_gain 0-1, mean total RMSE): 9 s and 0.25 gave 2.01 deg, these
// 1.58 deg. No BROAD trial is held out, so the choice was also made leaving each trial out in
// turn and scoring it with the other ten's best: a mean of 1.64 deg (docs/realdata.md).
AttitudeCoreOptions si_recording_attitude_defaults() {
  AttitudeCoreOptions opt;
  opt.mag_tau_s = 25.0;
  opt.disturbed_gain = 1.0;
  return opt;
}

}  // namespace

Estimate run_imu_estimator(ImuEstimator& estimator, const ImuRecording& recording) {
  estimator.start(recording.session);
  for (const ImuSample& s : recording.samples) estimator.feed(s);
  return estimator.finish();
}

std::vector<ImuEstimatorInfo> list_imu_estimators() {
  return {{"madgwick-reference", "Madgwick's gradient-descent AHRS as in its original C release (float, its _2bx/_2bz slip), beta 0.12", true},
          {"madgwick-corrected", "the same with the reference field as the paper has it (2bx, 2bz)", true},
          {"attitude-9d", "navbench's attitude core: gyro strapdown, accelerometer levelling in the strapdown frame, heading from the magnetometer paused while the field is disturbed, gyro bias at rest and in motion", true},
          {"attitude-6d", "the same core without the magnetometer after the first sample (heading from the gyro)", false},
          {"zupt-ins", "foot-mounted INS: strapdown, 15-state error-state Kalman filter, zero-velocity updates at stance (SHOE detector)", false}};
}

std::unique_ptr<ImuEstimator> make_imu_estimator(const std::string& name, const YAML::Node& options, const std::string& file) {
  if (name == "madgwick-reference" || name == "madgwick-corrected") {
    MadgwickOptions opt;
    opt.corrected_field = name == "madgwick-corrected";
    load_options(options, file, name, opt);
    return std::make_unique<MadgwickEstimator>(opt);
  }
  if (name == "attitude-9d" || name == "attitude-6d") {
    AttitudeCoreOptions opt = si_recording_attitude_defaults();
    opt.use_magnetometer = name == "attitude-9d";
    load_options(options, file, name, opt);
    return std::make_unique<AttitudeCoreEstimator>(opt);
  }
  if (name == "zupt-ins") {
    ZuptInsOptions opt;
    load_options(options, file, name, opt);
    return std::make_unique<ZuptIns>(opt);
  }
  std::string known;
  for (const auto& e : list_imu_estimators()) known += (known.empty() ? "" : ", ") + e.name;
  throw InputError(fmt::format("unknown IMU estimator '{}' (known: {})", name, known));
}

}  // namespace navbench::estimator
