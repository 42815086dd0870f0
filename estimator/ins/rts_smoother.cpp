#include "estimator/ins/rts_smoother.h"

#include <Eigen/Dense>

namespace navbench::estimator::ins {

std::vector<SmoothedEpoch> rts_smooth(const std::vector<Epoch>& epochs) {
  std::vector<SmoothedEpoch> out(epochs.size());
  if (epochs.empty()) return out;
  out.back().P = epochs.back().P.cast<double>();
  for (std::size_t j = epochs.size() - 1; j-- > 0;) {
    const Epoch& next = epochs[j + 1];
    const ErrorCov P = epochs[j].P.cast<double>(), Phi = next.Phi.cast<double>();
    ErrorCov P_pred = Phi * P * Phi.transpose();
    P_pred.diagonal() += next.Q_diag;
    // C = P Phi^T P_pred^-1, through a factorisation of the symmetric P_pred
    const Eigen::LDLT<ErrorCov> ldlt(P_pred);
    const ErrorCov C = ldlt.solve(Phi * P).transpose();
    out[j].error = C * (out[j + 1].error + next.correction);
    out[j].P = P + C * (out[j + 1].P - P_pred) * C.transpose();
  }
  return out;
}

}  // namespace navbench::estimator::ins
