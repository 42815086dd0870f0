#include "sim/truth_recorder.h"

#include <cmath>

namespace navbench::sim {

BoardThermal::BoardThermal(const PhysicsSpec& spec)
    : ambient_(spec.ambient), tau_s_(spec.thermal_time_constant_s), temperature_degC_(spec.temperature_degC) {}

double BoardThermal::at(double t_s) {
  if (ambient_.empty()) return temperature_degC_;
  temperature_degC_ += (ambient(t_s) - temperature_degC_) * (1.0 - std::exp(-(t_s - last_s_) / tau_s_));
  last_s_ = t_s;
  return temperature_degC_;
}

double BoardThermal::ambient(double t_s) const {
  if (t_s <= ambient_.front().t_s) return ambient_.front().degC;
  for (std::size_t i = 1; i < ambient_.size(); ++i)
    if (t_s <= ambient_[i].t_s) {
      const double u = (t_s - ambient_[i - 1].t_s) / (ambient_[i].t_s - ambient_[i - 1].t_s);
      return ambient_[i - 1].degC + u * (ambient_[i].degC - ambient_[i - 1].degC);
    }
  return ambient_.back().degC;
}

TruthRecorder::TruthRecorder(const PhysicsSpec& spec)
    : thermal_(spec), z0_m_(spec.path.start.z()), floor_height_m_(spec.floor_height_m) {}

void TruthRecorder::complete(TruthSample& out, bool stationary, double path_speed_mps) {
  const double t_s = to_seconds(out.t_ns);
  out.temperature_degC = thermal_.at(t_s);
  out.stationary = stationary;
  if (out.t_ns > 0) distance_m_ += 0.5 * (speed_mps_ + path_speed_mps) * (t_s - last_s_);
  speed_mps_ = path_speed_mps;
  last_s_ = t_s;
  out.distance_m = distance_m_;
  out.floor = static_cast<int>(std::lround((out.p_n.z() - z0_m_) / floor_height_m_));
}

}  // namespace navbench::sim
