#pragma once
// Descriptor costs (man/mdesc-descriptors.7, THE DESCRIPTORS): how far one sample's command is from
// the motion a descriptor call describes. Each cost is in [0, 1] (0 = perfect match) or undefined;
// undefined is a state, never NaN or Inf.
//
// This header is the readable, one-call-at-a-time entry point (explain, tests). Scoring many
// actions per sample goes through MotionTable (motion_table.hpp), which runs the same kernel.

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mdesc/descriptor/geometry.hpp"
#include "mdesc/descriptor/registry.hpp"

namespace mdesc::descriptor {

/// Idle and "already there" thresholds (man/mdesc-descriptors.7, WHAT A DESCRIPTOR LOOKS AT).
struct MotionThresholds {
  double eps_v = 0.005;  ///< m/s: |v| < eps_v is linearly idle
  double eps_w = 0.02;   ///< rad/s: |w| < eps_w is angularly idle
  /// m: within eps_d of its target direction-of costs 0; rotate-around's tangential form is
  /// undefined closer than eps_d to the axis.
  double eps_d = 0.01;
};

/// One command sample in the world frame W.
struct MotionSample {
  Eigen::Vector3d p_WE = Eigen::Vector3d::Zero();  ///< end-effector position (m)
  Eigen::Vector3d v_WE = Eigen::Vector3d::Zero();  ///< commanded linear velocity (m/s)
  Eigen::Vector3d w_WE = Eigen::Vector3d::Zero();  ///< commanded angular velocity (rad/s)
  /// Sample period (s). The input displacement is i = v dt (m); the costs are angles, so
  /// they use only the direction of i, which is that of v for dt > 0.
  double dt = 0.01;
};

/// The per-sample quantities every call of that sample shares, computed once.
struct PreparedSample {
  Eigen::Vector3d p_WE = Eigen::Vector3d::Zero();      ///< m
  Eigen::Vector3d i_unit_W = Eigen::Vector3d::Zero();  ///< v/|v|; zero when linearly idle
  Eigen::Vector3d w_unit_W = Eigen::Vector3d::Zero();  ///< w/|w|; zero when angularly idle
  bool linear_idle = true;                             ///< |v| < eps_v
  bool angular_idle = true;                            ///< |w| < eps_w
};

PreparedSample prepare(const MotionSample& s, const MotionThresholds& th = {});

/// Why a call has no cost in a sample.
enum class Undefined : std::uint8_t {
  kNo,               ///< it has a cost
  kLinearIdle,       ///< needs a linear command, |v| < eps_v
  kAngularIdle,      ///< tilt needs an angular command, |w| < eps_w
  kIdle,             ///< rotate-around: neither a linear nor an angular command
  kOnAxis,           ///< rotate-around (linear form): p within eps_d of the axis
  kKindNotAccepted,  ///< the attribute's kind is not one the descriptor accepts
  kGate,             ///< reachable is a gate, not a cost (see gate_open)
  kNumeric,          ///< geometry too extreme to evaluate (e.g. coordinates near 1e308)
};

/// "linear command idle", ...: for explain and diagnostics.
std::string_view undefined_reason(Undefined why);

/// Everything explain shows for one call in one sample.
struct CallEvaluation {
  std::optional<double> cost;  ///< in [0, 1]; nullopt when undefined
  Undefined why = Undefined::kNo;
  bool used_angular = false;  ///< compared w (rotate-around, tilt) rather than i
  /// The angle the cost came from (rad): e.g. ang(i, n) for a plane, uang(i, u) for a line.
  double angle_rad = 0.0;
  /// The unit direction the command was compared with (axis, normal, toward the target,
  /// tangent of the circle); zero when undefined for lack of it.
  Eigen::Vector3d reference_W = Eigen::Vector3d::Zero();
  /// direction-of / opposite-to: closest(X, p) (m); rotate-around: the foot of p on the axis.
  std::optional<Eigen::Vector3d> target_W;
  double distance_m = 0.0;  ///< |target - p| (m) when target_W is set
};

/// Evaluates one call `(id X number)` for one sample. `number` is angle-between's degrees
/// (ignored by the others).
/// Example:
/// ```
/// MotionSample s{.p_WE = {0.2, 0, 0.4}, .v_WE = {0, 0, -0.1}};
/// auto e = evaluate_call(DescriptorId::kPerpendicularTo, PlaneAttr{...}, 0.0, s);
/// if (e.cost) use(*e.cost); else explain(undefined_reason(e.why));
/// ```
CallEvaluation evaluate_call(DescriptorId id, const AttributeValue& x, double number,
                             const MotionSample& s, const MotionThresholds& th = {});

/// Same from prepared geometry and sample (what the batch path runs, without the details).
std::optional<double> call_cost(DescriptorId id, const PreparedGeometry& g, double number,
                                const PreparedSample& s, const MotionThresholds& th = {});

/// As call_cost, also filling the explain details.
CallEvaluation evaluate_prepared(DescriptorId id, const PreparedGeometry& g, double number,
                                 const PreparedSample& s, const MotionThresholds& th = {});

// ---- reachability ----------------------------------------------------------------------

/// The world's reachability model (docs/formats.md, `"reachability"`). Without one every position
/// counts as reachable.
struct ReachabilityModel {
  /// {"sphere": {"center", "min_radius", "max_radius"}}: reachable when
  /// min_radius <= |x - center| <= max_radius (m).
  struct Sphere {
    Eigen::Vector3d center_W = Eigen::Vector3d::Zero();
    double min_radius = 0.0;
    double max_radius = 0.0;
  };
  std::optional<Sphere> sphere;

  bool reachable(const Eigen::Vector3d& x_W) const;
};

/// Parses a `"reachability"` value; errors name JSON pointers below `path`.
bool parse_reachability_json(const nlohmann::json& j, const std::string& path,
                             ReachabilityModel& out, std::vector<JsonIssue>& issues);
nlohmann::json reachability_to_json(const ReachabilityModel& m);

/// The `reachable X` gate: is the attribute's position (point q, frame o) reachable? False
/// for kinds the gate does not accept (line, plane).
bool gate_open(const ReachabilityModel& m, const PreparedGeometry& g);

}  // namespace mdesc::descriptor
