#pragma once
// Attribute geometry (descriptors.md, "Attribute kinds"). All quantities are in the world
// frame W (the world file's "frame", e.g. base_link), metres and unit quaternions.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json_fwd.hpp>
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

/// Parses one attribute value: {"point": [x,y,z]}, {"line": [[..],[..]]},
/// {"plane": [[..],[..],[..]]} or {"frame": {"position": [..], "orientation": [x,y,z,w]}}.
/// Validates finiteness and degeneracy; normalises non-unit quaternions with a warning.
/// Returns false (and appends errors) when the value cannot be used.
bool parse_attribute_json(const nlohmann::json& j, const std::string& path, AttributeValue& out,
                          std::vector<JsonIssue>& issues);

/// Writes an attribute value back in the same JSON form.
nlohmann::json attribute_to_json(const AttributeValue& v);

}  // namespace mdesc::descriptor
