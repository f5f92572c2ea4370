// Device axes -> operator frame (REP-103) -> base frame, and the small vocabulary types.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "mdesc/live/input.hpp"
#include "mdesc/source/enum_names.hpp"

namespace mdesc::live {
namespace {

constexpr std::array<std::string_view, 6> kDeviceAxes{"x", "y", "z", "rx", "ry", "rz"};
constexpr auto kEventNames =
    source::enum_names<OperatorEvent>({"grasp", "release"}, "grasp");  // in enum order

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// Dead zone with rescaling: |n| < dz -> 0, else (|n| - dz) / (1 - dz) with n's sign, so the
// output rises continuously from 0 at the edge of the dead zone to 1 at full deflection.
double apply_dead_zone(double n, double dz) {
  const double a = std::abs(n);
  if (a <= dz) return 0.0;
  return std::copysign((a - dz) / (1.0 - dz), n);
}

}  // namespace

std::string_view to_string(OperatorEvent e) { return kEventNames.name_of(e); }

std::optional<OperatorEvent> parse_operator_event(std::string_view s) {
  return kEventNames.parse(s);
}

std::array<double, 6> AxisMap::apply(const std::array<double, 6>& device) const {
  std::array<double, 6> out{};
  for (std::size_t i = 0; i < 6; ++i) out[i] = sign[i] * device[source[i]];
  return out;
}

std::string AxisMap::to_string() const {
  std::string s;
  for (std::size_t i = 0; i < 6; ++i) {
    if (i) s += ',';
    if (sign[i] < 0) s += '-';
    s += kDeviceAxes[source[i]];
  }
  return s;
}

diag::Expected<AxisMap> parse_axis_map(std::string_view text) {
  const auto bad = [text](std::string_view what) {
    return diag::failure(diag::DiagId::BadOptionValue, fmt::format("axis map '{}'{}", text, what));
  };
  AxisMap map;
  std::array<bool, 6> used{};
  std::size_t n = 0;
  std::string_view rest = text;
  while (true) {
    const auto comma = rest.find(',');
    std::string_view item = trim(rest.substr(0, comma));
    if (n == 6) return bad(" has more than 6 entries");
    std::int8_t sign = 1;
    if (!item.empty() && (item.front() == '-' || item.front() == '+')) {
      sign = item.front() == '-' ? -1 : 1;
      item.remove_prefix(1);
    }
    const auto it = std::find(kDeviceAxes.begin(), kDeviceAxes.end(), item);
    if (it == kDeviceAxes.end())
      return bad(fmt::format(": '{}' is not a device axis (x y z rx ry rz)", item));
    const auto axis = static_cast<std::size_t>(it - kDeviceAxes.begin());
    if (used[axis]) return bad(fmt::format(": device axis '{}' is used twice", item));
    used[axis] = true;
    map.source[n] = static_cast<std::uint8_t>(axis);
    map.sign[n] = sign;
    ++n;
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  if (n != 6) return bad(fmt::format(" has {} entries; it needs 6 (vx,vy,vz,wx,wy,wz)", n));
  return map;
}

Twist CommandShaping::shape(const std::array<double, 6>& n) const {
  const double dz = std::clamp(dead_zone, 0.0, 0.999);
  Eigen::Vector3d v_O, w_O;
  for (int i = 0; i < 3; ++i) {
    v_O[i] = linear_scale * apply_dead_zone(std::clamp(n[i], -1.0, 1.0), dz);
    w_O[i] = angular_scale * apply_dead_zone(std::clamp(n[i + 3], -1.0, 1.0), dz);
  }
  const Eigen::Matrix3d R_BO = q_BO.normalized().toRotationMatrix();
  return Twist{R_BO * v_O, R_BO * w_O};
}

Twist map_spacenav_motion(const std::array<int, 6>& device, const SpacenavOptions& options) {
  std::array<double, 6> d{};
  const double fs = options.full_scale > 0 ? options.full_scale : 350.0;
  for (std::size_t i = 0; i < 6; ++i) d[i] = static_cast<double>(device[i]) / fs;
  return options.shaping.shape(options.axes.apply(d));
}

}  // namespace mdesc::live
