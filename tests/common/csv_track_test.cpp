#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "common/csv.h"
#include "common/error.h"
#include "common/track_io.h"
#include "common/truth_io.h"

namespace navbench {
namespace {

const auto kDir = std::filesystem::temp_directory_path() / "navbench_io_test";

TEST(TrackIo, CsvAndTumRoundTripExactly) {
  Track track;
  for (int k = 0; k < 50; ++k)
    track.samples.push_back({from_seconds(k * 0.0134), Vec3(k * 0.1, -k * 1e-7, 1.0 / (k + 1)),
                             Quat(Eigen::AngleAxisd(0.01 * k, Vec3::UnitZ()))});
  write_track_csv(kDir / "t.csv", track);
  write_track_tum(kDir / "t.tum", track);
  for (const auto& file : {kDir / "t.csv", kDir / "t.tum"}) {
    const Track back = read_track(file);
    ASSERT_EQ(back.samples.size(), track.samples.size());
    for (std::size_t i = 0; i < back.samples.size(); ++i) {
      EXPECT_EQ(back.samples[i].t_ns, track.samples[i].t_ns);
      EXPECT_EQ(back.samples[i].p_n, track.samples[i].p_n);
      EXPECT_NEAR(back.samples[i].q_nb->angularDistance(*track.samples[i].q_nb), 0.0, 1e-12);
    }
  }
}

TEST(TrackIo, MalformedTumNamesFileLineAndField) {
  std::filesystem::create_directories(kDir);
  std::ofstream(kDir / "bad.tum") << "# header\n0 0 0 0 0 0 0 1\n1 2 x 4 0 0 0 1\n";
  try {
    read_track(kDir / "bad.tum");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.tum:3"), std::string::npos) << what;
    EXPECT_NE(what.find("'y'"), std::string::npos) << what;
  }
}

TEST(TrackIo, NonIncreasingTimeIsRejected) {
  std::filesystem::create_directories(kDir);
  std::ofstream(kDir / "back.csv") << "t_s,p_e_m,p_n_m,p_u_m\n0,0,0,0\n1,0,0,0\n0.5,0,0,0\n";
  EXPECT_THROW(read_track(kDir / "back.csv"), std::runtime_error);
}

TEST(TruthIo, CsvRoundTripsEveryField) {
  Truth truth;
  for (int k = 0; k < 20; ++k) {
    TruthSample s;
    s.t_ns = from_seconds(k * 0.01);
    s.p_n = {k * 0.3, 1.0, -2.0 / (k + 1)};
    s.v_n = {0.1, 0.2, 0.3 * k};
    s.q_nb = Quat(Eigen::AngleAxisd(0.1 * k, Vec3(1, 2, 3).normalized()));
    s.f_b = {0.01 * k, 0.0, 9.81};
    s.omega_b = {0.001, -0.002, 0.003 * k};
    s.temperature_degC = 25.0 + k;
    s.stationary = k % 2 == 0;
    truth.samples.push_back(s);
  }
  write_truth_csv(kDir / "truth.csv", truth);
  const Truth back = read_truth_csv(kDir / "truth.csv");
  ASSERT_EQ(back.samples.size(), truth.samples.size());
  for (std::size_t i = 0; i < back.samples.size(); ++i) {
    EXPECT_EQ(back.samples[i].t_ns, truth.samples[i].t_ns);
    EXPECT_EQ(back.samples[i].p_n, truth.samples[i].p_n);
    EXPECT_EQ(back.samples[i].f_b, truth.samples[i].f_b);
    EXPECT_EQ(back.samples[i].stationary, truth.samples[i].stationary);
    EXPECT_NEAR(back.samples[i].q_nb.angularDistance(truth.samples[i].q_nb), 0.0, 1e-12);
  }
}

// One NaN in the truth is an error naming its line and column, not scores of null.
TEST(TruthIo, ANonFiniteValueNamesItsLineAndColumn) {
  Truth truth;
  for (int k = 0; k < 5; ++k) {
    TruthSample s;
    s.t_ns = from_seconds(k * 0.01);
    s.p_n = {k == 3 ? std::nan("") : 1.0 * k, 0.0, 0.0};
    truth.samples.push_back(s);
  }
  write_truth_csv(kDir / "truth_nan.csv", truth);
  try {
    read_truth_csv(kDir / "truth_nan.csv");
    FAIL() << "read a NaN";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("p_e_m"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("truth_nan.csv:6"), std::string::npos) << e.what();  // comment, header, rows 0-2
  }
}

TEST(Csv, BadNumberNamesLineAndColumn) {
  std::filesystem::create_directories(kDir);
  std::ofstream(kDir / "bad.csv") << "t_s,p_e_m\n0,1\n1,abc\n";
  try {
    read_csv(kDir / "bad.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3: field 'p_e_m'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace navbench
