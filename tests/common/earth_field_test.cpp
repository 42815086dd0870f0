#include "common/earth_field.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "tests/bench/test_util.h"

namespace navbench {
namespace {

const std::filesystem::path kShared = std::filesystem::path(NAVBENCH_SOURCE_DIR) / ".." / "shared" / "data" / "wmm" / "WMM2025.COF";

// ../shared/data/README.md, checked elsewhere: Zurich (47.3769 N, 8.5417 E, 408 m), 2026.0.
TEST(Wmm, ZurichFieldMatchesThePublishedValuesWithin1nT) {
  const EarthField field;
  const Vec3 b = field.field_n_uT(47.3769, 8.5417, 408.0, 2026.0) * 1e3;  // nT, ENU
  EXPECT_NEAR(b.y(), 21535.6, 1.0);   // north
  EXPECT_NEAR(b.x(), 1334.3, 1.0);    // east
  EXPECT_NEAR(-b.z(), 43278.6, 1.0);  // down
  EXPECT_NEAR(b.norm(), 48359.0, 1.0);
  const double inclination_deg = std::atan2(-b.z(), std::hypot(b.x(), b.y())) * 180 / 3.14159265358979323846;
  EXPECT_NEAR(inclination_deg, 63.50, 0.01);
}

TEST(Wmm, ShippedFilesAreWhatTheConverterMakesFromNoaasFile) {
  NAVBENCH_SKIP_WITHOUT(kShared);
  const WmmFiles files = convert_wmm_cof(kShared, "wmm2025");
  const auto dir = std::filesystem::path(NAVBENCH_SOURCE_DIR) / "data" / "magnetic";
  EXPECT_EQ(files.coefficients.size(), 2728u);
  EXPECT_EQ(files.coefficients, testing::read_file(dir / "wmm2025.wmm.cof"));
  EXPECT_EQ(files.metadata, testing::read_file(dir / "wmm2025.wmm"));
}

TEST(Wmm, MalformedCoefficientFileNamesTheLine) {
  const auto dir = testing::fresh_dir("wmm_bad");
  std::ofstream(dir / "bad.COF") << "    2025.0            WMM-2025     11/13/2024\n  1  0  -29351.8  0.0  12.0\n";
  try {
    convert_wmm_cof(dir / "bad.COF", "bad");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.COF:2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace navbench
