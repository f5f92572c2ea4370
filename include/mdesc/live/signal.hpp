#pragma once
// SIGINT/SIGTERM as a stop flag for run_loop. The handler only stores the signal number in an
// atomic (async-signal-safe); the loop sees it within one cycle (the sleep is interrupted) and
// stops the arm. The CLI then exits 130.

#include <atomic>
#include <csignal>

namespace mdesc::live {

/// Installs handlers for SIGINT and SIGTERM while alive and restores the previous ones after.
/// Only one may exist at a time (signal dispositions are per process).
class SignalStop {
 public:
  SignalStop();
  ~SignalStop();
  SignalStop(const SignalStop&) = delete;
  SignalStop& operator=(const SignalStop&) = delete;

  /// 0 until a signal arrives, then its number. Pass to run_loop().
  const std::atomic<int>& flag() const;

 private:
  struct sigaction old_int_ {}, old_term_{};
};

}  // namespace mdesc::live
