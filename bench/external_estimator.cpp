#include "bench/external_estimator.h"

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include "bench/interrupt.h"
#include "common/error.h"
#include "common/track_io.h"
#include "estimator/estimate_io.h"

namespace navbench::bench {
namespace {

std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string substitute(std::string command, const std::string& key, const std::string& value) {
  for (std::size_t pos; (pos = command.find(key)) != std::string::npos;) command.replace(pos, key.size(), shell_quote(value));
  return command;
}

std::string tail_of(const std::filesystem::path& file, std::size_t max_chars) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  if (text.size() > max_chars) text = "..." + text.substr(text.size() - max_chars);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

// Runs `sh -c command` in its own process group with output to `log`; returns the wait status
// or throws on time-out (after killing the group).
int run_with_timeout(const std::string& command, const std::filesystem::path& cwd, const std::filesystem::path& log,
                     double timeout_s) {
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("cannot fork");
  if (pid == 0) {
    ::setpgid(0, 0);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null_in = ::open("/dev/null", O_RDONLY);
    if (fd >= 0) {
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
    }
    if (null_in >= 0) ::dup2(null_in, STDIN_FILENO);
    if (::chdir(cwd.c_str()) != 0) ::_exit(126);
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::setpgid(pid, pid);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  while (true) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) return status;
    if (interrupt_requested()) {  // the run is stopping: the program's whole group goes with it
      ::kill(-pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      throw Interrupted();
    }
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(-pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      throw std::runtime_error(fmt::format("timed out after {} s (killed)", timeout_s));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}


// A private folder for one external run: a copy of the recording and an empty output folder,
// removed when the run ends, however it ends.
class Scratch {
 public:
  explicit Scratch(const std::filesystem::path& recording_dir) {
    std::string pattern = (std::filesystem::temp_directory_path() / "navbench-external-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("cannot make a scratch folder in " + pattern);
    root_ = pattern;
    std::filesystem::copy(recording_dir, in(), std::filesystem::copy_options::recursive);
    std::filesystem::create_directories(out());
  }
  ~Scratch() {
    std::error_code ignored;
    std::filesystem::remove_all(root_, ignored);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  std::filesystem::path root() const { return root_; }
  std::filesystem::path in() const { return root_ / "recording"; }
  std::filesystem::path out() const { return root_ / "out"; }

 private:
  std::filesystem::path root_;
};

// Moves what the program wrote into the run's folder (replacing an earlier run's files).
void collect_outputs(const std::filesystem::path& from, const std::filesystem::path& to) {
  for (const auto& entry : std::filesystem::directory_iterator(from)) {
    const auto target = to / entry.path().filename();
    std::filesystem::remove_all(target);
    std::filesystem::copy(entry.path(), target, std::filesystem::copy_options::recursive);
  }
}

}  // namespace

void run_external_estimator(const ExternalEstimator& estimator, const std::filesystem::path& recording_dir,
                            const std::filesystem::path& out_dir) {
  std::filesystem::create_directories(out_dir);
  for (const char* stale : {"estimate.csv", "estimate.tum", "estimate_causal.csv", "estimate_causal.tum", "estimate.json", "stderr.log"})
    std::filesystem::remove(out_dir / stale);
  const Scratch scratch(recording_dir);
  const std::string command = substitute(substitute(estimator.command, "{in}", scratch.in().string()), "{out}", scratch.out().string());
  const auto log = out_dir / "stderr.log";
  const std::string prefix = fmt::format("external estimator '{}'", estimator.name);
  int status = 0;
  try {
    status = run_with_timeout(command, scratch.root(), log, estimator.timeout_s);
  } catch (const Interrupted&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(fmt::format("{} {}; output: {}", prefix, e.what(), tail_of(log, 400)));
  }
  collect_outputs(scratch.out(), out_dir);
  if (WIFSIGNALED(status))
    throw std::runtime_error(fmt::format("{} was killed by signal {}; output: {}", prefix, WTERMSIG(status), tail_of(log, 400)));
  if (WEXITSTATUS(status) != 0)
    throw std::runtime_error(fmt::format("{} exited with code {}; output: {}", prefix, WEXITSTATUS(status), tail_of(log, 400)));
  const auto csv = out_dir / "estimate.csv", tum = out_dir / "estimate.tum";
  if (!std::filesystem::exists(csv) && !std::filesystem::exists(tum))
    throw std::runtime_error(fmt::format("{} wrote neither {} nor {}", prefix, csv.string(), tum.string()));
  try {
    read_track(std::filesystem::exists(csv) ? csv : tum);
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("{} wrote a malformed track: {}", prefix, e.what()));
  }
  if (std::filesystem::exists(out_dir / "estimate.json")) {
    try {
      estimator::read_estimate_json(out_dir / "estimate.json");
    } catch (const std::exception& e) {
      throw std::runtime_error(fmt::format("{} wrote a malformed estimate.json: {}", prefix, e.what()));
    }
  }
}

}  // namespace navbench::bench
