// Madgwick's filter: at rest it settles level with the field north; the corrected variant
// pulls a wrong heading back harder. Its
// agreement with the published numbers is checked on the real trials (tests/bench/realdata).
#include <gtest/gtest.h>

#include <cmath>

#include "common/frames.h"
#include "estimator/attitude/madgwick_reference.h"

namespace navbench::estimator {
namespace {

// At rest the filter settles where gravity is up and the field's horizontal part points
// north (ENU +y), from the start BROAD's procedure gives it.
TEST(MadgwickReference, AStillSensorSettlesLevelWithTheFieldNorth) {
  for (bool corrected : {false, true}) {
    MadgwickReference f({0.12, corrected}, 100.0);
    const Vec3 f_b(0.5, -0.3, 9.79), b_b(12, 18, -40);
    f.initialise(f_b, b_b);
    for (int i = 0; i < 6000; ++i) f.update(Vec3::Zero(), f_b, b_b);
    const Vec3 field_n = f.q_nb_enu() * b_b, up_n = f.q_nb_enu() * f_b.normalized();
    EXPECT_LT(std::abs(std::atan2(field_n.x(), field_n.y())) * kDegPerRad, 0.5) << "corrected " << corrected;
    EXPECT_LT((up_n - Vec3::UnitZ()).norm(), 5e-3) << "corrected " << corrected;  // 0.3 deg: the objectives compete
  }
}

TEST(MadgwickReference, TheCorrectedFieldPullsAWrongHeadingBackFaster) {
  double error[2];
  for (bool corrected : {false, true}) {
    MadgwickReference f({0.12, corrected}, 100.0);
    const Vec3 f_b(0, 0, 9.81), b_b(0, 20, -40);
    f.initialise(f_b, b_b);
    for (int i = 0; i < 100; ++i) f.update(Vec3(0, 0, 0.5), f_b, b_b);  // a false 29 deg turn
    for (int i = 0; i < 300; ++i) f.update(Vec3::Zero(), f_b, b_b);
    MadgwickReference still({0.12, corrected}, 100.0);
    still.initialise(f_b, b_b);
    error[corrected] = f.q_nb_enu().angularDistance(still.q_nb_enu());
  }
  EXPECT_LT(error[1], error[0]);
}

}  // namespace
}  // namespace navbench::estimator
