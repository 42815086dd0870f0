#pragma once
// What every platform's truth carries besides the board's motion: the board's temperature
// (a first-order lag behind the ambient profile), the distance the carrier has travelled
// along its path, and the storey it is on.
#include <vector>

#include "common/truth.h"
#include "sim/physics_spec.h"

namespace navbench::sim {

// The board's temperature: a first-order lag (time constant tau) behind the ambient
// profile, integrated exactly over each step; without a profile it stays at its start value.
class BoardThermal {
 public:
  explicit BoardThermal(const PhysicsSpec& spec);
  double at(double t_s);  // call with increasing times

 private:
  double ambient(double t_s) const;
  std::vector<AmbientPoint> ambient_;
  double tau_s_, temperature_degC_, last_s_ = 0.0;
};

class TruthRecorder {
 public:
  explicit TruthRecorder(const PhysicsSpec& spec);
  // Fills the sample's temperature, stationary flag, distance (the path's speed integrated
  // with the trapezoid rule) and floor; call once per sample, in time order.
  void complete(TruthSample& sample, bool stationary, double path_speed_mps);

 private:
  BoardThermal thermal_;
  double z0_m_, floor_height_m_;
  double distance_m_ = 0.0, speed_mps_ = 0.0, last_s_ = 0.0;
};

}  // namespace navbench::sim
