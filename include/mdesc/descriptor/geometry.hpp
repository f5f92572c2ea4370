#pragma once
// Attribute geometry (man/mdesc-descriptors.7, ATTRIBUTES). All quantities are in the world
// frame W (the world file's "frame", e.g. base_link), metres and unit quaternions.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "mdesc/descriptor/registry.hpp"

namespace mdesc::descriptor {

/// A point q_W (m).
struct PointAttr {
  Eigen::Vector3d p_W;
};

/// The segment a-b (m); direction u = b - a, never zero once validated.
struct LineAttr {
  Eigen::Vector3d a_W, b_W;
};

/// Three points a b c (m); normal n = (a - b) x (c - b), never zero once validated.
/// Region: the parallelogram b + s(a-b) + t(c-b), s,t in [0,1].
struct PlaneAttr {
  Eigen::Vector3d a_W, b_W, c_W;
};

/// A frame: origin o_W (m) and orientation R_W (unit quaternion; JSON order [x, y, z, w]).
/// As a line it is its z axis through o.
struct FrameAttr {
  Eigen::Vector3d o_W;
  Eigen::Quaterniond q_W = Eigen::Quaterniond::Identity();
};

/// One attribute value of an object.
using AttributeValue = std::variant<PointAttr, LineAttr, PlaneAttr, FrameAttr>;

AttributeKind kind_of(const AttributeValue& v);

/// A problem found while reading geometry JSON, located by JSON pointer
/// ("/objects/2/attributes/roi: a plane needs 3 points, got 2").
struct JsonIssue {
  enum class Severity { kWarning, kError };
  Severity severity = Severity::kError;
  std::string path;     ///< JSON pointer of the offending value
  std::string message;  ///< what is wrong, in plain words
};

/// Points closer than this (m) count as coincident: a line needs |b - a| above it, and each
/// edge of a plane too.
inline constexpr double kMinEdgeLength = 1e-9;
/// A plane is rejected as collinear when |(a-b) x (c-b)| <= kMinPlaneSine * |a-b| |c-b|,
/// i.e. when the angle at b is within ~1e-9 rad of 0 or pi.
inline constexpr double kMinPlaneSine = 1e-9;
/// A coordinate larger than this in magnitude (m; 1000 km) is absurd for a scene about an arm
/// and an error: no unit slip (millimetres give 1000x) reaches it from a table-top scene.
inline constexpr double kMaxCoordinate = 1e6;
/// Quaternions whose norm differs from 1 by more than this are normalised with a warning
/// (smaller deviations, from rounding in the file, are normalised silently).
inline constexpr double kQuaternionNormTolerance = 1e-6;

/// Parses one attribute value: {"point": [x,y,z]}, {"line": [[..],[..]]},
/// {"plane": [[..],[..],[..]]} or {"frame": {"position": [..], "orientation": [x,y,z,w]}}.
/// Validates finiteness and degeneracy; normalises non-unit quaternions with a warning.
/// Returns false (and appends errors) when the value cannot be used; `out` is then unchanged.
/// Example:
/// ```
/// std::vector<JsonIssue> issues;
/// AttributeValue roi;
/// if (!parse_attribute_json(j, "/objects/1/attributes/roi", roi, issues)) { /* report */ }
/// ```
bool parse_attribute_json(const nlohmann::json& j, const std::string& path, AttributeValue& out,
                          std::vector<JsonIssue>& issues);

/// "a string", "an array", "null", ... : the JSON type of `j` as a message says it ("expected a
/// number, got a string"). Shared by the attribute and world readers.
std::string json_type_word(const nlohmann::json& j);

/// Writes an attribute value back in the same JSON form (parse_attribute_json reads it back
/// to the same value).
nlohmann::json attribute_to_json(const AttributeValue& v);

/// Appends a JSON-pointer reference token to `path`, escaping '~' and '/' (RFC 6901).
std::string json_pointer_append(const std::string& path, std::string_view token);

// ---- geometry helpers -------------------------------------------------------------------

/// ang(a, b) = atan2(|a x b|, a.b) (rad) in [0, pi]; robust near 0 and pi where acos is not.
/// Scale invariant; returns 0 when a or b is zero or not finite (callers test idleness first).
double ang(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

/// Unsigned angle to a direction: uang(a, b) = min(ang(a,b), pi - ang(a,b)) (rad) in [0, pi/2].
double uang(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

/// Line direction u_W = b - a (m, not normalised).
inline Eigen::Vector3d line_direction_W(const LineAttr& l) { return l.b_W - l.a_W; }

/// Plane normal n_W = (a - b) x (c - b) (m^2, not normalised).
inline Eigen::Vector3d plane_normal_W(const PlaneAttr& s) {
  return (s.a_W - s.b_W).cross(s.c_W - s.b_W);
}

/// The frame's z axis in W (unit): R_W * [0 0 1].
inline Eigen::Vector3d frame_z_W(const FrameAttr& f) {
  return f.q_W.normalized() * Eigen::Vector3d::UnitZ();
}

/// The point of segment a-b nearest to p (m).
Eigen::Vector3d closest_on_segment_W(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                                     const Eigen::Vector3d& p_W);

/// The point of the parallelogram b + s(a-b) + t(c-b), s,t in [0,1], nearest to p (m).
Eigen::Vector3d closest_on_region_W(const PlaneAttr& s, const Eigen::Vector3d& p_W);

/// The nearest point of X to p (man/mdesc-descriptors.7): point q; line: on the segment; plane: on
/// the region; frame: its origin o (m).
Eigen::Vector3d closest_W(const AttributeValue& x, const Eigen::Vector3d& p_W);

/// The axis of a line-like attribute as (point on it, unit direction): line (a, u/|u|),
/// frame (o, z); nullopt for a point or a plane.
struct Axis {
  Eigen::Vector3d origin_W;
  Eigen::Vector3d unit_W;
};
std::optional<Axis> axis_of(const AttributeValue& x);

/// Per-attribute values the cost kernels need, computed once per attribute value (and again
/// only when that attribute changes), so that costing a sample does no normalisation of
/// attribute geometry.
struct PreparedGeometry {
  AttributeKind kind = AttributeKind::kPoint;
  Eigen::Vector3d anchor_W = Eigen::Vector3d::Zero();  ///< point q, line a, plane b, frame o (m)
  /// Unit direction: line (b-a)/|b-a|, frame z, plane n/|n|; zero for a point.
  Eigen::Vector3d unit_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d edge1_W = Eigen::Vector3d::Zero();  ///< line b - a; plane a - b (m)
  Eigen::Vector3d edge2_W = Eigen::Vector3d::Zero();  ///< plane c - b (m); zero otherwise
  /// Line: 1/|e1|^2 (1/m^2). Plane: inverse Gram matrix of (e1, e2) as (g11, g12, g22) (1/m^2).
  double inv11 = 0, inv12 = 0, inv22 = 0;
};

/// Precomputes the kernel values of one validated attribute value.
PreparedGeometry prepare(const AttributeValue& x);

/// closest(X, p) from prepared geometry; same result as closest_W on the source value.
Eigen::Vector3d closest_W(const PreparedGeometry& g, const Eigen::Vector3d& p_W);

}  // namespace mdesc::descriptor
