#pragma once
// A progress bar on a terminal (stderr) for runs of many jobs; nothing when quiet or when
// stderr is redirected (a log file gets no carriage returns). Safe to call from any thread.
#include <cstddef>
#include <mutex>
#include <string>

namespace navbench::bench {

class ProgressBar {
 public:
  ProgressBar(std::size_t total, bool quiet);
  void done(const std::string& what);  // one job finished; `what` names it

 private:
  std::mutex mutex_;
  std::size_t total_, done_ = 0;
  bool enabled_;
};

}  // namespace navbench::bench
