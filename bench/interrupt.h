#pragma once
// SIGINT and SIGTERM during a run: the first asks the run to stop cleanly (running jobs are
// abandoned at their next check, external programs' process groups ended, temporary files
// removed by their writers, finished jobs kept for --resume); a second one ends the process
// at once, as an impatient user expects.
#include <stdexcept>
#include <string>

namespace navbench::bench {

// Thrown where a run notices the request; it is never caught as an estimator's failure.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(const std::string& what = "interrupted") : std::runtime_error(what) {}
};

// Installs the handlers (idempotent). Only `navbench run` does: the other commands write a
// single output atomically and may die where they stand.
void install_interrupt_handlers();
bool interrupt_requested();
int interrupt_signal();  // the signal that asked (SIGINT or SIGTERM), 0 when none
void throw_if_interrupted();

// For tests: as if a signal had arrived (sig), or forget it (0).
void set_interrupt_for_test(int sig);

}  // namespace navbench::bench
