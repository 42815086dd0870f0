#pragma once
// The error-state Kalman update, shared by every measurement model: innovation test, gain,
// covariance (P - K S K^T, symmetrised), and the correction folded
// into the nominal state (the error is reset to zero; the reset's own Jacobian is identity
// to first order and left out, as in most navigation filters).
#include "estimator/ins/measurement.h"

namespace navbench::estimator::ins {

struct UpdateResult {
  bool accepted = false;
  double nis = 0.0;      // normalised innovation squared r^T S^-1 r (1)
  ErrorVec correction = ErrorVec::Zero();
};

// Rejects the measurement (and changes nothing) when its NIS exceeds gate_nis; gate_nis <= 0
// accepts everything.
UpdateResult kalman_update(NominalState& x, ErrorCov& P, const Measurement& m, double gate_nis);

// The iterated update (Gauss-Newton on the measurement; Bell and Cathey, IEEE TAC 38(2),
// 1993) for a measurement far from linear over the state's uncertainty: the magnetometer
// while the heading is still tens of degrees off. model(x) builds the measurement at x;
// the gate is tested at the prior state.
template <class Model>
UpdateResult iterated_kalman_update(NominalState& x, ErrorCov& P, const Model& model, double gate_nis, int iterations);

// The chi-square value a fraction `probability` of NIS draws stays under, for `dof` degrees of
// freedom (the regularised incomplete gamma function inverted by bisection, to 1e-10).
double chi_square_quantile(int dof, double probability);

template <class Model>
UpdateResult iterated_kalman_update(NominalState& x, ErrorCov& P, const Model& model, double gate_nis, int iterations) {
  const NominalState prior = x;
  NominalState xi = x;
  ErrorCov P_try = P;
  UpdateResult first;
  for (int i = 0; i < iterations; ++i) {
    Measurement m = model(xi);
    const ErrorVec delta = difference(xi, prior);
    m.residual += m.H * delta;  // linearised about xi, expressed from the prior
    NominalState x_try = prior;
    P_try = P;
    const UpdateResult u = kalman_update(x_try, P_try, m, i == 0 ? gate_nis : 0.0);
    if (i == 0) first = u;
    if (!u.accepted) return u;
    xi = x_try;
  }
  x = xi;
  P = P_try;
  first.correction = difference(xi, prior);
  return first;
}

}  // namespace navbench::estimator::ins
