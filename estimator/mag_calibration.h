#pragma once
// Magnetometer calibration from a recording in which the board is turned through many
// orientations in an undisturbed place (the seed's sec 4.4.2).
//
// The seed's min/max offsets (eq 4.13): offset = (max - min) / 2 + min per axis. They are
// right only when the rotations reach both ends of every axis and the axes share a gain.
// The ellipsoid fit generalises them: the readings m (counts) of a constant field lie on
//   (m - o)^T M (m - o) = 1,   M symmetric positive definite,
// with o the hard-iron offset; W = sqrt(M) * |B| maps them onto a sphere of the field's
// magnitude |B| (soft iron and the axes' gains): b = W (m - o). The quadric's ten
// coefficients come from linear least squares (the algebraic fit); uncertainties are
// jackknife estimates over ten blocks of the recording.
#include <vector>

#include "common/frames.h"

namespace navbench::estimator {

struct MinMaxOffsets {
  Vec3 offset_counts = Vec3::Zero();     // (max - min) / 2 + min (counts)
  Vec3 half_range_counts = Vec3::Zero();  // (max - min) / 2: about the field in counts (counts)
};
MinMaxOffsets seed_min_max_offsets(const std::vector<Vec3>& counts);

struct EllipsoidFit {
  Vec3 offset_counts = Vec3::Zero();        // hard-iron offset o (counts)
  Vec3 offset_sigma_counts = Vec3::Zero();  // its jackknife 1-sigma uncertainty (counts)
  Mat3 soft_iron = Mat3::Identity();        // W: b = W (m - o), b in the units of field_magnitude
  double field_magnitude = 1.0;             // |B| the sphere is scaled to (e.g. uT)
  double residual_rel = 0.0;                // RMS of |b| / |B| - 1 over the samples (1)
  double axis_ratio = 1.0;                  // longest / shortest ellipsoid axis (1)
};

// Throws SolveError when the rotations do not cover enough orientations to decide the
// ellipsoid. field_magnitude: |B| to scale to; 0 = the fitted mean radius in counts.
EllipsoidFit fit_ellipsoid(const std::vector<Vec3>& counts, double field_magnitude = 0.0);

}  // namespace navbench::estimator
