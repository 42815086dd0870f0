#include "bench/interrupt.h"

#include <atomic>
#include <csignal>

namespace navbench::bench {
namespace {

// lock-free atomics are async-signal-safe; the handler only stores and re-raises
std::atomic<int> requested{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_stop_signal(int sig) {
  if (requested.exchange(sig) != 0) {  // the second signal: stop now, with the signal's status
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
}

}  // namespace

void install_interrupt_handlers() {
  struct sigaction action{};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // reads and waits go on; the run polls the flag
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool interrupt_requested() { return requested.load() != 0; }
int interrupt_signal() { return requested.load(); }

void throw_if_interrupted() {
  if (interrupt_requested()) throw Interrupted();
}

void set_interrupt_for_test(int sig) { requested.store(sig); }

}  // namespace navbench::bench
