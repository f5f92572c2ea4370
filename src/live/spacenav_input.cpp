// The SpaceMouse through spacenavd and libspnav (docs/live.md). spacenavd sends an event only when
// a value changes, so the last deflection is latched and the connection itself is the proof of
// life; a hang-up of the daemon's socket makes the input kLost at once.
//
// libspnav is opened with dlopen when a spacenav input is made, not linked: it is built with
// X11 support and pulls libX11, libxcb and four more libraries into every process, which cost
// each `mdesc lint` or `mdesc ground` a millisecond of start-up for a device it never opens.
// spnav.h still gives the types.
#include <dlfcn.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>

#include <atomic>
#include <cstdlib>

#include "backends.hpp"
// Last: spnav.h pulls in Xlib.h, whose macros (Success, None, Status) break Eigen's headers.
#include <spnav.h>
#undef Status  // Xlib's; diag::Status is meant below

namespace mdesc::live::detail {
namespace {

// libspnav keeps its one connection in globals: one input per process.
std::atomic<bool> g_spnav_in_use{false};

/// The libspnav functions the input calls, from the library loaded at run time.
struct SpnavApi {
  int (*open)() = nullptr;
  int (*close)() = nullptr;
  int (*fd)() = nullptr;
  int (*poll_event)(spnav_event*) = nullptr;
  int (*client_name)(const char*) = nullptr;
};

template <class F>
bool bind(void* library, const char* name, F& f) {
  f = reinterpret_cast<F>(::dlsym(library, name));
  return f != nullptr;
}

/// spacenavd or libspnav cannot be used (MD0903).
diag::Diagnostic device_failure(std::string message) {
  return diag::failure(diag::DiagId::DeviceUnavailable, std::move(message));
}

/// Loads libspnav once (the handle stays open for the process: its globals are the
/// connection). Fails when the library or one of its functions is missing.
const diag::Expected<const SpnavApi*>& spnav_api() {
  static SpnavApi api;
  static const diag::Expected<const SpnavApi*> loaded = []() -> diag::Expected<const SpnavApi*> {
    void* library = nullptr;
    // The runtime name first (libspnav0), then the development link, then where CMake found it.
    for (const char* name : {"libspnav.so.0", "libspnav.so", MDESC_SPNAV_LIBRARY_PATH})
      if ((library = ::dlopen(name, RTLD_NOW | RTLD_LOCAL))) break;
    if (!library) {
      const char* why = ::dlerror();
      return device_failure(
          fmt::format("cannot load libspnav ({}); install libspnav0", why ? why : "not found"));
    }
    if (!bind(library, "spnav_open", api.open) || !bind(library, "spnav_close", api.close) ||
        !bind(library, "spnav_fd", api.fd) || !bind(library, "spnav_poll_event", api.poll_event) ||
        !bind(library, "spnav_client_name", api.client_name))
      return device_failure(
          "libspnav lacks a function mdesc calls (spnav_open, spnav_close, "
          "spnav_fd, spnav_poll_event, spnav_client_name): too old a version?");
    return &api;
  }();
  return loaded;
}

std::string socket_description() {
  if (const char* env = std::getenv("SPNAV_SOCKET")) return env;
  return "spacenavd's socket";
}

class SpacenavInput final : public Input {
 public:
  SpacenavInput(const SpacenavOptions& o, const SpnavApi& api)
      : api_(api), options_(o), where_(socket_description()) {}

  ~SpacenavInput() override {
    close_connection();
    g_spnav_in_use.store(false);
  }

  std::string describe() const override { return fmt::format("spacenav ({})", where_); }

  void poll(Clock::time_point now, InputPoll& out) override {
    if (out.state != InputState::kActive) return;
    if (!open_) {
      lose(out, "not connected to spacenavd");
      return;
    }
    spnav_event ev{};
    int drained = 0;
    while (drained < options_.max_events_per_poll && api_.poll_event(&ev) != 0) {
      ++drained;
      if (ev.type == SPNAV_EVENT_MOTION) {
        const std::array<int, 6> d{ev.motion.x,  ev.motion.y,  ev.motion.z,
                                   ev.motion.rx, ev.motion.ry, ev.motion.rz};
        out.command = map_spacenav_motion(d, options_);
        out.has_command = true;
        if (!out.command.all_finite()) out.invalid = true;
      } else if (ev.type == SPNAV_EVENT_BUTTON && ev.button.press) {
        const int b = ev.button.bnum;
        if (b >= 0 && static_cast<std::size_t>(b) < options_.buttons.size() &&
            options_.buttons[static_cast<std::size_t>(b)]) {
          out.events.push_back(*options_.buttons[static_cast<std::size_t>(b)]);
        }
      }
    }
    // libspnav reports "no event" both when idle and at end of stream; only the socket tells
    // them apart. POLLRDHUP is set once the daemon closed its end (killed or stopped).
    pollfd p{api_.fd(), POLLIN | POLLRDHUP, 0};
    if (::poll(&p, 1, 0) > 0 && (p.revents & (POLLRDHUP | POLLHUP | POLLERR | POLLNVAL))) {
      lose(out, "spacenavd closed the connection");
      return;
    }
    out.last_heard = now;
  }

  diag::Status connect() {
    if (api_.open() == -1)
      return device_failure(
          fmt::format("cannot connect to spacenavd ({}); is the daemon running?", where_));
    open_ = true;
    api_.client_name("mdesc live");
    // The daemon's socket must not leak into processes started later.
    fcntl(api_.fd(), F_SETFD, FD_CLOEXEC);
    return {};
  }

 private:
  void lose(InputPoll& out, std::string why) {
    out.finish(InputState::kLost, std::move(why));
    close_connection();
  }

  void close_connection() {
    if (open_) api_.close();
    open_ = false;
  }

  const SpnavApi& api_;
  SpacenavOptions options_;
  std::string where_;
  bool open_ = false;
};

}  // namespace

diag::Expected<std::unique_ptr<Input>> make_spacenav_input(const SpacenavOptions& options) {
  if (g_spnav_in_use.exchange(true))
    return device_failure(
        "only one spacenav input can be open in a process (libspnav has one connection)");
  const auto& api = spnav_api();
  if (!api) {
    g_spnav_in_use.store(false);
    return api.error();
  }
  auto in = std::make_unique<SpacenavInput>(options, **api);
  if (auto connected = in->connect(); !connected)
    return std::move(connected).error();  // the destructor releases the slot
  return std::unique_ptr<Input>(std::move(in));
}

}  // namespace mdesc::live::detail
