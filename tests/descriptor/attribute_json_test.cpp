#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "mdesc/descriptor/cost.hpp"
#include "mdesc/descriptor/geometry.hpp"

namespace mdesc::descriptor {
namespace {

using nlohmann::json;
const std::string kAt = "/objects/2/attributes/roi";

struct Parsed {
  bool ok;
  AttributeValue value;
  std::vector<JsonIssue> issues;
};

Parsed parse(const json& j) {
  Parsed p{false, PointAttr{{9, 9, 9}}, {}};
  p.ok = parse_attribute_json(j, kAt, p.value, p.issues);
  return p;
}

// Exactly one error, rendered "path: message".
std::string only_error(const json& j) {
  const Parsed p = parse(j);
  EXPECT_FALSE(p.ok) << j.dump();
  EXPECT_EQ(p.issues.size(), 1u) << j.dump();
  if (p.issues.empty()) return "";
  EXPECT_EQ(p.issues[0].severity, JsonIssue::Severity::kError);
  // A failed parse leaves the output alone.
  EXPECT_EQ(kind_of(p.value), AttributeKind::kPoint);
  return p.issues[0].path + ": " + p.issues[0].message;
}

TEST(AttributeJson, ReadsEveryKind) {
  auto p = parse(json::parse(R"({"point": [0.45, -0.10, 0.10]})"));
  ASSERT_TRUE(p.ok);
  EXPECT_EQ(std::get<PointAttr>(p.value).p_W, Eigen::Vector3d(0.45, -0.10, 0.10));
  p = parse(json::parse(R"({"line": [[0.5, 0.2, 0.0], [0.5, 0.2, 0.04]]})"));
  ASSERT_TRUE(p.ok);
  EXPECT_EQ(std::get<LineAttr>(p.value).b_W, Eigen::Vector3d(0.5, 0.2, 0.04));
  p = parse(json::parse(R"({"plane": [[0.3,-0.3,0], [0.3,0.3,0], [0.8,0.3,0]]})"));
  ASSERT_TRUE(p.ok);
  EXPECT_EQ(std::get<PlaneAttr>(p.value).c_W, Eigen::Vector3d(0.8, 0.3, 0));
  p = parse(json::parse(
      R"({"frame": {"position": [0.45, -0.10, 0.15], "orientation": [0, 0, 0.7071067811865476, 0.7071067811865476]}})"));
  ASSERT_TRUE(p.ok);
  EXPECT_TRUE(p.issues.empty());
  const auto& f = std::get<FrameAttr>(p.value);
  EXPECT_EQ(f.o_W, Eigen::Vector3d(0.45, -0.10, 0.15));
  EXPECT_NEAR(f.q_W.z(), std::sqrt(0.5), 1e-15);  // [x, y, z, w] order
  EXPECT_NEAR(f.q_W.w(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(f.q_W.x(), 0.0, 1e-15);
}

TEST(AttributeJson, ShapeErrorsNameTheAttributePath) {
  EXPECT_EQ(only_error(json::parse(R"({"plane": [[0,0,0], [1,0,0]]})")),
            "/objects/2/attributes/roi: a plane needs 3 points, got 2");
  EXPECT_EQ(only_error(json::parse(R"({"line": [[0,0,0], [1,0,0], [2,0,0]]})")),
            kAt + ": a line needs 2 points, got 3");
  EXPECT_EQ(only_error(json::parse(R"({"point": [1, 2]})")),
            kAt + ": a point needs 3 coordinates, got 2");
  EXPECT_EQ(only_error(json::parse(R"({"point": "here"})")),
            kAt + ": a point must be an array of 3 coordinates, got a string");
  EXPECT_EQ(only_error(json::parse(R"({"line": {"a": 1}})")),
            kAt + ": a line must be an array of 2 points, got an object");
  EXPECT_EQ(only_error(json::parse(R"(5)")),
            kAt +
                ": an attribute must be an object with one of \"point\", \"line\", \"plane\" "
                "or \"frame\", got a number");
  EXPECT_EQ(only_error(json::parse(R"({})")),
            kAt +
                ": an attribute must be an object with one of \"point\", \"line\", \"plane\" "
                "or \"frame\", got an empty object");
  EXPECT_EQ(only_error(json::parse(R"({"point": [0,0,0], "line": [[0,0,0],[1,0,0]]})")),
            kAt + ": an attribute has exactly one kind, got 2 keys (line, point)");
  EXPECT_EQ(only_error(json::parse(R"({"circle": [0,0,0]})")),
            kAt +
                "/circle: unknown attribute kind \"circle\" (expected point, line, plane or "
                "frame)");
}

TEST(AttributeJson, ElementErrorsNameTheElement) {
  EXPECT_EQ(only_error(json::parse(R"({"point": [1, "2", 3]})")),
            kAt + "/point/1: expected a number, got a string");
  EXPECT_EQ(only_error(json::parse(R"({"line": [[0,0,0], [1,0]]})")),
            kAt + "/line/1: a point needs 3 coordinates, got 2");
  EXPECT_EQ(only_error(json::parse(R"({"plane": [[0,0,0], [1,0,0], [0,null,0]]})")),
            kAt + "/plane/2/1: expected a number, got null");
  // Every bad element is reported, not just the first.
  Parsed p = parse(json::parse(R"({"point": [true, 1, []]})"));
  EXPECT_FALSE(p.ok);
  ASSERT_EQ(p.issues.size(), 2u);
  EXPECT_EQ(p.issues[0].path, kAt + "/point/0");
  EXPECT_EQ(p.issues[1].path, kAt + "/point/2");
}

TEST(AttributeJson, NonFiniteNumbersAreErrors) {
  json j = {{"point", {0.0, NAN, 1.0}}};
  EXPECT_EQ(only_error(j), kAt + "/point/1: the number is not finite");
  j = {{"line", {{0.0, 0.0, 0.0}, {INFINITY, 0.0, 0.0}}}};
  EXPECT_EQ(only_error(j), kAt + "/line/1/0: the number is not finite");
  // (Text such as 1e999 never gets here: nlohmann's parser rejects it as a number overflow.)
  j = {{"frame", {{"position", {0.0, 0.0, 0.0}}, {"orientation", {0.0, 0.0, -INFINITY, 1.0}}}}};
  EXPECT_EQ(only_error(j), kAt + "/frame/orientation/2: the number is not finite");
}

TEST(AttributeJson, DegenerateGeometryIsAnError) {
  EXPECT_EQ(only_error(json::parse(R"({"line": [[0.5,0.2,0], [0.5,0.2,0]]})")),
            kAt + ": the line's two points coincide, so it has no direction");
  EXPECT_EQ(only_error(json::parse(R"({"plane": [[0,0,0], [1,0,0], [3,0,0]]})")),
            kAt + ": the plane's three points are collinear, so it has no normal");
  EXPECT_EQ(only_error(json::parse(R"({"plane": [[1,0,0], [1,0,0], [3,1,0]]})")),
            kAt + ": the plane's points a and b coincide, so it has no normal");
  EXPECT_EQ(only_error(json::parse(R"({"plane": [[1,0,0], [2,0,0], [2,0,0]]})")),
            kAt + ": the plane's points c and b coincide, so it has no normal");
  // Nearly collinear but measurably not (angle 1e-6 rad) is accepted.
  EXPECT_TRUE(parse(json::parse(R"({"plane": [[1,0,0], [0,0,0], [-1,1e-6,0]]})")).ok);
}

TEST(AttributeJson, FrameErrors) {
  EXPECT_EQ(only_error(json::parse(R"({"frame": [0,0,0]})")),
            kAt +
                ": a frame must be an object {\"position\": [x, y, z], \"orientation\": "
                "[x, y, z, w]}, got an array");
  EXPECT_EQ(only_error(json::parse(R"({"frame": {"orientation": [0,0,0,1]}})")),
            kAt + ": a frame needs \"position\"");
  EXPECT_EQ(only_error(json::parse(R"({"frame": {"position": [0,0,0]}})")),
            kAt + ": a frame needs \"orientation\"");
  EXPECT_EQ(only_error(json::parse(
                R"({"frame": {"position": [0,0,0], "orientation": [0,0,0,1], "rpy": 1}})")),
            kAt + "/frame/rpy: unknown key \"rpy\" in a frame (expected position, orientation)");
  EXPECT_EQ(only_error(json::parse(R"({"frame": {"position": [0,0], "orientation": [0,0,0,1]}})")),
            kAt + "/frame/position: a point needs 3 coordinates, got 2");
  EXPECT_EQ(only_error(json::parse(R"({"frame": {"position": [0,0,0], "orientation": [0,0,1]}})")),
            kAt +
                "/frame/orientation: an orientation quaternion needs 4 numbers [x, y, z, w], "
                "got 3");
  EXPECT_EQ(
      only_error(json::parse(R"({"frame": {"position": [0,0,0], "orientation": [0,0,0,0]}})")),
      kAt + "/frame/orientation: the orientation quaternion is zero, so it is no rotation");
}

TEST(AttributeJson, NonUnitQuaternionIsNormalisedWithAWarning) {
  Parsed p = parse(json::parse(R"({"frame": {"position": [1,2,3], "orientation": [0,0,0,2]}})"));
  ASSERT_TRUE(p.ok);
  ASSERT_EQ(p.issues.size(), 1u);
  EXPECT_EQ(p.issues[0].severity, JsonIssue::Severity::kWarning);
  EXPECT_EQ(p.issues[0].path + ": " + p.issues[0].message,
            kAt +
                "/frame/orientation: the orientation quaternion has norm 2, not 1; it was "
                "normalised");
  EXPECT_DOUBLE_EQ(std::get<FrameAttr>(p.value).q_W.w(), 1.0);
  // Rounding-level deviations are normalised silently.
  p = parse(json::parse(R"({"frame": {"position": [1,2,3], "orientation": [0,0,0,1.0000001]}})"));
  ASSERT_TRUE(p.ok);
  EXPECT_TRUE(p.issues.empty());
  EXPECT_DOUBLE_EQ(std::get<FrameAttr>(p.value).q_W.norm(), 1.0);
}

TEST(AttributeJson, WritesWhatItReads) {
  const AttributeValue values[] = {
      PointAttr{{0.1, -0.2, 0.3}}, LineAttr{{0.5, 0.2, 0.0}, {0.5, 0.2, 0.04}},
      PlaneAttr{{0.3, -0.3, 0.0}, {0.3, 0.3, 0.0}, {0.8, 0.3, 0.0}},
      FrameAttr{{0.45, -0.1, 0.15}, Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5)}};
  for (const auto& v : values) {
    const json j = attribute_to_json(v);
    const Parsed p = parse(json::parse(j.dump()));
    ASSERT_TRUE(p.ok) << j.dump();
    EXPECT_EQ(attribute_to_json(p.value), j);
    EXPECT_EQ(kind_of(p.value), kind_of(v));
  }
  EXPECT_EQ(attribute_to_json(FrameAttr{{1, 2, 3}, Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5)}).dump(),
            R"({"frame":{"orientation":[0.5,-0.5,0.5,0.5],"position":[1.0,2.0,3.0]}})");
}

TEST(AttributeJson, PointerTokensAreEscaped) {
  EXPECT_EQ(json_pointer_append("/objects/0/attributes", "a/b~c"), "/objects/0/attributes/a~1b~0c");
}

TEST(ReachabilityJson, ReadsTheSphereModel) {
  ReachabilityModel m;
  std::vector<JsonIssue> issues;
  ASSERT_TRUE(parse_reachability_json(
      json::parse(
          R"({"sphere": {"center": [0, 0, 0.27], "min_radius": 0.15, "max_radius": 0.90}})"),
      "/reachability", m, issues));
  ASSERT_TRUE(m.sphere.has_value());
  EXPECT_DOUBLE_EQ(m.sphere->center_W.z(), 0.27);
  EXPECT_TRUE(m.reachable({0.5, 0, 0.27}));
  EXPECT_FALSE(m.reachable({0.1, 0, 0.27}));                // inside min_radius
  EXPECT_FALSE(m.reachable({1.0, 0, 0.27}));                // beyond max_radius
  EXPECT_TRUE(ReachabilityModel{}.reachable({100, 0, 0}));  // no model: no limit
  EXPECT_EQ(reachability_to_json(m)["sphere"]["max_radius"], 0.90);
}

TEST(ReachabilityJson, Errors) {
  auto first = [](const char* text) {
    ReachabilityModel m;
    std::vector<JsonIssue> issues;
    EXPECT_FALSE(parse_reachability_json(json::parse(text), "/reachability", m, issues)) << text;
    EXPECT_FALSE(m.sphere.has_value());
    return issues.empty() ? std::string() : issues[0].path + ": " + issues[0].message;
  };
  EXPECT_EQ(first(R"({"map": "reach.bin"})"),
            "/reachability/map: unknown reachability model \"map\" (expected sphere)");
  EXPECT_EQ(first(R"({"sphere": {"center": [0,0], "max_radius": 1}})"),
            "/reachability/sphere/center: a point needs 3 coordinates, got 2");
  EXPECT_EQ(first(R"({"sphere": {"center": [0,"x",0], "max_radius": 1}})"),
            "/reachability/sphere/center/1: expected a number, got a string");
  EXPECT_EQ(first(R"({"sphere": {"center": [0,0,0]}})"),
            "/reachability/sphere: a sphere needs \"max_radius\"");
  EXPECT_EQ(first(R"({"sphere": {"center": [0,0,0], "max_radius": -1}})"),
            "/reachability/sphere/max_radius: a radius must be a finite number >= 0 (m)");
  EXPECT_EQ(first(R"({"sphere": {"center": [0,0,0], "min_radius": 2, "max_radius": 1}})"),
            "/reachability/sphere: min_radius is larger than max_radius");
  EXPECT_EQ(first(R"({"sphere": {"center": [0,0,0], "max_radius": 1, "r": 2}})"),
            "/reachability/sphere/r: unknown key \"r\" in a sphere (expected center, "
            "min_radius, max_radius)");
}

}  // namespace
}  // namespace mdesc::descriptor
