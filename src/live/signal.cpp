#include "mdesc/live/signal.hpp"

#include <stdexcept>

namespace mdesc::live {
namespace {

// Signal dispositions are process-wide, so the flag they write is too. Lock-free atomics are
// async-signal-safe.
std::atomic<int> g_stop_signal{0};
std::atomic<bool> g_installed{false};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_stop_signal(int signo) { g_stop_signal.store(signo); }

}  // namespace

SignalStop::SignalStop() {
  if (g_installed.exchange(true)) {
    throw std::logic_error("mdesc::live::SignalStop: only one may exist at a time");
  }
  g_stop_signal.store(0);
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: the loop's sleep returns EINTR at once
  sigaction(SIGINT, &sa, &old_int_);
  sigaction(SIGTERM, &sa, &old_term_);
}

SignalStop::~SignalStop() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
  g_installed.store(false);
}

const std::atomic<int>& SignalStop::flag() const { return g_stop_signal; }

}  // namespace mdesc::live
