#include "estimator/ins/strapdown.h"

#include <cmath>

namespace navbench::estimator::ins {

void propagate_nominal(NominalState& x, const ImuReading& prev, const ImuReading& next, double dt_s, const Vec3& g_n_mps2) {
  const Vec3 omega = true_rate_b(x, 0.5 * (prev.omega_b_rads + next.omega_b_rads));
  const Quat q_next = (x.q_nb * rotation_from_vector(omega * dt_s)).normalized();
  const Vec3 a_prev = x.q_nb * true_force_b(x, prev.f_b_mps2) + g_n_mps2;
  const Vec3 a_next = q_next * true_force_b(x, next.f_b_mps2) + g_n_mps2;
  const Vec3 a_mean = 0.5 * (a_prev + a_next);
  x.p_n += x.v_n * dt_s + (a_prev / 3.0 + a_next / 6.0) * dt_s * dt_s;
  x.v_n += a_mean * dt_s;
  x.q_nb = q_next;
}

void error_dynamics(const NominalState& x, const ImuReading& reading, ErrorCov& F) {
  const Mat3 R = x.q_nb.toRotationMatrix();
  const Vec3 f = true_force_b(x, reading.f_b_mps2), omega = true_rate_b(x, reading.omega_b_rads);
  const Mat3 Da = (Vec3::Ones() + x.ka_b).cwiseInverse().asDiagonal();
  const Mat3 Dg = (Vec3::Ones() + x.kg_b).cwiseInverse().asDiagonal();
  F.block<3, 3>(kP, kV) = Mat3::Identity();
  F.block<3, 3>(kV, kTh) = -skew(R * f);
  F.block<3, 3>(kV, kBa) = -R * Da;
  F.block<3, 3>(kV, kKa) = -R * Da * f.asDiagonal();
  F.block<3, 3>(kTh, kBg) = -R * Dg;
  F.block<3, 3>(kTh, kKg) = -R * Dg * omega.asDiagonal();
}

void accumulate_transition(const NominalState& x, const ImuReading& reading, double dt_s, ErrorCov& Phi) {
  const Mat3 R = x.q_nb.toRotationMatrix();
  const Vec3 f = true_force_b(x, reading.f_b_mps2), omega = true_rate_b(x, reading.omega_b_rads);
  const Mat3 RDa = R * (Vec3::Ones() + x.ka_b).cwiseInverse().asDiagonal();
  const Mat3 RDg = R * (Vec3::Ones() + x.kg_b).cwiseInverse().asDiagonal();
  // rows in the order that reads each old row before it is changed: P from V, V from theta
  Phi.middleRows<3>(kP) += dt_s * Phi.middleRows<3>(kV);
  Phi.middleRows<3>(kV) += (-dt_s * skew(R * f)) * Phi.middleRows<3>(kTh);
  // the sensor-error rows of Phi are still identity rows (their states do not move), so their
  // products are F's own blocks
  Phi.block<3, 3>(kV, kBa) -= dt_s * RDa;
  Phi.block<3, 3>(kV, kKa) -= dt_s * RDa * f.asDiagonal();
  Phi.block<3, 3>(kTh, kBg) -= dt_s * RDg;
  Phi.block<3, 3>(kTh, kKg) -= dt_s * RDg * omega.asDiagonal();
}

ErrorCov transition_times(const ErrorCov& Phi, const ErrorCov& P) {
  constexpr int kDense = kTransitionDenseRows, kRest = kStates - kDense;
  ErrorCov A;
  A.topRows<kDense>().noalias() = Phi.topRows<kDense>() * P;
  A.bottomRows<kRest>() = Phi.diagonal().tail<kRest>().asDiagonal() * P.bottomRows<kRest>();
  return A;
}

ErrorCov times_transition_transposed(const ErrorCov& A, const ErrorCov& Phi) {
  constexpr int kDense = kTransitionDenseRows, kRest = kStates - kDense;
  ErrorCov B;
  B.leftCols<kDense>().noalias() = A * Phi.topRows<kDense>().transpose();
  B.rightCols<kRest>() = A.rightCols<kRest>() * Phi.diagonal().tail<kRest>().asDiagonal();
  return B;
}

ErrorCov propagate_covariance(const ErrorCov& Phi, const ErrorCov& P) { return times_transition_transposed(transition_times(Phi, P), Phi); }

void add_process_noise(const ProcessNoise& q, double dt_s, ErrorCov& Q) {
  const auto add = [&](int at, int n, double density) {
    for (int i = at; i < at + n; ++i) Q(i, i) += density * density * dt_s;
  };
  add(kV, 3, q.accel_mps2_per_rthz);
  add(kTh, 3, q.gyro_rads_per_rthz);
  add(kBa, 3, q.accel_bias_walk);
  add(kBg, 3, q.gyro_bias_walk);
  add(kKa, 3, q.scale_walk_per_rts);
  add(kKg, 3, q.scale_walk_per_rts);
  add(kStep, 1, q.step_length_walk);
  add(kMagScale, 3, q.mag_scale_walk_per_rts);
  // a Gauss-Markov process keeps its variance: 2 sigma^2 / tau per second
  const double rate = std::sqrt(2.0 / q.gnss_error_time_s);
  add(kGnss, 2, q.gnss_error_sigma_h_m * rate);
  add(kGnss + 2, 1, q.gnss_error_sigma_v_m * rate);
}

double gnss_error_decay(const ProcessNoise& q, double dt_s) { return std::exp(-dt_s / q.gnss_error_time_s); }

}  // namespace navbench::estimator::ins
