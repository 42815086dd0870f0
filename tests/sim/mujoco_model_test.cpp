// MuJoCo's messages reach the user on stderr, never MUJOCO_LOG.TXT in their folder, and a
// model that goes unstable stops the simulation instead of being reset by MuJoCo.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "sim/mujoco_model.h"
#include "tests/bench/test_util.h"

namespace navbench::sim {
namespace {

constexpr const char* kFallingBox = R"(<mujoco><worldbody><body><freejoint/><geom type="box" size="0.1 0.1 0.1"/></body></worldbody></mujoco>)";

TEST(MujocoModel, WarningsGoToStderrNotToALogFileInTheCurrentFolder) {
  const auto dir = testing::fresh_dir("mujoco_log");
  const auto before = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  const ModelPtr model = load_mjcf_string(kFallingBox, "box.xml");
  ::testing::internal::CaptureStderr();
  mju_warning("a probe warning");
  const std::string said = ::testing::internal::GetCapturedStderr();
  std::filesystem::current_path(before);
  EXPECT_NE(said.find("navbench: MuJoCo warning: a probe warning"), std::string::npos) << said;
  EXPECT_FALSE(std::filesystem::exists(dir / "MUJOCO_LOG.TXT"));
}

TEST(MujocoModel, ABadNumberInTheStateStopsTheSimulationWithItsTime) {
  const ModelPtr model = load_mjcf_string(kFallingBox, "box.xml");
  const DataPtr data(mj_makeData(model.get()));
  EXPECT_NO_THROW(check_mujoco_warnings(data.get()));
  data->qvel[0] = std::numeric_limits<double>::quiet_NaN();
  data->time = 1.25;
  ::testing::internal::CaptureStderr();
  mj_step(model.get(), data.get());  // MuJoCo warns and resets the state
  ::testing::internal::GetCapturedStderr();
  try {
    check_mujoco_warnings(data.get());
    FAIL() << "a reset by MuJoCo passed unnoticed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("unstable"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace navbench::sim
