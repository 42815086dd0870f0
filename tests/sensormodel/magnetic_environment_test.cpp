#include "sensormodel/magnetic_environment.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "common/random_stream.h"
#include "common/yaml_options.h"

namespace navbench::sensormodel {
namespace {

// Per-component standard deviation over many points at the board's start height, several
// realisations: the closed-form spread (the header's integral) within 20 %.
TEST(MagneticEnvironment, SpreadAtTheStartHeightIsTheStatedOne) {
  for (const EnvironmentKind kind : {EnvironmentKind::kOutdoor, EnvironmentKind::kIndoor, EnvironmentKind::kIndustrial}) {
    EnvironmentSpec spec;
    spec.kind = kind;
    const EnvironmentParams p = spec.resolved();
    double ss = 0;
    long n = 0;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      MagneticEnvironment env(p, Vec3::Zero(), 0.0, MagneticEnvironment::kReferenceHorizontal_uT, seed);
      RandomStream where(seed, "test.points");
      for (int k = 0; k < 2000; ++k) {
        const Vec3 b = env.field_uT({where.uniform(-200, 200), where.uniform(-200, 200), 0.0});
        ss += b.squaredNorm();
        n += 3;
      }
    }
    EXPECT_NEAR(std::sqrt(ss / static_cast<double>(n)) / p.spread_uT, 1.0, 0.2) << navbench::enum_name(kind);
  }
}

// Correlated over about the distance to the sources: close points alike, far points not.
TEST(MagneticEnvironment, IsCorrelatedOverTheDistanceToItsSources) {
  EnvironmentSpec spec;
  spec.kind = EnvironmentKind::kIndoor;
  const EnvironmentParams p = spec.resolved();
  auto correlation_at = [&](double lag_m) {
    double sab = 0, saa = 0, sbb = 0;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      MagneticEnvironment env(p, Vec3::Zero(), 0.0, MagneticEnvironment::kReferenceHorizontal_uT, seed);
      for (int k = 0; k < 3000; ++k) {
        const double x = 0.05 * k;
        const Vec3 a = env.field_uT({x, 3.0 * static_cast<double>(seed), 0}), b = env.field_uT({x + lag_m, 3.0 * static_cast<double>(seed), 0});
        sab += a.dot(b), saa += a.squaredNorm(), sbb += b.squaredNorm();
      }
    }
    return sab / std::sqrt(saa * sbb);
  };
  EXPECT_GT(correlation_at(0.3), 0.7);
  EXPECT_LT(correlation_at(6.0), 0.2);
}

// The field is continuous, climbing through storeys too: the largest change between samples
// halves when the step halves (a jump would not), and a 1 cm step changes it by little.
TEST(MagneticEnvironment, IsContinuousAlongAPathThatClimbs) {
  EnvironmentSpec spec;
  spec.kind = EnvironmentKind::kIndoor;
  auto worst_change = [&](double step_m) {
    MagneticEnvironment env(spec.resolved(), Vec3::Zero(), 0.0, MagneticEnvironment::kReferenceHorizontal_uT, 5);
    const Vec3 direction = Vec3(1.0, 0.3, 0.07).normalized();  // up 7 m over 100 m: through two slabs
    Vec3 previous = env.field_uT(Vec3::Zero());
    double worst = 0;
    for (double s = step_m; s < 100.0; s += step_m) {
      const Vec3 b = env.field_uT(s * direction);
      worst = std::max(worst, (b - previous).norm());
      previous = b;
    }
    return worst;
  };
  const double coarse = worst_change(0.01), fine = worst_change(0.005);
  EXPECT_LT(fine, 0.6 * coarse);
  EXPECT_LT(coarse, 0.5);  // uT per cm
}

// Laid out along the path: the same point of a turned path meets the same field; the field
// scales with the local horizontal Earth field; `none` is no field at all.
TEST(MagneticEnvironment, FollowsThePathAndScalesWithTheHorizontalField) {
  EnvironmentSpec spec;
  spec.kind = EnvironmentKind::kIndoor;
  const EnvironmentParams p = spec.resolved();
  const Vec3 start(3, -2, 1);
  MagneticEnvironment east(p, start, 0.0, 20.0, 9), north(p, start, std::numbers::pi / 2, 20.0, 9), weak(p, start, 0.0, 10.0, 9);
  for (double s : {0.0, 1.3, 7.7, 20.0}) {
    const Vec3 along_east = start + Vec3(s, 0.4, 0.2), along_north = start + Vec3(-0.4, s, 0.2);
    EXPECT_LT((east.field_uT(along_east) - north.field_uT(along_north)).norm(), 1e-9) << s;
    EXPECT_LT((weak.field_uT(along_east) - 0.5 * east.field_uT(along_east)).norm(), 1e-9) << s;
  }
  EnvironmentSpec none;
  none.kind = EnvironmentKind::kNone;
  MagneticEnvironment nothing(none.resolved(), start, 0.0, 20.0, 9);
  EXPECT_EQ(nothing.field_uT(start + Vec3(1, 2, 0)), Vec3::Zero());
}

}  // namespace
}  // namespace navbench::sensormodel
