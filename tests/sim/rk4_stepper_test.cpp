#include "sim/rk4_stepper.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "sim/mujoco_model.h"

namespace navbench::sim {
namespace {

// A 1 kg slider on a spring that exists only in the controller: qfrc_applied = -k x - c v.
// The force depends on the state, which is what an integrator holding the control over the
// step gets wrong. Closed form: a damped oscillator.
constexpr double kOmega = 2.0 * std::numbers::pi * 3.0;  // (rad/s)
constexpr double kZeta = 0.05;                           // damping ratio (1)

ModelPtr slider() {
  return load_mjcf_string(R"(<mujoco>
  <option gravity="0 0 0"><flag contact="disable" constraint="disable"/></option>
  <worldbody><body><joint name="x" type="slide" axis="1 0 0"/>
    <geom type="box" size="0.1 0.1 0.1" mass="1"/><site name="s"/></body></worldbody>
  <sensor><accelerometer name="acc" site="s"/></sensor>
</mujoco>)",
                          "slider.xml");
}

// x(t) for x(0) = 1, v(0) = 0.
double exact_x(double t) {
  const double wd = kOmega * std::sqrt(1 - kZeta * kZeta);
  return std::exp(-kZeta * kOmega * t) * (std::cos(wd * t) + kZeta * kOmega / wd * std::sin(wd * t));
}

// Largest error in x over 2 s at step h, and the accelerometer against -k x - c v.
double worst_error(double h, double* worst_accel = nullptr) {
  const ModelPtr model = slider();
  const DataPtr data(mj_makeData(model.get()));
  mjData* d = data.get();
  d->qpos[0] = 1.0;
  Rk4Stepper stepper(model.get(), d, [](const mjModel*, mjData* dd) {
    dd->qfrc_applied[0] = -kOmega * kOmega * dd->qpos[0] - 2 * kZeta * kOmega * dd->qvel[0];
    return false;  // MuJoCo solves for the acceleration
  });
  const int acc = sensor_address(model.get(), "acc");
  double worst = 0.0;
  const int steps = static_cast<int>(std::lround(2.0 / h));
  for (int n = 0; n <= steps; ++n) {
    d->time = n * h;
    stepper.evaluate();
    worst = std::max(worst, std::abs(d->qpos[0] - exact_x(n * h)));
    if (worst_accel) {
      const double expected = -kOmega * kOmega * d->qpos[0] - 2 * kZeta * kOmega * d->qvel[0];
      *worst_accel = std::max(*worst_accel, std::abs(d->sensordata[acc] - expected));
    }
    if (n < steps) stepper.step(h, (n + 1) * h);
  }
  return worst;
}

// Fourth order: halving the step divides the error by about 16; at 10 ms on a 3 Hz
// oscillator the error is tiny. A controller held over the step would make it first order.
TEST(Rk4Stepper, IsFourthOrderWithAStateDependentController) {
  double worst_accel = 0.0;
  const double e10 = worst_error(0.01, &worst_accel), e5 = worst_error(0.005), e2 = worst_error(0.0025);
  EXPECT_LT(e10, 1e-4);
  EXPECT_NEAR(e10 / e5, 16.0, 3.0);
  EXPECT_NEAR(e5 / e2, 16.0, 3.0);
  RecordProperty("error_10ms", std::to_string(e10));
  // the sensors read at evaluate() describe the state at d->time
  EXPECT_LT(worst_accel, 1e-9);
}

// A controller may hand over the accelerations its forces produce (computed torque knows
// them); MuJoCo's forward dynamics check them at every evaluate(). One that claims the
// right ones is accepted and integrates as before; one that claims others is caught.
TEST(Rk4Stepper, ChecksTheAccelerationsAControllerClaims) {
  auto run = [](double claimed_error) {
    const ModelPtr model = slider();
    const DataPtr data(mj_makeData(model.get()));
    mjData* d = data.get();
    d->qpos[0] = 1.0;
    Rk4Stepper stepper(model.get(), d, [claimed_error](const mjModel*, mjData* dd) {
      const double force = -kOmega * kOmega * dd->qpos[0] - 2 * kZeta * kOmega * dd->qvel[0];
      dd->qfrc_applied[0] = force;
      dd->qacc[0] = force / 1.0 + claimed_error;  // the slider's mass is 1 kg
      return true;
    });
    for (int n = 0; n <= 200; ++n) {
      d->time = n * 0.01;
      stepper.evaluate();
      if (n < 200) stepper.step(0.01, (n + 1) * 0.01);
    }
    return std::abs(d->qpos[0] - exact_x(2.0));
  };
  EXPECT_LT(run(0.0), 1e-4);
  EXPECT_THROW(run(1e-3), std::logic_error);
}

}  // namespace
}  // namespace navbench::sim
