#pragma once
// Wall-clock time for the bench's timing report (`--timing`): the steady clock, which no
// clock adjustment moves.
#include <chrono>

namespace navbench::bench {

// Seconds from `start` until now (s).
inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace navbench::bench
