#include "interrupt.h"

#include <signal.h>

#include <atomic>

namespace bps::cli {

namespace {

// Lock-free, hence safe to store from a signal handler.
std::atomic<bool> interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void HandleInterrupt(int) {
  interrupted.store(true, std::memory_order_relaxed);
  signal(SIGINT, SIG_DFL);  // async-signal-safe; a second Ctrl-C terminates
}

}  // namespace

void InstallInterruptHandler() {
  interrupted.store(false);
  struct sigaction action = {};
  action.sa_handler = HandleInterrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
}

bool InterruptRequested() { return interrupted.load(std::memory_order_relaxed); }

}  // namespace bps::cli
