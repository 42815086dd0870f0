// An interrupted run keeps its finished jobs, says it is incomplete and how to resume, ends
// the external programs it started, and a resume gives the uninterrupted run's results.json
// byte for byte (issue 18).
#include <csignal>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tests/bench/test_util.h"

namespace navbench {
namespace {

using testing::fresh_dir;
using testing::read_file;
using testing::run_navbench;

// navbench started in the background, its output to a file; the pid is navbench's own.
struct Background {
  pid_t pid = -1;
  std::filesystem::path log;
  int wait_for_exit() {
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
};

Background start_navbench(const std::string& args, const std::filesystem::path& log) {
  Background b{-1, log};
  const std::string command = fmt::format("exec {} {} > '{}' 2>&1", NAVBENCH_CLI, args, log.string());
  b.pid = ::fork();
  if (b.pid == 0) {
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return b;
}

bool wait_for_file(const std::filesystem::path& file, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    if (std::filesystem::exists(file) && std::filesystem::file_size(file) > 0) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

bool process_gone(pid_t pid, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    // gone, or a zombie waiting for init to reap it (no longer running)
    std::ifstream stat(fmt::format("/proc/{}/stat", pid));
    std::string pid_text, comm, state;
    if (!(stat >> pid_text >> comm >> state) || state == "Z") return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

std::size_t count_temporaries(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp") != std::string::npos) ++n;
  return n;
}

void reset_calls(const std::filesystem::path& dir) {
  std::filesystem::remove_all(dir / "calls");
  std::filesystem::create_directories(dir / "calls");
}

// A plan of 2 scenarios x 2 seeds with a built-in estimator and an external program that
// hangs (sleeps, after writing its pid) on every call after the first while DIR/hang exists:
// the run is certainly mid-way when the test stops it.
struct Plan {
  std::filesystem::path dir;
  std::string args(const std::filesystem::path& out) const {
    const auto example = std::filesystem::path(NAVBENCH_SOURCE_DIR) / "docs/examples/interpolate_references.py";
    const std::string external = fmt::format(
        "n=$(ls {0}/calls | wc -l); touch {0}/calls/$n; "
        "if [ $n -ge 1 ] && [ -f {0}/hang ]; then echo $$ > {0}/hang.pid; sleep 60; fi; python3 {1} {{in}} {{out}}",
        dir.string(), example.string());
    return fmt::format("run --scenarios thesis_out_and_back,walk_straight_100m --seeds 2 --threads 1 --quiet "
                       "--estimators thesis-parallel-double --estimator-name ref-interp --estimator-cmd '{}' --out {}",
                       external, out.string());
  }
};

// The plan's run into dir/cut, started in the background and waited for until its external
// program hangs; the hanging program's pid (its process group's) beside it.
struct HangingRun {
  Background run;
  pid_t external = -1;
};

HangingRun start_until_it_hangs(const Plan& plan) {
  reset_calls(plan.dir);
  std::ofstream(plan.dir / "hang") << "1";
  HangingRun h{start_navbench(plan.args(plan.dir / "cut"), plan.dir / "cut.log"), -1};
  if (wait_for_file(plan.dir / "hang.pid", 30))
    h.external = std::stoi(read_file(plan.dir / "hang.pid"));
  else
    ::kill(h.run.pid, SIGKILL);  // it never reached the hang: no run left behind
  return h;
}

// The plan in a fresh folder, and its uninterrupted run in dir/whole to compare with.
Plan plan_and_its_whole_run(const std::string& name) {
  const Plan plan{fresh_dir(name)};
  reset_calls(plan.dir);
  const auto whole = run_navbench(plan.args(plan.dir / "whole"));
  EXPECT_EQ(whole.exit_code, 0) << whole.output;
  return plan;
}

TEST(Resume, SigintStopsCleanlyAndAResumeGivesTheUninterruptedResults) {
  const Plan plan = plan_and_its_whole_run("resume");
  const auto& dir = plan.dir;

  auto [run, hanging] = start_until_it_hangs(plan);
  ASSERT_GT(hanging, 0) << read_file(dir / "cut.log");
  ASSERT_EQ(::kill(run.pid, SIGINT), 0);
  EXPECT_EQ(run.wait_for_exit(), 130);
  const std::string log = read_file(dir / "cut.log");
  EXPECT_NE(log.find("navbench run --resume " + (dir / "cut").string()), std::string::npos) << log;
  EXPECT_TRUE(process_gone(hanging, 5)) << "the external program's process group was left running";
  EXPECT_TRUE(std::filesystem::exists(dir / "cut" / "run-incomplete.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "cut" / "results.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "cut/runs/thesis_out_and_back/seed1/job.json")) << "the finished job is kept";
  EXPECT_EQ(count_temporaries(dir / "cut"), 0u);

  std::filesystem::remove(dir / "hang");
  const auto resumed = run_navbench("run --quiet --resume " + (dir / "cut").string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(read_file(dir / "cut" / "results.json"), read_file(dir / "whole" / "results.json"));
  EXPECT_EQ(read_file(dir / "cut" / "scoreboard.md"), read_file(dir / "whole" / "scoreboard.md"));
  EXPECT_FALSE(std::filesystem::exists(dir / "cut" / "run-incomplete.json"));
  // the finished run has nothing left to resume
  const auto again = run_navbench("run --resume " + (dir / "cut").string());
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_NE(again.output.find("nothing to resume"), std::string::npos) << again.output;
}

TEST(Resume, AfterSigkillTheMarkerStaysTheDebrisGoesAndAResumeCompletes) {
  const Plan plan = plan_and_its_whole_run("resume_kill");
  const auto& dir = plan.dir;
  // an earlier run's outputs in the folder must not pass for this run's
  ASSERT_EQ(run_navbench(plan.args(dir / "cut")).exit_code, 0);

  auto [run, hanging] = start_until_it_hangs(plan);
  ASSERT_GT(hanging, 0) << read_file(dir / "cut.log");
  ASSERT_EQ(::kill(run.pid, SIGKILL), 0);
  EXPECT_EQ(run.wait_for_exit(), 128 + SIGKILL);
  ::kill(-hanging, SIGKILL);  // nobody is left to end the orphaned program: the test does
  EXPECT_TRUE(std::filesystem::exists(dir / "cut" / "run-incomplete.json"));
  for (const char* old : {"results.json", "scoreboard.md", "timing.json", "report.html"})
    EXPECT_FALSE(std::filesystem::exists(dir / "cut" / old)) << old << " of the earlier run was left beside the new run's files";
  // a temporary of a writer that died (a reaped child's pid runs no more)
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const auto debris = dir / "cut" / "runs" / fmt::format("results.json.tmp{}.0", dead);
  std::ofstream(debris) << "half";

  std::filesystem::remove(dir / "hang");
  const auto resumed = run_navbench("run --quiet --resume " + (dir / "cut").string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_FALSE(std::filesystem::exists(debris));
  EXPECT_EQ(read_file(dir / "cut" / "results.json"), read_file(dir / "whole" / "results.json"));
}

TEST(Resume, AFolderWithoutARunIsNamedAndResumeTakesNoPlanOptions) {
  const auto dir = fresh_dir("resume_none");
  const auto r = run_navbench("run --resume " + dir.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("holds no interrupted navbench run"), std::string::npos) << r.output;
  EXPECT_EQ(run_navbench("run --resume " + dir.string() + " --seeds 3").exit_code, 2);
  EXPECT_EQ(run_navbench("run --resume " + dir.string() + " --scenarios thesis_out_and_back").exit_code, 2);
}

}  // namespace
}  // namespace navbench
