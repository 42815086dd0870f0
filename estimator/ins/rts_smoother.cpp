#include "estimator/ins/rts_smoother.h"

#include <Eigen/Dense>

#include "estimator/ins/strapdown.h"

namespace navbench::estimator::ins {

PackedCovarianceF::PackedCovarianceF(const ErrorCov& P) {
  std::size_t i = 0;
  for (int c = 0; c < kStates; ++c)
    for (int r = c; r < kStates; ++r) values_[i++] = static_cast<float>(P(r, c));
}

ErrorCov PackedCovarianceF::unpacked() const {
  ErrorCov P;
  std::size_t i = 0;
  for (int c = 0; c < kStates; ++c)
    for (int r = c; r < kStates; ++r) P(r, c) = P(c, r) = static_cast<double>(values_[i++]);
  return P;
}

Mat3 PackedCovarianceF::block3(int at) const {
  Mat3 block;
  for (int c = 0; c < 3; ++c)
    for (int r = c; r < 3; ++r)
      block(r, c) = block(c, r) = static_cast<double>(values_[column_start(at + c) + static_cast<std::size_t>(r - c)]);
  return block;
}

TransitionF::TransitionF(const ErrorCov& Phi)
    : dense_(Phi.topRows<kTransitionDenseRows>().cast<float>()),
      diagonal_(Phi.diagonal().tail<kStates - kTransitionDenseRows>().cast<float>()) {}

ErrorCov TransitionF::unpacked() const {
  ErrorCov Phi = ErrorCov::Zero();
  Phi.topRows<kTransitionDenseRows>() = dense_.cast<double>();
  Phi.diagonal().tail<kStates - kTransitionDenseRows>() = diagonal_.cast<double>();
  return Phi;
}

namespace {

void keep(SmoothedEpoch& s, const ErrorCov& P) {
  s.P_p = P.block<3, 3>(kP, kP);
  s.P_th = P.block<3, 3>(kTh, kTh);
}

// One step back: from the smoothed error and covariance at the next epoch to this one.
void smooth_step(const Epoch& here, const Epoch& next, ErrorVec& error, ErrorCov& P_smoothed) {
  const ErrorCov P = here.P.unpacked(), Phi = next.Phi.unpacked();
  const ErrorCov PhiP = transition_times(Phi, P);
  ErrorCov P_pred = times_transition_transposed(PhiP, Phi);
  P_pred.diagonal() += next.Q_diag;
  // C = P Phi^T P_pred^-1 = (P_pred^-1 Phi P)^T, through a factorisation of the symmetric P_pred
  const Eigen::LDLT<ErrorCov> ldlt(P_pred);
  const ErrorCov C = ldlt.solve(PhiP).transpose();
  error = C * (error + next.correction);
  // the update is symmetric: one triangle of C D C^T is computed and mirrored
  const ErrorCov CD = C * (P_smoothed - P_pred);
  ErrorCov update;
  update.triangularView<Eigen::Lower>() = CD * C.transpose();
  P_smoothed = P + update.selfadjointView<Eigen::Lower>().toDenseMatrix();
}

}  // namespace

std::vector<SmoothedEpoch> rts_smooth_segment(const std::vector<Epoch>& segment, SmootherCarry& carry) {
  std::vector<SmoothedEpoch> out(segment.size());
  if (segment.empty()) return out;
  std::size_t j = segment.size() - 1;
  if (carry.next) {
    smooth_step(segment[j], *carry.next, carry.error, carry.P);
  } else {  // the recording's last epoch: the filter's own estimate is the smoothed one
    carry.error.setZero();
    carry.P = segment[j].P.unpacked();
  }
  out[j].error = carry.error;
  keep(out[j], carry.P);
  while (j-- > 0) {
    smooth_step(segment[j], segment[j + 1], carry.error, carry.P);
    out[j].error = carry.error;
    keep(out[j], carry.P);
  }
  carry.next = segment.front();
  return out;
}

std::vector<SmoothedEpoch> rts_smooth(const std::vector<Epoch>& epochs) {
  SmootherCarry carry;
  return rts_smooth_segment(epochs, carry);
}

}  // namespace navbench::estimator::ins
