#include "sim/rk4_stepper.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

namespace navbench::sim {
namespace {

// Rounding between two solutions of one 7 x 7 system, relative to the accelerations' size.
constexpr double kMismatchTolerance = 1e-8;

}  // namespace

Rk4Stepper::Rk4Stepper(const mjModel* m, mjData* d, Control control)
    : m_(m), d_(d), control_(std::move(control)),
      bare_(m->ntendon == 0 && m->nu == 0 && (m->opt.disableflags & mjDSBL_CONSTRAINT) &&
            (m->opt.disableflags & mjDSBL_PASSIVE)),
      q0_(m->nq), v0_(m->nv), q_(m->nq), v_mean_(m->nv), claimed_(m->nv) {
  for (int k = 0; k < 4; ++k) {
    v_[k].resize(m->nv);
    a_[k].resize(m->nv);
  }
}

void Rk4Stepper::evaluate() {
  // mj_step1 + mj_step2 without the integration: the same stages in the same order
  mj_fwdPosition(m_, d_);
  mj_sensorPos(m_, d_);
  mj_fwdVelocity(m_, d_);
  mj_sensorVel(m_, d_);
  const bool solved = control_(m_, d_);
  if (solved) std::copy(d_->qacc, d_->qacc + m_->nv, claimed_.begin());
  mj_fwdActuation(m_, d_);
  mj_fwdAcceleration(m_, d_);
  mj_fwdConstraint(m_, d_);
  mj_sensorAcc(m_, d_);
  if (!solved) return;
  double size = 1.0, mismatch = 0.0;
  for (int i = 0; i < m_->nv; ++i) {
    size = std::max(size, std::abs(d_->qacc[i]));
    mismatch = std::max(mismatch, std::abs(d_->qacc[i] - claimed_[static_cast<std::size_t>(i)]));
  }
  worst_mismatch_ = std::max(worst_mismatch_, mismatch);
  if (mismatch > kMismatchTolerance * size)
    throw std::logic_error(fmt::format("controller's accelerations differ from MuJoCo's forward dynamics by {:.3g} at t = {} s",
                                       mismatch, d_->time));
}

void Rk4Stepper::stage(const mjtNum* q, const mjtNum* v, double t_s) {
  std::copy(q, q + m_->nq, d_->qpos);
  std::copy(v, v + m_->nv, d_->qvel);
  d_->time = t_s;
  if (!bare_) {
    mj_fwdPosition(m_, d_);
    mj_fwdVelocity(m_, d_);
    control_(m_, d_);
    mj_fwdActuation(m_, d_);
    mj_fwdAcceleration(m_, d_);
    mj_fwdConstraint(m_, d_);
    return;
  }
  // a bare rigid-body tree (the platforms): only what qacc depends on. Kinematics, com
  // frames and composite inertia for M; com velocities and the recursive Newton-Euler bias
  // forces; then M qacc = applied - bias (no actuators, passive forces, tendons or
  // constraints to add, and qfrc_actuator stays the zero that evaluate() left)
  mj_kinematics(m_, d_);
  mj_comPos(m_, d_);
  mj_crb(m_, d_);
  mj_comVel(m_, d_);
  mj_rne(m_, d_, 0, d_->qfrc_bias);
  if (control_(m_, d_)) return;  // the controller solved it (checked by every evaluate())
  mj_factorM(m_, d_);
  mj_fwdAcceleration(m_, d_);
  std::copy(d_->qacc_smooth, d_->qacc_smooth + m_->nv, d_->qacc);
}

void Rk4Stepper::step(double h_s, double time_end_s) {
  const int nq = m_->nq, nv = m_->nv;
  const double t0 = d_->time, t_mid = t0 + 0.5 * h_s;
  std::copy(d_->qpos, d_->qpos + nq, q0_.begin());
  std::copy(d_->qvel, d_->qvel + nv, v0_.begin());
  std::copy(d_->qvel, d_->qvel + nv, v_[0].begin());
  std::copy(d_->qacc, d_->qacc + nv, a_[0].begin());
  // stages 2-4: from the start state along the previous stage's slope, by h/2, h/2, h
  const double fraction[3] = {0.5, 0.5, 1.0};
  const double time[3] = {t_mid, t_mid, time_end_s};
  for (int k = 1; k < 4; ++k) {
    const double h = fraction[k - 1] * h_s;
    std::copy(q0_.begin(), q0_.end(), q_.begin());
    mj_integratePos(m_, q_.data(), v_[k - 1].data(), h);  // correct for quaternion joints too
    for (int i = 0; i < nv; ++i) v_[k][i] = v0_[i] + h * a_[k - 1][i];
    stage(q_.data(), v_[k].data(), time[k - 1]);
    std::copy(d_->qacc, d_->qacc + nv, a_[k].begin());
  }
  for (int i = 0; i < nv; ++i) {
    v_mean_[i] = (v_[0][i] + 2.0 * v_[1][i] + 2.0 * v_[2][i] + v_[3][i]) / 6.0;
    d_->qvel[i] = v0_[i] + h_s * (a_[0][i] + 2.0 * a_[1][i] + 2.0 * a_[2][i] + a_[3][i]) / 6.0;
  }
  std::copy(q0_.begin(), q0_.end(), d_->qpos);
  mj_integratePos(m_, d_->qpos, v_mean_.data(), h_s);
  d_->time = time_end_s;
}

}  // namespace navbench::sim
