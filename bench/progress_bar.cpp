#include "bench/progress_bar.h"

#include <unistd.h>

#include <cstdio>

namespace navbench::bench {

ProgressBar::ProgressBar(std::size_t total, bool quiet) : total_(total), enabled_(!quiet && ::isatty(STDERR_FILENO)) {}

void ProgressBar::done(const std::string& what) {
  const std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  if (!enabled_) return;
  constexpr std::size_t kWidth = 30;
  const std::size_t filled = total_ ? kWidth * done_ / total_ : kWidth;
  std::fprintf(stderr, "\r[%s%s] %zu/%zu %s   ", std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(), done_,
               total_, what.c_str());
  if (done_ == total_) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

}  // namespace navbench::bench
