#include "framework/common/interruption.h"

#include <atomic>
#include <csignal>
#include <ctime>

namespace caper {
namespace {

// Lock-free, so that a signal handler may store to it.
std::atomic<int> stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<long>::is_always_lock_free);

std::atomic<long> first_signal_ms{0};

long MonotonicMilliseconds() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);  // async-signal-safe
  return now.tv_sec * 1000L + now.tv_nsec / 1000000L;
}

// The first signal requests the stop. One signal often arrives twice (timeout(1) and a shell
// signal the process and then its group), so only a second one more than a second later ends
// the process at once, for a computation that does not check.
extern "C" void HandleStopSignal(int signal_number) {
  const long now = MonotonicMilliseconds();
  if (!StopRequested()) {
    first_signal_ms.store(now, std::memory_order_relaxed);
    RequestStop(signal_number);
  } else if (now - first_signal_ms.load(std::memory_order_relaxed) > 1000) {
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
  }
}

}  // namespace

void RequestStop(int signal_number) {
  stop_signal.store(signal_number == 0 ? -1 : signal_number, std::memory_order_relaxed);
}

bool StopRequested() { return stop_signal.load(std::memory_order_relaxed) != 0; }

int StopSignal() {
  const int s = stop_signal.load(std::memory_order_relaxed);
  return s < 0 ? 0 : s;
}

void InstallStopHandlers() {
  struct sigaction action {};
  action.sa_handler = HandleStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

}  // namespace caper
