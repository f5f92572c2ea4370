#include "mdesc/live/signal.hpp"

#include <stdexcept>

namespace mdesc::live {
namespace {

// Signal dispositions are process-wide, so the flag they write is too. Lock-free atomics are
// async-signal-safe.
std::atomic<int> g_stop_signal{0};
std::atomic<bool> g_installed{false};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_stop_signal(int signo) {
  // The first signal is the one reported; a second one must not change the exit code.
  int none = 0;
  g_stop_signal.compare_exchange_strong(none, signo);
}

}  // namespace

std::vector<int> stop_signals() {
  std::vector<int> s{SIGHUP,  SIGINT,    SIGQUIT, SIGTERM, SIGUSR1, SIGUSR2,
                     SIGALRM, SIGVTALRM, SIGPROF, SIGXCPU, SIGXFSZ, SIGIO};
#ifdef SIGPWR
  s.push_back(SIGPWR);
#endif
#ifdef SIGSTKFLT
  s.push_back(SIGSTKFLT);
#endif
#ifdef SIGRTMIN
  for (int r = SIGRTMIN; r <= SIGRTMAX; ++r) s.push_back(r);
#endif
  return s;
}

SignalStop::SignalStop() {
  if (g_installed.exchange(true)) {
    throw std::logic_error("mdesc::live::SignalStop: only one may exist at a time");
  }
  g_stop_signal.store(0);
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: the loop's sleep returns EINTR at once
  for (const int signo : stop_signals()) {
    struct sigaction old {};
    if (sigaction(signo, nullptr, &old) != 0) continue;
    if (old.sa_handler == SIG_IGN && signo != SIGINT && signo != SIGTERM) continue;
    if (sigaction(signo, &sa, &old) == 0) saved_.push_back({signo, old});
  }
}

SignalStop::~SignalStop() {
  for (const Saved& s : saved_) sigaction(s.signo, &s.old, nullptr);
  g_installed.store(false);
}

const std::atomic<int>& SignalStop::flag() const { return g_stop_signal; }

}  // namespace mdesc::live
