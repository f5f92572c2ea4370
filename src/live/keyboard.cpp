// The keyboard's key map and hold times (include/mdesc/live/keyboard.hpp, docs/live.md).
#include "mdesc/live/keyboard.hpp"

#include <algorithm>

namespace mdesc::live {

KeyAction key_action(char key) {
  using Kind = KeyAction::Kind;
  // Pairs of keys: the first drives its axis positive, the second negative.
  static constexpr std::string_view kAxisKeys = "wsadrfikjluo";
  const char k = key >= 'A' && key <= 'Z' ? static_cast<char>(key - 'A' + 'a') : key;
  if (const auto at = kAxisKeys.find(k); k != '\0' && at != std::string_view::npos) {
    return {Kind::kAxis, static_cast<int>(at / 2), at % 2 == 0 ? 1 : -1, {}};
  }
  switch (k) {
    case ' ':
      return {Kind::kStop, 0, 0, {}};
    case 'g':
      return {Kind::kEvent, 0, 0, OperatorEvent::kGrasp};
    case 'h':
      return {Kind::kEvent, 0, 0, OperatorEvent::kRelease};
    case 'q':
      return {Kind::kQuit, 0, 0, {}};
    default:
      return {};
  }
}

void KeyboardMapper::feed(char byte, Clock::time_point now, std::vector<OperatorEvent>& events) {
  using Kind = KeyAction::Kind;
  switch (escape_) {
    case Escape::kEsc:
      // ESC [ (CSI) and ESC O (SS3, arrows in application mode) start a sequence; anything else
      // after a lone ESC is an ordinary key.
      if (byte == '[' || byte == 'O') {
        escape_ = Escape::kSequence;
        return;
      }
      escape_ = Escape::kNone;
      break;
    case Escape::kSequence:
      // Parameters and intermediates (0x20..0x3f) until the final byte (0x40..0x7e).
      if (byte >= 0x20 && byte <= 0x3f) return;
      escape_ = Escape::kNone;
      if (byte == 'A') press({Kind::kAxis, 0, 1, {}}, now, events);
      if (byte == 'B') press({Kind::kAxis, 0, -1, {}}, now, events);
      if (byte == 'D') press({Kind::kAxis, 1, 1, {}}, now, events);
      if (byte == 'C') press({Kind::kAxis, 1, -1, {}}, now, events);
      return;
    case Escape::kNone:
      break;
  }
  if (byte == '\x1b') {
    escape_ = Escape::kEsc;
    return;
  }
  press(key_action(byte), now, events);
}

void KeyboardMapper::press(const KeyAction& a, Clock::time_point now,
                           std::vector<OperatorEvent>& events) {
  using Kind = KeyAction::Kind;
  switch (a.kind) {
    case Kind::kAxis: {
      Axis& axis = axes_[static_cast<std::size_t>(a.axis)];
      if (axis.sign == a.sign && now < axis.until) {
        // An auto-repeat of the held key: the command goes on a little longer.
        axis.until = std::max(axis.until, now + options_.repeat_hold);
      } else {
        axis.sign = a.sign;
        axis.until = now + options_.first_hold;
      }
      break;
    }
    case Kind::kStop:
      axes_ = {};
      break;
    case Kind::kEvent:
      events.push_back(a.event);
      break;
    case Kind::kQuit:
      axes_ = {};
      quit_ = true;
      break;
    case Kind::kNone:
      break;
  }
}

Twist KeyboardMapper::command(Clock::time_point now) const {
  Twist t;
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    if (axes_[i].sign == 0 || now >= axes_[i].until) continue;
    const double speed = i < 3 ? options_.linear_speed : options_.angular_speed;
    (i < 3 ? t.v_B : t.w_B)[static_cast<Eigen::Index>(i % 3)] = axes_[i].sign * speed;
  }
  return t;
}

}  // namespace mdesc::live
