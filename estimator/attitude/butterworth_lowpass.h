#pragma once
// A second-order Butterworth low-pass filter on a vector, set by the time constant of its
// step response's non-oscillating part (cut-off sqrt(2) / (2 pi tau)), as the VQF paper
// parametrises its filters (Laidig and Seel, Information Fusion 91, 2023). Until tau seconds
// of input have passed it returns their mean and then starts in steady state at that mean,
// so one first sample cannot throw it off.
#include <cmath>

#include <Eigen/Core>

namespace navbench::estimator {

template <int N>
class ButterworthLowpass {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  ButterworthLowpass(double tau_s, double dt_s) : tau_s_(tau_s), dt_s_(dt_s) {
    const double fc_hz = std::sqrt(2.0) / (2.0 * 3.14159265358979323846 * tau_s);
    const double c = std::tan(3.14159265358979323846 * fc_hz * dt_s);
    const double d = c * c + std::sqrt(2.0) * c + 1.0;
    b0_ = c * c / d;
    a1_ = 2.0 * (c * c - 1.0) / d;
    a2_ = (1.0 - std::sqrt(2.0) * c + c * c) / d;
  }

  const Vec& step(const Vec& x) {
    if (warming_up_) {
      sum_ += x;
      ++count_;
      y_ = sum_ / static_cast<double>(count_);
      if (static_cast<double>(count_) * dt_s_ >= tau_s_) {
        warming_up_ = false;
        s1_ = y_ * (1.0 - b0_);   // steady state: output = input = mean
        s2_ = y_ * (b0_ - a2_);
      }
      return y_;
    }
    // transposed direct form II, b = (b0, 2 b0, b0)
    y_ = b0_ * x + s1_;
    s1_ = 2.0 * b0_ * x - a1_ * y_ + s2_;
    s2_ = b0_ * x - a2_ * y_;
    return y_;
  }
  const Vec& value() const { return y_; }

 private:
  double tau_s_, dt_s_, b0_ = 0, a1_ = 0, a2_ = 0;
  bool warming_up_ = true;
  long count_ = 0;
  Vec sum_ = Vec::Zero(), y_ = Vec::Zero(), s1_ = Vec::Zero(), s2_ = Vec::Zero();
};

// Gain of a first-order low-pass step with time constant tau_s: 1 - exp(-dt / tau).
inline double first_order_gain(double tau_s, double dt_s) { return tau_s > 0 ? 1.0 - std::exp(-dt_s / tau_s) : 1.0; }

}  // namespace navbench::estimator
