// The signal plumbing of interrupt.hpp. The handler does only what POSIX
// allows in one (async-signal-safe): store to a lock-free atomic and write(2).
#include "interrupt.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstring>

namespace ringsim::cli {
namespace {

std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the handler needs a lock-free flag");

struct sigaction g_old_int, g_old_term;

extern "C" void OnSignal(int sig) {
  g_signal.store(sig, std::memory_order_relaxed);
  static const char kMessage[] =
      "\nringsim: stop requested; finishing the evaluations under way (send the signal again to stop at once)\n";
  const ssize_t ignored = ::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
  (void)ignored;
}

}  // namespace

InterruptScope::InterruptScope() {
  g_signal.store(0);
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  // SA_RESETHAND: the first signal asks politely, a second one takes the
  // default action (the journal is flushed per evaluation, so little is lost).
  sa.sa_flags = SA_RESETHAND | SA_RESTART;
  sigaction(SIGINT, &sa, &g_old_int);
  sigaction(SIGTERM, &sa, &g_old_term);
}

InterruptScope::~InterruptScope() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

bool InterruptRequested() { return g_signal.load(std::memory_order_relaxed) != 0; }

int InterruptSignal() { return g_signal.load(std::memory_order_relaxed); }

int InterruptExitCode() {
  const int sig = InterruptSignal();
  return 128 + (sig != 0 ? sig : SIGINT);
}

}  // namespace ringsim::cli
