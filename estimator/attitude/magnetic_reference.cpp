#include "estimator/attitude/magnetic_reference.h"

#include <algorithm>
#include <cmath>

#include "common/frames.h"

namespace navbench::estimator {
namespace {

Eigen::Vector2d norm_and_dip(const Vec3& field_n) {
  const double norm = field_n.norm();
  return {norm, norm > 0 ? -std::asin(std::clamp(field_n.z() / norm, -1.0, 1.0)) : 0.0};
}

}  // namespace

MagneticReference::MagneticReference(const MagneticReferenceOptions& options, double dt_s)
    : options_(options), dt_s_(dt_s), k_ref_(first_order_gain(options.reference_tau_s, dt_s)), current_lp_(options.current_tau_s, dt_s) {}

void MagneticReference::accept(const Vec3& field_n) {
  const Eigen::Vector2d nd = norm_and_dip(field_n);
  ref_norm_ = nd[0];
  ref_dip_ = nd[1];
  candidate_norm_ = nd[0];
  candidate_dip_ = nd[1];
  disturbed_ = false;
  undisturbed_s_ = options_.min_undisturbed_s;
}

void MagneticReference::update(const Vec3& field_n, double rate_rads) {
  const Eigen::Vector2d nd = options_.current_tau_s > 0 ? current_lp_.step(norm_and_dip(field_n)) : norm_and_dip(field_n);
  const double norm = nd[0], dip = nd[1];
  auto near = [&](double ref_norm, double ref_dip) {
    return std::abs(norm - ref_norm) < options_.norm_tolerance * ref_norm && std::abs(dip - ref_dip) < options_.dip_tolerance_deg * kRadPerDeg;
  };
  deviation_ = ref_norm_ > 0 ? std::max(std::abs(norm - ref_norm_) / (options_.norm_tolerance * ref_norm_),
                                        std::abs(dip - ref_dip_) / (options_.dip_tolerance_deg * kRadPerDeg))
                             : 0.0;
  if (near(ref_norm_, ref_dip_)) {
    undisturbed_s_ += dt_s_;
    if (undisturbed_s_ >= options_.min_undisturbed_s) {
      disturbed_ = false;
      ref_norm_ += k_ref_ * (norm - ref_norm_);
      ref_dip_ += k_ref_ * (dip - ref_dip_);
    }
  } else {
    undisturbed_s_ = 0.0;
    disturbed_ = true;
  }
  // a new homogeneous field: self-consistent while the sensor turns
  if (near(candidate_norm_, candidate_dip_)) {
    if (rate_rads >= options_.new_field_min_rate_dps * kRadPerDeg) candidate_s_ += dt_s_;
    candidate_norm_ += k_ref_ * (norm - candidate_norm_);
    candidate_dip_ += k_ref_ * (dip - candidate_dip_);
    const bool first = ref_norm_ == 0.0;
    if (disturbed_ && candidate_s_ >= (first ? options_.first_field_time_s : options_.new_field_time_s)) {
      ref_norm_ = candidate_norm_;
      ref_dip_ = candidate_dip_;
      disturbed_ = false;
      undisturbed_s_ = options_.min_undisturbed_s;
    }
  } else {
    candidate_s_ = 0.0;
    candidate_norm_ = norm;
    candidate_dip_ = dip;
  }
}

}  // namespace navbench::estimator
