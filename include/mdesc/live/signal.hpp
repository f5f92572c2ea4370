#pragma once
// Terminating signals as a stop flag for run_loop. The handler only stores the signal number
// in an atomic (async-signal-safe); the loop sees it within one cycle (the sleep is
// interrupted) and stops the arm. The CLI then exits 128 + the signal's number (130: SIGINT).

#include <atomic>
#include <csignal>
#include <vector>

#include "mdesc/source/noncopyable.hpp"

namespace mdesc::live {

/// The signals SignalStop catches: every signal whose default action ends the process and that
/// another process (or the terminal, a timer, a resource limit) sends: SIGHUP, SIGINT, SIGQUIT,
/// SIGTERM, SIGUSR1, SIGUSR2, SIGALRM, SIGVTALRM, SIGPROF, SIGXCPU, SIGXFSZ, SIGIO, SIGPWR and
/// the real-time signals. Not the faults of the process itself (SIGSEGV, SIGBUS, SIGFPE,
/// SIGILL, SIGABRT, SIGTRAP, SIGSYS: nothing can go on after them), not SIGKILL/SIGSTOP (they
/// cannot be caught), not SIGPIPE (mdesc ignores it; writes fail with EPIPE).
std::vector<int> stop_signals();

/// Installs the handler for stop_signals() while alive and restores the previous dispositions
/// after. SIGINT and SIGTERM are always caught; another signal that was ignored when mdesc
/// started (nohup's SIGHUP) stays ignored. Only one may exist at a time (dispositions are per
/// process).
class SignalStop : source::NonCopyable {
 public:
  SignalStop();
  ~SignalStop();

  /// 0 until a signal arrives, then its number. Pass to run_loop().
  const std::atomic<int>& flag() const;

 private:
  struct Saved {
    int signo;
    struct sigaction old;
  };
  std::vector<Saved> saved_;
};

}  // namespace mdesc::live
