#pragma once
// Operator inputs behind one interface (docs/live.md): spacenav (libspnav + spacenavd), ros
// (/spacenav/twist), keyboard (the terminal in raw mode), ndjson:- (standard input) and
// replay:FILE (a recorded trace in real time).
// Every input is polled once per cycle, never blocks, drains everything pending and latches
// the last command: the loop samples it on its own clock, whatever the input's event rate.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mdesc/diag/expected.hpp"
#include "mdesc/live/keyboard.hpp"
#include "mdesc/live/types.hpp"

namespace mdesc::live {

enum class InputState : std::uint8_t {
  kActive,  ///< connected (or streaming) and usable
  kLost,    ///< the source went away (daemon killed, publisher gone, read error); final
  kEnded,   ///< the source finished normally (end of file, end of the replayed trace); final
};

/// What an input reports in one poll. The caller owns it and reuses it every cycle (the
/// vectors keep their capacity), so that polling does not allocate in steady state.
struct InputPoll {
  InputState state = InputState::kActive;
  bool has_command = false;  ///< a command has been latched (false: nothing received yet)
  Twist command;             ///< the latched command in the base frame (m/s, rad/s)
  /// Last proof that the source is alive: the last message of a streaming source, or "now"
  /// for a connection that is known to be up (spacenavd sends nothing while the knob is still).
  Clock::time_point last_heard{};
  bool invalid = false;  ///< data received since the last poll was non-finite or malformed
  std::vector<OperatorEvent> events;         ///< events since the last poll, in arrival order
  std::vector<trace::ObjectUpdate> objects;  ///< attribute changes since the last poll (replay)
  std::vector<std::string> commits;          ///< explicit commits since the last poll (replay)
  std::vector<std::string> notices;          ///< new problems since the last poll ("stdin:3: ...")
  std::string detail;                        ///< why the state is kLost / kEnded

  /// The final state (kLost or kEnded) and why; the latch drops to "no command", zero.
  void finish(InputState final_state, std::string why) {
    state = final_state;
    detail = std::move(why);
    has_command = false;
    command = Twist::zero();
  }

  /// Clears the per-poll parts (events, notices, invalid); keeps the latch and the state.
  void begin_poll() {
    events.clear();
    objects.clear();
    commits.clear();
    notices.clear();
    invalid = false;
  }
};

/// One operator input. Implementations are not thread-safe; the loop calls them from its thread.
class Input {
 public:
  virtual ~Input() = default;
  /// For messages: "spacenav (/run/spnav.sock)", "replay (walk.trace.ndjson)".
  virtual std::string describe() const = 0;
  /// Drains what is pending without blocking and updates `out` (see InputPoll::begin_poll).
  virtual void poll(Clock::time_point now, InputPoll& out) = 0;
};

// ---- shaping: device axes -> operator frame O (REP-103) -> base frame B -------------------

/// A signed permutation of the six device axes (x, y, z, rx, ry, rz), written as the source of
/// each output axis vx, vy, vz, wx, wy, wz: "z,-x,y,rz,-rx,ry" (ROS' spacenav_node, the default).
struct AxisMap {
  std::array<std::uint8_t, 6> source{2, 0, 1, 5, 3, 4};  ///< device axis feeding each output
  std::array<std::int8_t, 6> sign{1, -1, 1, 1, -1, 1};   ///< +1 or -1

  /// Output = sign * device[source] per axis.
  std::array<double, 6> apply(const std::array<double, 6>& device) const;
  /// Back to the "z,-x,y,rz,-rx,ry" form.
  std::string to_string() const;
};

/// Parses "z,-x,y,rz,-rx,ry": six comma-separated names from x y z rx ry rz, each optionally
/// negated; every device axis at most once. Fails with MD0900 otherwise.
diag::Expected<AxisMap> parse_axis_map(std::string_view text);

/// How a normalised operator command (each axis in [-1, 1], REP-103 operator frame O) becomes a
/// base-frame velocity: dead zone, scale, then the rotation R_BO.
struct CommandShaping {
  double dead_zone = 0.05;     ///< fraction of full deflection ignored around zero, in [0, 1)
  double linear_scale = 0.15;  ///< m/s at full deflection
  double angular_scale = 0.5;  ///< rad/s at full deflection
  Eigen::Quaterniond q_BO = Eigen::Quaterniond::Identity();  ///< operator frame O in base B

  /// v_B = R_BO * (linear_scale * dz(n[0..2])), w_B = R_BO * (angular_scale * dz(n[3..5]));
  /// dz() zeroes |n| < dead_zone and rescales the rest so the output stays continuous.
  Twist shape(const std::array<double, 6>& normalised_O) const;
};

/// The SpaceMouse through spacenavd (libspnav). The daemon's socket comes from $SPNAV_SOCKET,
/// else `socket = PATH` in /etc/spnavrc, else /var/run/spnav.sock (libspnav's rules).
struct SpacenavOptions {
  AxisMap axes;               ///< device axes to REP-103 (default: as spacenav_node)
  double full_scale = 350.0;  ///< device units at full deflection (350 .. 512 by model)
  CommandShaping shaping;
  /// Event of each button (index = button number); buttons beyond the list are ignored.
  std::vector<std::optional<OperatorEvent>> buttons{OperatorEvent::kGrasp, OperatorEvent::kRelease};
  int max_events_per_poll = 4096;  ///< bounds the drain; more is left for the next cycle
};

/// Device units (x, y, z, rx, ry, rz as spacenavd reports them) to a base-frame velocity:
/// axis map, division by full scale, clamp to [-1, 1], then `shaping`.
Twist map_spacenav_motion(const std::array<int, 6>& device, const SpacenavOptions& options);

/// geometry_msgs/Twist on a ROS topic (spacenav_node's /spacenav/twist: REP-103, normalised).
struct RosInputOptions {
  std::string topic = "/spacenav/twist";
  CommandShaping shaping;
};

/// Options for every kind of input; each kind uses its part.
struct InputOptions {
  SpacenavOptions spacenav;
  RosInputOptions ros;
  KeyboardOptions keyboard;
  std::string stdin_name = "<stdin>";  ///< name used in messages about ndjson:- lines
  int stdin_fd = 0;  ///< descriptor read by ndjson:- (tests pass a pipe); keyboard uses it if a tty
};

/// --input value: "spacenav", "ros", "keyboard", "ndjson:-" or "replay:FILE".
struct InputSpec {
  enum class Kind : std::uint8_t {
    kSpacenav,
    kRos,
    kKeyboard,
    kNdjson,
    kReplay
  } kind = Kind::kNdjson;
  std::string argument;  ///< the FILE of replay:FILE
};

/// Parses an --input value; fails with MD0900 ("unknown input 'foo'; expected ...") otherwise.
diag::Expected<InputSpec> parse_input_spec(std::string_view text);

/// Opens an input. Fails (never blocks for long) when the daemon, ROS or (keyboard) a terminal
/// is missing, or when mdesc was built without that backend (see built_with_spacenav /
/// built_with_ros): MD0903; when the replayed file cannot be read (MD0901) or holds a bad line
/// (MD0700, the message naming its place).
diag::Expected<std::unique_ptr<Input>> open_input(const InputSpec& spec,
                                                  const InputOptions& options);

/// True when this build has the libspnav backend.
bool built_with_spacenav();
/// True when this build has the ROS 1 backends (ros input, ros arm).
bool built_with_ros();

}  // namespace mdesc::live
