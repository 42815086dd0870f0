#include "sensormodel/magnetic_environment.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "common/random_stream.h"
#include "common/yaml_options.h"

namespace navbench::sensormodel {
namespace {

constexpr double kMu0Over4Pi_uT_m3_per_Am2 = 0.1;  // 1e-7 T m / A, in uT m^3 / (A m^2)
constexpr double kReach = 3.0;                     // sources further than this many spacings are left out
constexpr double kSoftening = 1.0 / 3.0;           // source size, in spacings
constexpr double kClearance_m = 0.8;               // the board never comes nearer a layer than this (a stairwell's opening)
constexpr long kReachCells = 3;                    // cells each side that can hold a source within kReach

EnvironmentParams preset(EnvironmentKind kind) {
  switch (kind) {
    case EnvironmentKind::kNone: return {0.0, 1.0, 1.0, 0.0};
    case EnvironmentKind::kOutdoor: return {0.3, 2.0, 2.0, 0.0};
    case EnvironmentKind::kIndoor: return {1.6, 1.0, 1.3, 3.0};
    case EnvironmentKind::kIndustrial: return {6.0, 2.0, 1.2, 5.0};
  }
  return {};
}

// Smooth fade from 1 (rho <= reach - 1 spacing) to 0 (rho >= reach spacings).
double fade(double rho_spacings) {
  if (rho_spacings <= kReach - 1.0) return 1.0;
  if (rho_spacings >= kReach) return 0.0;
  const double c = std::cos(0.5 * std::numbers::pi * (rho_spacings - (kReach - 1.0)));
  return c * c;
}

}  // namespace

// Layers further than a storey fade out by 1.5 storeys, so that the field stays continuous
// when the board climbs from one storey to the next.
double MagneticEnvironment::layer_weight(double vertical_distance_m) const {
  if (params_.storey_m <= 0) return 1.0;
  const double u = vertical_distance_m / params_.storey_m;
  if (u <= 1.0) return 1.0;
  if (u >= 1.5) return 0.0;
  const double c = std::cos(std::numbers::pi * (u - 1.0));  // 1 at u = 1, 0 at u = 1.5
  return c * c;
}

void EnvironmentSpec::from_scalar(const std::string& name) {
  const auto value = enum_from_name(kind, name);
  if (!value) throw std::invalid_argument("unknown magnetic environment '" + name + "' (known: " + enum_name_list(kind) + ")");
  kind = *value;
}

EnvironmentParams EnvironmentSpec::resolved() const {
  EnvironmentParams p = preset(kind);
  if (std::isfinite(spread_uT)) p.spread_uT = spread_uT;
  if (std::isfinite(spacing_m)) p.spacing_m = spacing_m;
  if (std::isfinite(distance_m)) p.distance_m = distance_m;
  if (std::isfinite(storey_m)) p.storey_m = storey_m;
  return p;
}

MagneticEnvironment::MagneticEnvironment(const EnvironmentParams& params, const Vec3& origin_n, double yaw0_rad,
                                         double horizontal_field_uT, std::uint64_t seed)
    : params_(params), origin_n_(origin_n), cos_yaw_(std::cos(yaw0_rad)), sin_yaw_(std::sin(yaw0_rad)),
      scale_(horizontal_field_uT / kReferenceHorizontal_uT), seed_(seed) {
  if (params_.spread_uT <= 0) return;
  // var(B_i) per unit moment variance at the board's start height, summed over the layers:
  // for an isotropic moment (per-axis variance 1) E|3 (m.r) r / R^2 - m|^2 = 9 q^2 - 6 q + 3,
  // q = r^2 / R^2, integrated over the layer at density 1 / spacing^2 with both fades (a
  // plain dipole, q = 1 and no fade, gives the header's 0.01 pi / (spacing^2 d^4))
  const double h = params_.spacing_m, soft2 = std::pow(kSoftening * h, 2) + kClearance_m * kClearance_m;
  double per_s2 = 0.0;
  constexpr int kSteps = 4000;
  for (int k = -1; k <= 2; ++k) {
    if (params_.storey_m <= 0 && k != 0) continue;
    const double dz = params_.distance_m - k * params_.storey_m, wz = layer_weight(std::abs(dz));
    if (wz <= 0) continue;
    const double d_rho = kReach * h / kSteps;
    for (int i = 0; i < kSteps; ++i) {
      const double rho = (i + 0.5) * d_rho, r2 = rho * rho + dz * dz, big_r2 = r2 + soft2, q = r2 / big_r2;
      const double w = fade(rho / h) * wz;
      per_s2 += w * w * (0.01 / 3.0) * (9 * q * q - 6 * q + 3) / (big_r2 * big_r2 * big_r2) * 2.0 * std::numbers::pi * rho * d_rho / (h * h);
    }
  }
  moment_sigma_Am2_ = params_.spread_uT / std::sqrt(per_s2);
}

const MagneticEnvironment::Source& MagneticEnvironment::source(long layer, long i, long j) {
  const std::uint64_t key = (static_cast<std::uint64_t>(layer & 0xFFFF) << 48) ^ (static_cast<std::uint64_t>(i & 0xFFFFFF) << 24) ^
                            static_cast<std::uint64_t>(j & 0xFFFFFF);
  const auto found = cache_.find(key);
  if (found != cache_.end()) return found->second;
  RandomStream rng(keyed_seed(seed_, std::to_string(layer) + "," + std::to_string(i) + "," + std::to_string(j)), "magnetic.environment");
  Source s;
  const double h = params_.spacing_m;
  s.position_m = {(static_cast<double>(i) + rng.uniform()) * h, (static_cast<double>(j) + rng.uniform()) * h,
                  z0_m_ - params_.distance_m + static_cast<double>(layer) * params_.storey_m};
  s.moment_Am2 = moment_sigma_Am2_ * Vec3(rng.normal(), rng.normal(), rng.normal());
  return cache_.emplace(key, s).first->second;
}

void MagneticEnvironment::gather(long storey, long ci, long cj) {
  near_.clear();
  // the layers within 1.5 storeys of the board's storey (its floor, the slab above, and the
  // next ones fading in and out); those further away add less than 1 % of the variance
  for (long layer = storey - 1; layer <= storey + 2; ++layer) {
    if (params_.storey_m <= 0 && layer != 0) continue;
    for (long i = ci - kReachCells; i <= ci + kReachCells; ++i)
      for (long j = cj - kReachCells; j <= cj + kReachCells; ++j) near_.push_back(source(layer, i, j));
  }
  near_key_ = {storey, ci, cj};
  have_near_ = true;
}

Vec3 MagneticEnvironment::local(const Vec3& p_n) const {
  const Vec3 d = p_n - origin_n_;
  return {cos_yaw_ * d.x() + sin_yaw_ * d.y(), -sin_yaw_ * d.x() + cos_yaw_ * d.y(), d.z()};
}

Vec3 MagneticEnvironment::field_uT(const Vec3& board_n) {
  Vec3 b = Vec3::Zero();
  if (moment_sigma_Am2_ <= 0) return b;
  const Vec3 p_n = local(board_n);
  const double h = params_.spacing_m, a2 = std::pow(kSoftening * h, 2);
  const double above_first = p_n.z() - (z0_m_ - params_.distance_m);
  const long storey = params_.storey_m > 0 ? static_cast<long>(std::floor(above_first / params_.storey_m)) : 0;
  const long ci = static_cast<long>(std::floor(p_n.x() / h)), cj = static_cast<long>(std::floor(p_n.y() / h));
  if (!have_near_ || near_key_ != std::array<long, 3>{storey, ci, cj}) gather(storey, ci, cj);
  for (const Source& s : near_) {
    const Vec3 r = p_n - s.position_m;
    const double w = fade(r.head<2>().norm() / h) * layer_weight(std::abs(r.z()));
    if (w <= 0) continue;
    // softened dipole, 0.1 (3 (m . r) r / R^2 - m) / R^3 with R^2 = r^2 + a^2 + clearance^2:
    // continuous everywhere, also where the board passes through a layer's plane
    const double r2 = r.squaredNorm() + a2 + kClearance_m * kClearance_m;
    const double inv_r = 1.0 / std::sqrt(r2);
    b += w * kMu0Over4Pi_uT_m3_per_Am2 * inv_r * inv_r * inv_r * (3.0 * s.moment_Am2.dot(r) / r2 * r - s.moment_Am2);
  }
  // the vector is kept in ENU (not turned back with the path): see the header
  return scale_ * b;
}

}  // namespace navbench::sensormodel
