// cmake --install puts navbench in PREFIX/bin and its data in PREFIX/share/navbench, and the
// installed binary reads its data from there (not from the source tree it was built from).
#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>

#include "tests/bench/test_util.h"

namespace navbench {
namespace {

TEST(Install, TheInstalledBinaryFindsItsDataBesideIt) {
  const auto prefix = testing::fresh_dir("install");
  const std::string install = std::string("cmake --install ") + NAVBENCH_BUILD_DIR + " --prefix " + prefix.string() + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(install.c_str()), 0);
  const auto share = prefix / "share" / "navbench";
  for (const char* part : {"scenarios/thesis_out_and_back.yaml", "sensormodel/boards/thesis2006.yaml", "sim/models/walker.xml",
                           "bench/baseline.json", "data/magnetic"})
    EXPECT_TRUE(std::filesystem::exists(share / part)) << part;
  // a scenario that only the installed copy has: the installed binary lists it
  std::filesystem::copy_file(share / "scenarios" / "trolley_out_and_back.yaml", share / "scenarios" / "only_installed.yaml");
  const std::string list = "env -u NAVBENCH_ROOT " + (prefix / "bin" / "navbench").string() + " list scenarios 2>&1";
  std::string out;
  FILE* pipe = popen(list.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
  EXPECT_EQ(pclose(pipe), 0) << out;
  EXPECT_NE(out.find("only_installed"), std::string::npos) << out;
}

}  // namespace
}  // namespace navbench
