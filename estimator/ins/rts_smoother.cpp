#include "estimator/ins/rts_smoother.h"

#include <Eigen/Dense>

#include "estimator/ins/strapdown.h"

namespace navbench::estimator::ins {

std::vector<SmoothedEpoch> rts_smooth(const std::vector<Epoch>& epochs) {
  std::vector<SmoothedEpoch> out(epochs.size());
  if (epochs.empty()) return out;
  ErrorCov P_next = epochs.back().P.cast<double>();  // the smoothed covariance one epoch later
  const auto keep = [](SmoothedEpoch& s, const ErrorCov& P) {
    s.P_p = P.block<3, 3>(kP, kP);
    s.P_th = P.block<3, 3>(kTh, kTh);
  };
  keep(out.back(), P_next);
  for (std::size_t j = epochs.size() - 1; j-- > 0;) {
    const Epoch& next = epochs[j + 1];
    const ErrorCov P = epochs[j].P.cast<double>(), Phi = next.Phi.cast<double>();
    ErrorCov P_pred = propagate_covariance(Phi, P);
    P_pred.diagonal() += next.Q_diag;
    // C = P Phi^T P_pred^-1, through a factorisation of the symmetric P_pred
    const Eigen::LDLT<ErrorCov> ldlt(P_pred);
    const ErrorCov C = ldlt.solve(Phi * P).transpose();
    out[j].error = C * (out[j + 1].error + next.correction);
    P_next = P + C * (P_next - P_pred) * C.transpose();
    keep(out[j], P_next);
  }
  return out;
}

}  // namespace navbench::estimator::ins
