// --input keyboard (docs/live.md): keys from the controlling terminal in raw mode, through the
// KeyboardMapper. The open terminal is the proof of life: an idle keyboard is not a fault, its
// command has decayed to zero. The terminal's settings are put back whatever way the run ends:
// the destructor (every return of `mdesc live`, stop signals included, since their handler only
// raises the loop's flag), exit(), and the crash signals, which restore and then re-raise.
#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>

#include "backends.hpp"
#include "mdesc/live/keyboard.hpp"

namespace mdesc::live::detail {
namespace {

// The terminal's settings before raw mode, for the restorers that have no object at hand.
// Written before g_raw is set and only read while it is.
termios g_saved{};
int g_fd = -1;
std::atomic<bool> g_raw{false};
std::atomic<bool> g_in_use{false};
static_assert(std::atomic<bool>::is_always_lock_free);

constexpr std::array<int, 6> kCrashSignals{SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGTRAP};
std::array<struct sigaction, kCrashSignals.size()> g_crash_old{};

// Async-signal-safe: tcsetattr is.
void restore_terminal() {
  if (g_raw.exchange(false)) ::tcsetattr(g_fd, TCSAFLUSH, &g_saved);
}

extern "C" void restore_at_exit() { restore_terminal(); }

extern "C" void restore_on_crash(int signo) {
  restore_terminal();
  for (std::size_t i = 0; i < kCrashSignals.size(); ++i) {
    if (kCrashSignals[i] == signo) ::sigaction(signo, &g_crash_old[i], nullptr);
  }
  // Delivered to the previous disposition once this handler returns (a real fault also
  // repeats when its instruction runs again).
  ::raise(signo);
}

/// The terminal cannot be used (MD0903).
diag::Diagnostic terminal_failure(std::string message) {
  return diag::failure(diag::DiagId::DeviceUnavailable, std::move(message));
}

class KeyboardInput final : public Input {
 public:
  KeyboardInput(int fd, bool owned, std::string name, const KeyboardOptions& o)
      : fd_(fd), owned_(owned), name_(std::move(name)), mapper_(o) {}

  ~KeyboardInput() override {
    restore_terminal();
    for (std::size_t i = 0; i < kCrashSignals.size() && crash_handlers_; ++i) {
      ::sigaction(kCrashSignals[i], &g_crash_old[i], nullptr);
    }
    if (owned_) ::close(fd_);
    g_in_use.store(false);
  }

  /// Raw mode: no line editing, no echo, reads that return at once; ISIG kept, so that ^C and
  /// ^\ still raise SIGINT and SIGQUIT, which stop the arm. ^Z is disabled: a stopped mdesc
  /// would leave the terminal raw.
  diag::Status enter_raw() {
    if (::tcgetpgrp(fd_) != ::getpgrp())
      return terminal_failure(
          fmt::format("{} is not in the foreground (run mdesc live as a foreground job)", name_));
    termios raw{};
    if (::tcgetattr(fd_, &g_saved) != 0)
      return terminal_failure(
          fmt::format("cannot read the settings of {}: {}", name_, std::strerror(errno)));
    raw = g_saved;
    raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO | ECHONL | IEXTEN);
    raw.c_lflag |= ISIG;
    raw.c_iflag &= ~static_cast<tcflag_t>(IXON | ICRNL | INLCR | IGNCR);
    raw.c_cc[VMIN] = 0;
    raw.c_cc[VTIME] = 0;
    raw.c_cc[VSUSP] = _POSIX_VDISABLE;
    g_fd = fd_;
    static const bool registered = std::atexit(restore_at_exit) == 0;
    (void)registered;
    struct sigaction sa {};
    sa.sa_handler = restore_on_crash;
    sigemptyset(&sa.sa_mask);
    for (std::size_t i = 0; i < kCrashSignals.size(); ++i) {
      ::sigaction(kCrashSignals[i], &sa, &g_crash_old[i]);
    }
    crash_handlers_ = true;
    if (::tcsetattr(fd_, TCSANOW, &raw) != 0)
      return terminal_failure(
          fmt::format("cannot switch {} to raw mode: {}", name_, std::strerror(errno)));
    g_raw.store(true);
    return {};
  }

  std::string describe() const override { return fmt::format("keyboard ({})", name_); }

  void poll(Clock::time_point now, InputPoll& out) override {
    if (out.state != InputState::kActive) return;
    out.has_command = true;
    // Bounded drain, as the other inputs: a few reads per cycle.
    for (int i = 0; i < 4; ++i) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 0) <= 0) break;
      if (p.revents & (POLLHUP | POLLERR | POLLNVAL)) {
        out.finish(InputState::kLost, fmt::format("{} hung up", name_));
        return;
      }
      std::array<char, 256> buf{};
      const ssize_t n = ::read(fd_, buf.data(), buf.size());
      if (n < 0 && (errno == EINTR || errno == EAGAIN)) break;
      if (n < 0) {
        out.finish(InputState::kLost,
                   fmt::format("cannot read {}: {}", name_, std::strerror(errno)));
        return;
      }
      for (ssize_t k = 0; k < n; ++k)
        mapper_.feed(buf[static_cast<std::size_t>(k)], now, out.events);
      if (n < static_cast<ssize_t>(buf.size())) break;
    }
    out.last_heard = now;  // the terminal is open: alive, even with no key pressed
    out.command = mapper_.command(now);
    if (mapper_.quit()) out.finish(InputState::kEnded, "q pressed");
  }

 private:
  int fd_;
  bool owned_;
  std::string name_;
  KeyboardMapper mapper_;
  bool crash_handlers_ = false;
};

}  // namespace

diag::Expected<std::unique_ptr<Input>> make_keyboard_input(int stdin_fd,
                                                           const KeyboardOptions& options) {
  if (g_in_use.exchange(true))
    return terminal_failure("only one keyboard input can be open in a process");
  std::unique_ptr<KeyboardInput> in;
  if (::isatty(stdin_fd) == 1) {
    in = std::make_unique<KeyboardInput>(stdin_fd, false, "standard input", options);
  } else {
    const int fd = ::open("/dev/tty", O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
      g_in_use.store(false);
      return terminal_failure(fmt::format(
          "no terminal to read keys from (standard input is not a terminal and /dev/tty cannot "
          "be opened: {}); run it in a terminal, or use --input ndjson:- for commands on a pipe",
          std::strerror(errno)));
    }
    in = std::make_unique<KeyboardInput>(fd, true, "/dev/tty", options);
  }
  if (auto raw = in->enter_raw(); !raw) return std::move(raw).error();  // the destructor restores
  return std::unique_ptr<Input>(std::move(in));
}

}  // namespace mdesc::live::detail
