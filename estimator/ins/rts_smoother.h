#pragma once
// The Rauch-Tung-Striebel fixed-interval smoother over the error-state filter's epochs
// (Rauch, Tung and Striebel, AIAA J. 3(8), 1965; in error-state form as in Groves,
// "Principles of GNSS, inertial, and multisensor integrated navigation", 2nd ed., sec 14.2).
//
// The forward filter keeps, per epoch j: the nominal state after the epoch's updates, the
// covariance after them, the transition Phi_j from the previous epoch and the process noise
// Q_j added over it, and the correction its updates folded in. Because the filter resets its
// error to zero after every update, the predicted error at epoch j+1 is zero, and the smoothed
// error relative to the predicted nominal there is e_{j+1} + correction_{j+1}. Backwards:
//   C_j = P_j Phi_{j+1}^T (Phi_{j+1} P_j Phi_{j+1}^T + Q_{j+1})^-1
//   e_j = C_j (e_{j+1} + correction_{j+1}),  P^s_j = P_j + C_j (P^s_{j+1} - P^-_{j+1}) C_j^T.
// Matrices are stored in single precision: with the nominal state about 7 kB an epoch, 250 MB
// for an hour at 10 Hz; checkpointed_smoother.h bounds that for recordings of any length.
#include <optional>
#include <vector>

#include "estimator/ins/nav_state.h"

namespace navbench::estimator::ins {

using ErrorCovF = Eigen::Matrix<float, kStates, kStates>;

struct Epoch {
  std::size_t sample = 0;   // the IMU sample the epoch is at
  NominalState x;           // after the epoch's updates
  ErrorCovF P;              // after them
  ErrorCovF Phi;            // from the previous epoch to this one (identity at the first)
  ErrorVec Q_diag = ErrorVec::Zero();  // process noise added since the previous epoch (diagonal)
  ErrorVec correction = ErrorVec::Zero();  // what this epoch's updates folded in
};

struct SmoothedEpoch {
  ErrorVec error = ErrorVec::Zero();  // smoothed error relative to the epoch's filtered nominal state
  Mat3 P_p = Mat3::Zero();            // its position covariance (m^2)
  Mat3 P_th = Mat3::Zero();           // its attitude covariance (rad^2); the full one is kept only for the recursion
};

// The backward recursion between segments: the epoch just after the segment being smoothed,
// its smoothed error and covariance. Empty (no next) before the recording's last segment.
struct SmootherCarry {
  std::optional<Epoch> next;
  ErrorVec error = ErrorVec::Zero();
  ErrorCov P = ErrorCov::Zero();
};

// Smooths consecutive epochs that end just before carry.next (or end the recording when carry
// has none), and moves carry to the segment's first epoch. Smoothing a recording segment by
// segment, last first, gives exactly what one pass over all its epochs gives.
std::vector<SmoothedEpoch> rts_smooth_segment(const std::vector<Epoch>& segment, SmootherCarry& carry);

// The whole recording as one segment.
std::vector<SmoothedEpoch> rts_smooth(const std::vector<Epoch>& epochs);

}  // namespace navbench::estimator::ins
