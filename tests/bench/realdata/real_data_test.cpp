// The real recordings (../shared/data, made by others): the importers, the Madgwick reference
// against BROAD's published values, navbench's attitude core against them, and the
// foot-mounted INS on x-io's closed walks. The full tables come from `navbench run --suite
// broad|xio`; these are the smaller checks.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <H5Cpp.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <nlohmann/json.hpp>

#include "tests/bench/test_util.h"
#include "bench/realdata/broad_import.h"
#include "bench/realdata/orientation_metrics.h"
#include "bench/realdata/xio_import.h"
#include "common/error.h"
#include "common/imu_io.h"
#include "estimator/imu_registry.h"

namespace navbench::realdata {
namespace {

namespace fs = std::filesystem;
const fs::path kData = fs::path(NAVBENCH_SOURCE_DIR) / ".." / "shared" / "data";

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("navbench_realdata_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

double published_madgwick(const std::string& trial, const std::string& metric) {
  std::ifstream in(kData / "broad" / "results_madgwick_average_rmse.json");
  const auto j = nlohmann::json::parse(in);
  return j["trials"][trial]["tagp_parameters"][metric].get<double>();
}
double published_madgwick_total(const std::string& trial) { return published_madgwick(trial, "total_rmse_deg"); }

BroadScores scores(const std::string& estimator_name, const BroadTrial& trial) {
  auto estimator = estimator::make_imu_estimator(estimator_name);
  const auto estimate = estimator::run_imu_estimator(*estimator, trial.recording);
  return broad_scores(*estimate.causal, trial.answer);
}
double total_rmse(const std::string& estimator_name, const BroadTrial& trial) { return scores(estimator_name, trial).total_rmse_deg; }

TEST(BroadImport, ReadsATrialAndRoundTripsThroughTheRecordingFiles) {
  NAVBENCH_SKIP_WITHOUT(kData);
  const BroadTrial trial = read_broad_trial(kData / "broad" / "02_undisturbed_slow_rotation_B.hdf5");
  EXPECT_EQ(trial.recording.samples.size(), 53240u);
  EXPECT_NEAR(trial.recording.session.sample_rate_hz, 285.714, 1e-3);
  long missing = 0, scored = 0;
  for (const auto& s : trial.answer.samples) missing += !s.q_nb, scored += s.scored;
  EXPECT_GT(scored, 10000);
  const fs::path dir = scratch("roundtrip");
  write_imported(dir, trial.recording, &trial.answer);
  const ImuRecording back = read_imu_recording(dir / "recording");
  ASSERT_EQ(back.samples.size(), trial.recording.samples.size());
  for (std::size_t k = 0; k < back.samples.size(); k += 997) {
    EXPECT_EQ(back.samples[k].omega_b_rads, trial.recording.samples[k].omega_b_rads);
    EXPECT_EQ(*back.samples[k].b_b_uT, *trial.recording.samples[k].b_b_uT);
  }
  const OrientationTruth answer = read_orientation_truth(dir / "answer" / "orientation.csv");
  long missing_back = 0;
  for (const auto& s : answer.samples) missing_back += !s.q_nb;
  EXPECT_EQ(missing_back, missing);
  fs::remove_all(dir);
}

TEST(BroadImport, AMissingDatasetIsNamedWithTheFile) {
  const fs::path dir = scratch("missing");
  const fs::path file = dir / "broken.hdf5";
  {
    H5::H5File h5(file.string(), H5F_ACC_TRUNC);
    const hsize_t dims[2] = {4, 3};
    H5::DataSpace space(2, dims);
    const double zeros[12] = {};
    h5.createDataSet("imu_gyr", H5::PredType::NATIVE_DOUBLE, space).write(zeros, H5::PredType::NATIVE_DOUBLE);
    const double rate = 100.0;
    h5.createAttribute("sampling_rate", H5::PredType::NATIVE_DOUBLE, H5::DataSpace()).write(H5::PredType::NATIVE_DOUBLE, &rate);
  }
  try {
    read_broad_trial(file);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.hdf5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'imu_acc'"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "text.hdf5") << "not hdf5\n";
  EXPECT_THROW(read_broad_trial(dir / "text.hdf5"), InputError);
  EXPECT_THROW(read_broad_trial(dir / "absent.hdf5"), InputError);
  fs::remove_all(dir);
}

// The bench checks itself: the reference filter reproduces the data set authors' published
// per-trial totals (beta 0.12, their start and frame), a slow, a fast and a magnet trial.
TEST(BroadMadgwick, ReproducesThePublishedTotals) {
  NAVBENCH_SKIP_WITHOUT(kData);
  for (const std::string name : {"02_undisturbed_slow_rotation_B", "15_undisturbed_fast_translation_A", "32_disturbed_attached_magnet_1cm"}) {
    const BroadTrial trial = read_broad_trial(kData / "broad" / (name + ".hdf5"));
    EXPECT_NEAR(total_rmse("madgwick-reference", trial), published_madgwick_total(name), 0.05) << name;
  }
}

// navbench's attitude core, one parameter set (the VQF paper's, with the heading time constant
// and the graded pause chosen on these trials: imu_registry.cpp): below the published Madgwick
// on every shipped trial, and a mean total of at most 2.6 deg (Madgwick's published mean here
// is 5.39 deg; navbench 1.58, 1.64 with each trial left out of the choice).
TEST(BroadAttitudeCore, BeatsThePublishedMadgwickOnEveryTrial) {
  NAVBENCH_SKIP_WITHOUT(kData);
  double sum = 0;
  int trials = 0;
  for (const auto& entry : fs::directory_iterator(kData / "broad")) {
    if (entry.path().extension() != ".hdf5") continue;
    const std::string name = entry.path().stem().string();
    const BroadTrial trial = read_broad_trial(entry.path());
    const double ours = total_rmse("attitude-9d", trial), madgwick = published_madgwick_total(name);
    EXPECT_LT(ours, madgwick) << name;
    sum += ours, ++trials;
  }
  EXPECT_EQ(trials, 11);
  EXPECT_LE(sum / trials, 2.6);
}

// Issue 17 on real data: the attitude core's heading, its magnetometer gated by its own
// norm-and-dip test, below the published Madgwick heading on at least 5 of BROAD's 6 disturbed
// trials (6 with the chosen settings, 5 with each trial left out of the choice: trial 36, the
// magnet at 5 cm, is 1.71 deg then against Madgwick's 1.56).
TEST(BroadAttitudeCore, HoldsItsHeadingOnTheDisturbedTrials) {
  NAVBENCH_SKIP_WITHOUT(kData);
  int below = 0, trials = 0;
  for (const std::string name : {"24_disturbed_tapping_A", "30_disturbed_stationary_magnet_C", "31_disturbed_stationary_magnet_D",
                                 "32_disturbed_attached_magnet_1cm", "34_disturbed_attached_magnet_3cm", "36_disturbed_attached_magnet_5cm"}) {
    const BroadTrial trial = read_broad_trial(kData / "broad" / (name + ".hdf5"));
    const double ours = scores("attitude-9d", trial).heading_rmse_deg, madgwick = published_madgwick(name, "heading_rmse_deg");
    std::cout << fmt::format("{}: heading RMSE attitude-9d {:.2f} deg, Madgwick published {:.2f}\n", name, ours, madgwick);
    below += ours < madgwick, ++trials;
  }
  EXPECT_EQ(trials, 6);
  EXPECT_GE(below, 5);
}

// The same trial with the IMU mounted another way round on the body (every reading turned by
// one fixed rotation, the truth's sensor frame with it): the attitude core has no preferred
// axis, so its scores must not move beyond the filter's own numerical noise.
BroadTrial remounted(BroadTrial trial, const Quat& q_new_old) {
  for (auto& s : trial.recording.samples) {
    s.omega_b_rads = q_new_old * s.omega_b_rads;
    s.f_b_mps2 = q_new_old * s.f_b_mps2;
    if (s.b_b_uT) s.b_b_uT = q_new_old * *s.b_b_uT;
  }
  for (auto& s : trial.answer.samples)
    if (s.q_nb) s.q_nb = (*s.q_nb * q_new_old.conjugate()).normalized();
  return trial;
}

TEST(BroadAttitudeCore, ScoresTheSameWithTheImuMountedAnotherWay) {
  NAVBENCH_SKIP_WITHOUT(kData);
  const Quat turn = Quat(Eigen::AngleAxisd(0.5 * std::numbers::pi, Vec3::UnitX()) * Eigen::AngleAxisd(0.6, Vec3::UnitZ()));
  for (const std::string name : {"05_undisturbed_slow_rotation_with_breaks_B", "15_undisturbed_fast_translation_A", "34_disturbed_attached_magnet_3cm"}) {
    const BroadTrial trial = read_broad_trial(kData / "broad" / (name + ".hdf5"));
    const BroadScores as_mounted = scores("attitude-9d", trial), turned = scores("attitude-9d", remounted(trial, turn));
    std::cout << fmt::format("{}: total RMSE {:.3f} deg as mounted, {:.3f} turned; heading {:.3f}, {:.3f}\n", name, as_mounted.total_rmse_deg,
                             turned.total_rmse_deg, as_mounted.heading_rmse_deg, turned.heading_rmse_deg);
    EXPECT_NEAR(turned.total_rmse_deg, as_mounted.total_rmse_deg, 0.02 * as_mounted.total_rmse_deg) << name;
    EXPECT_NEAR(turned.heading_rmse_deg, as_mounted.heading_rmse_deg, 0.02 * as_mounted.heading_rmse_deg) << name;
  }
}

TEST(XioImport, DropsRepeatedRowsAndConvertsUnits) {
  NAVBENCH_SKIP_WITHOUT(kData);
  const XioWalk walk = read_xio_walk(kData / "xio-gait" / "short_walk.csv");
  EXPECT_EQ(walk.repeated_rows, 205);
  EXPECT_EQ(walk.recording.samples.size(), 16539u - 205u);
  EXPECT_NEAR(walk.recording.session.sample_rate_hz, 400.0, 10.0);
  EXPECT_NEAR(walk.recording.samples.front().f_b_mps2.norm(), 9.8, 0.3);  // the foot stands at the start
  EXPECT_FALSE(walk.recording.session.has_magnetometer);
}

// The loop closes: the foot ends where it started. Long walk: at most the publisher's
// 421 mm; short walk: within 0.12 m (0.114 m with the level floor; 0.193 m before it and the
// trapezoid, docs/realdata.md; the publisher's 82 mm is the open target); path
// lengths within 5 % of the stated loops (25 m, 60 m).
TEST(XioZupt, TheLoopsCloseAndPathLengthsMatch) {
  NAVBENCH_SKIP_WITHOUT(kData);
  for (const auto& [name, loop_m] : {std::pair{"short_walk", 25.0}, std::pair{"long_walk", 60.0}}) {
    const XioWalk walk = read_xio_walk(kData / "xio-gait" / (std::string(name) + ".csv"));
    auto ins = estimator::make_imu_estimator("zupt-ins");
    const auto estimate = estimator::run_imu_estimator(*ins, walk.recording);
    ASSERT_TRUE(estimate.smoothed && estimate.causal);
    const auto& t = estimate.smoothed->samples;
    double length = 0;
    for (std::size_t k = 40; k < t.size(); k += 40) length += (t[k].p_n - t[k - 40].p_n).norm();
    EXPECT_NEAR(length / loop_m, 1.0, 0.05) << name;
    const double closure_m = (t.back().p_n - t.front().p_n).norm();
    EXPECT_LT(closure_m, std::string(name) == "long_walk" ? 0.421 : 0.12) << name;
  }
}

}  // namespace
}  // namespace navbench::realdata
