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
// Matrices are stored in single precision and only as far as they are not known: the
// covariance's lower triangle, the transition's dense rows and its diagonal below them. With
// the nominal state that is 3.9 kB an epoch, 140 MB for an hour at 10 Hz, so an hour fits in
// one of checkpointed_smoother.h's 256 MB segments (as two dense matrices, 8.5 kB an epoch,
// it did not, and the filter ran twice over it); that file bounds the memory for recordings
// of any length.
#include <array>
#include <optional>
#include <vector>

#include "estimator/ins/nav_state.h"
#include "estimator/ins/strapdown.h"

namespace navbench::estimator::ins {

// A symmetric covariance in single precision: its lower triangle, column by column.
class PackedCovarianceF {
 public:
  PackedCovarianceF() { values_.fill(0.0f); }
  explicit PackedCovarianceF(const ErrorCov& P);
  ErrorCov unpacked() const;  // both triangles, from the lower one
  Mat3 block3(int at) const;  // the 3 x 3 block on the diagonal from state `at`, without unpacking the rest

 private:
  // where column c's lower part (rows c and below) starts
  static constexpr std::size_t column_start(int c) { return static_cast<std::size_t>(c * kStates - c * (c - 1) / 2); }
  std::array<float, kStates * (kStates + 1) / 2> values_;
};

// A transition built by accumulate_transition in single precision: its dense first rows and
// the diagonal of the rest (which has nothing off its diagonal; strapdown.h).
class TransitionF {
 public:
  TransitionF() : TransitionF(ErrorCov::Identity()) {}
  explicit TransitionF(const ErrorCov& Phi);
  ErrorCov unpacked() const;

 private:
  Eigen::Matrix<float, kTransitionDenseRows, kStates> dense_;
  Eigen::Matrix<float, kStates - kTransitionDenseRows, 1> diagonal_;
};

struct Epoch {
  std::size_t sample = 0;   // the IMU sample the epoch is at
  NominalState x;           // after the epoch's updates
  PackedCovarianceF P;      // after them
  TransitionF Phi;          // from the previous epoch to this one (identity at the first)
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
