#pragma once
// The keyboard input's mapping (docs/live.md, `--input keyboard`): bytes read from a terminal in
// raw mode become a base-frame velocity and operator events. A terminal reports key presses and
// auto-repeats, never releases, so each axis' command holds for a while after its last press and
// then drops to zero: holding a key (auto-repeat) keeps the arm moving, letting go stops it.
// Pure: no terminal here (keyboard_input.cpp reads the terminal and feeds this).

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "mdesc/live/types.hpp"

namespace mdesc::live {

struct KeyboardOptions {
  double linear_speed = 0.15;  ///< m/s of a pressed translation key (--linear-scale)
  double angular_speed = 0.5;  ///< rad/s of a pressed rotation key (--angular-scale)
  /// How long a first press holds its axis: longer than a terminal's auto-repeat delay (about
  /// 250 to 600 ms), so that holding a key moves without a pause before the repeats come.
  Clock::duration first_hold = std::chrono::milliseconds(600);
  /// How long each auto-repeat of a held key extends its axis: a little longer than the repeat
  /// interval (25 to 40 per second), so the arm stops this soon after the key is let go.
  Clock::duration repeat_hold = std::chrono::milliseconds(150);
};

/// What one key does; kNone for keys without a meaning.
struct KeyAction {
  enum class Kind : std::uint8_t { kNone, kAxis, kStop, kEvent, kQuit } kind = Kind::kNone;
  int axis = 0;                                 ///< kAxis: 0..2 linear x y z, 3..5 angular x y z
  int sign = 0;                                 ///< kAxis: +1 or -1
  OperatorEvent event = OperatorEvent::kGrasp;  ///< kEvent
};

/// The key map (case-insensitive): w/s +x/-x, a/d +y/-y, r/f +z/-z, i/k, j/l, u/o +/- rotation
/// about x, y, z; space stops every axis; g grasp, h release; q ends the input. Arrow keys
/// (ESC [ A..D) are handled by KeyboardMapper: up/down +x/-x, left/right +y/-y.
KeyAction key_action(char key);

/// Bytes in, command out. Feed every byte read, in order, then ask for the command of the cycle.
class KeyboardMapper {
 public:
  explicit KeyboardMapper(KeyboardOptions options = {}) : options_(options) {}

  /// One byte from the terminal at `now`. Events (grasp, release) are appended to `events`.
  void feed(char byte, Clock::time_point now, std::vector<OperatorEvent>& events);
  /// The velocity at `now`: every axis whose hold has not expired, at its speed.
  Twist command(Clock::time_point now) const;
  /// True once q was pressed.
  bool quit() const { return quit_; }

 private:
  void press(const KeyAction& a, Clock::time_point now, std::vector<OperatorEvent>& events);

  struct Axis {
    int sign = 0;               ///< 0: idle
    Clock::time_point until{};  ///< the command holds while now < until
  };
  enum class Escape : std::uint8_t { kNone, kEsc, kSequence };

  KeyboardOptions options_;
  std::array<Axis, 6> axes_{};
  Escape escape_ = Escape::kNone;
  bool quit_ = false;
};

}  // namespace mdesc::live
