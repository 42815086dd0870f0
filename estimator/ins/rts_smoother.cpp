#include "estimator/ins/rts_smoother.h"

#include <Eigen/Dense>

#include "estimator/ins/strapdown.h"

namespace navbench::estimator::ins {
namespace {

void keep(SmoothedEpoch& s, const ErrorCov& P) {
  s.P_p = P.block<3, 3>(kP, kP);
  s.P_th = P.block<3, 3>(kTh, kTh);
}

// One step back: from the smoothed error and covariance at the next epoch to this one.
void smooth_step(const Epoch& here, const Epoch& next, ErrorVec& error, ErrorCov& P_smoothed) {
  const ErrorCov P = here.P.cast<double>(), Phi = next.Phi.cast<double>();
  ErrorCov P_pred = propagate_covariance(Phi, P);
  P_pred.diagonal() += next.Q_diag;
  // C = P Phi^T P_pred^-1, through a factorisation of the symmetric P_pred
  const Eigen::LDLT<ErrorCov> ldlt(P_pred);
  const ErrorCov C = ldlt.solve(Phi * P).transpose();
  error = C * (error + next.correction);
  P_smoothed = P + C * (P_smoothed - P_pred) * C.transpose();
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
    carry.P = segment[j].P.cast<double>();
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
