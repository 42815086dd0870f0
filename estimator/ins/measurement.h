#pragma once
// One measurement as the filter fuses it: the residual z - h(x^) at the nominal state, its
// Jacobian H = dh/d(dx) and its noise covariance R. Every *_fusion.h builds one; the
// Kalman update (kalman_update.h) is the same for all.
#include <string_view>

#include <Eigen/Core>

#include "estimator/ins/nav_state.h"

namespace navbench::estimator::ins {

struct Measurement {
  std::string_view name;
  Eigen::VectorXd residual;  // z - h(x^) (the measurement's unit)
  Eigen::MatrixXd H;         // rows x kStates
  Eigen::MatrixXd R;         // rows x rows (the measurement's unit squared)

  Measurement(std::string_view n, int rows) : name(n), residual(Eigen::VectorXd::Zero(rows)),
      H(Eigen::MatrixXd::Zero(rows, kStates)), R(Eigen::MatrixXd::Zero(rows, rows)) {}
  int rows() const { return static_cast<int>(residual.size()); }
};

}  // namespace navbench::estimator::ins
