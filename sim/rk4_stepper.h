#pragma once
// The classical fourth-order Runge-Kutta method over MuJoCo's forward dynamics, with the
// controller evaluated at every stage.
//
// Why not MuJoCo's own: in 2.2.2 `mj_step2` always integrates with Euler, and `mj_RungeKutta`
// holds qfrc_applied fixed over the step. A computed-torque controller's force depends on the
// state, so holding it breaks the method's order (21 cm over 60 s at 2 ms, DESIGN.md), while
// evaluating it at each stage matches `mj_step` + `mjcb_control` exactly. The global
// `mjcb_control` is not used: each stepper owns its controller, so threads can run side by side.
//
// A computed-torque controller knows the accelerations its forces produce (it solved
// M qacc = applied - bias for them). It may return them; the three inner stages then skip
// MuJoCo's factorisation and solve of the same system (a fifth of a stage's cost), and every
// evaluate() runs MuJoCo's full forward dynamics and checks the controller's accelerations
// against them, so a controller that claims what MuJoCo would not do is caught on the first step.
#include <functional>
#include <vector>

#include <mujoco/mujoco.h>

namespace navbench::sim {

class Rk4Stepper {
 public:
  // Writes d->qfrc_applied for the state in d (positions, velocities, d->time); called after
  // the position and velocity stages (mass matrix and bias forces are current). Returns
  // true when it has also written the accelerations those forces produce into d->qacc.
  using Control = std::function<bool(const mjModel*, mjData*)>;

  Rk4Stepper(const mjModel* m, mjData* d, Control control);

  // Forward dynamics and every sensor at the state and time in d: the sensors then describe
  // d->time, and the accelerations are the first stage of the next step. Throws
  // std::logic_error when the controller's accelerations are not MuJoCo's.
  void evaluate();

  // Advances the state evaluated by the last evaluate() by h (s); d->time becomes time_end_s,
  // which the caller passes so that step times stay exact multiples of its own clock.
  void step(double h_s, double time_end_s);

  // Largest difference seen between the controller's and MuJoCo's accelerations (m/s^2 or rad/s^2).
  double worst_acceleration_mismatch() const { return worst_mismatch_; }

 private:
  // Forward dynamics without sensors at positions q, velocities v and time t; leaves qacc in d.
  void stage(const mjtNum* q, const mjtNum* v, double t_s);

  const mjModel* m_;
  mjData* d_;
  Control control_;
  bool bare_;  // a rigid-body tree without actuators, tendons, passive forces or constraints
  double worst_mismatch_ = 0.0;
  std::vector<mjtNum> q0_, v0_, q_, v_[4], a_[4], v_mean_, claimed_;
};

}  // namespace navbench::sim
