// Reading and writing attribute values as JSON (docs/formats.md: world files and trace "objects"
// lines). Every problem is reported with the JSON pointer of the value at fault.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "mdesc/descriptor/geometry.hpp"

namespace mdesc::descriptor {
namespace {

using nlohmann::json;

class Reader {
 public:
  explicit Reader(std::vector<JsonIssue>& issues) : issues_(issues) {}

  void error(const std::string& path, std::string msg) {
    issues_.push_back({JsonIssue::Severity::kError, path, std::move(msg)});
    ok_ = false;
  }
  void warning(const std::string& path, std::string msg) {
    issues_.push_back({JsonIssue::Severity::kWarning, path, std::move(msg)});
  }
  bool ok() const { return ok_; }

  // A finite number.
  bool number(const json& j, const std::string& path, double& out) {
    if (!j.is_number()) {
      error(path, "expected a number, got " + json_type_word(j));
      return false;
    }
    out = j.get<double>();
    if (!std::isfinite(out)) {
      error(path, "the number is not finite");
      return false;
    }
    return true;
  }

  // [n numbers]; `what` names the thing ("a point", "an orientation quaternion"). Shape
  // errors are reported at `at`, errors of element k at `items` + "/k".
  bool numbers(const json& j, const std::string& at, const std::string& items, std::size_t n,
               const char* what, const char* noun, double* out) {
    if (!j.is_array()) {
      error(at, std::string(what) + " must be an array of " + std::to_string(n) + " " + noun +
                    ", got " + json_type_word(j));
      return false;
    }
    if (j.size() != n) {
      error(at, std::string(what) + " needs " + std::to_string(n) + " " + noun + ", got " +
                    std::to_string(j.size()));
      return false;
    }
    bool good = true;
    for (std::size_t k = 0; k < n; ++k)
      good = number(j[k], items + "/" + std::to_string(k), out[k]) && good;
    return good;
  }

  bool point(const json& j, const std::string& at, const std::string& items, Eigen::Vector3d& p) {
    if (!numbers(j, at, items, 3, "a point", "coordinates", p.data())) return false;
    bool good = true;
    for (std::size_t k = 0; k < 3; ++k) {
      const double x = p[static_cast<Eigen::Index>(k)];
      if (std::abs(x) <= kMaxCoordinate) continue;
      char buf[64];
      std::snprintf(buf, sizeof buf, "%g", x);
      error(items + "/" + std::to_string(k),
            std::string("the coordinate ") + buf +
                " m is astronomically large (more than 1e6 m from the base); the scene cannot "
                "be in metres");
      good = false;
    }
    return good;
  }

  // [[x,y,z] x n]: the count at `at`, point k (and its coordinates) at `items` + "/k".
  bool points(const json& j, const std::string& at, const std::string& items, std::size_t n,
              const char* what, Eigen::Vector3d* out) {
    if (!j.is_array()) {
      error(at, std::string(what) + " must be an array of " + std::to_string(n) + " points, got " +
                    json_type_word(j));
      return false;
    }
    if (j.size() != n) {
      error(at, std::string(what) + " needs " + std::to_string(n) + " points, got " +
                    std::to_string(j.size()));
      return false;
    }
    bool good = true;
    for (std::size_t k = 0; k < n; ++k) {
      const std::string pk = items + "/" + std::to_string(k);
      good = point(j[k], pk, pk, out[k]) && good;
    }
    return good;
  }

 private:
  std::vector<JsonIssue>& issues_;
  bool ok_ = true;
};

bool parse_line(Reader& r, const json& j, const std::string& path, const std::string& items,
                AttributeValue& out) {
  Eigen::Vector3d p[2];
  if (!r.points(j, path, items, 2, "a line", p)) return false;
  if ((p[1] - p[0]).norm() <= kMinEdgeLength) {
    r.error(path, "the line's two points coincide, so it has no direction");
    return false;
  }
  out = LineAttr{p[0], p[1]};
  return true;
}

bool parse_plane(Reader& r, const json& j, const std::string& path, const std::string& items,
                 AttributeValue& out) {
  Eigen::Vector3d p[3];
  if (!r.points(j, path, items, 3, "a plane", p)) return false;
  const Eigen::Vector3d e1 = p[0] - p[1], e2 = p[2] - p[1];
  if (e1.norm() <= kMinEdgeLength || e2.norm() <= kMinEdgeLength) {
    r.error(path, std::string("the plane's points ") + (e1.norm() <= kMinEdgeLength ? "a" : "c") +
                      " and b coincide, so it has no normal");
    return false;
  }
  if (e1.cross(e2).norm() <= kMinPlaneSine * e1.norm() * e2.norm()) {
    r.error(path, "the plane's three points are collinear, so it has no normal");
    return false;
  }
  out = PlaneAttr{p[0], p[1], p[2]};
  return true;
}

bool parse_frame(Reader& r, const json& j, const std::string& path, const std::string& items,
                 AttributeValue& out) {
  if (!j.is_object()) {
    r.error(path,
            "a frame must be an object {\"position\": [x, y, z], \"orientation\": [x, y, z, w]}, "
            "got " +
                json_type_word(j));
    return false;
  }
  bool good = true;
  for (const auto& [key, value] : j.items()) {
    if (key != "position" && key != "orientation") {
      r.error(json_pointer_append(items, key),
              "unknown key \"" + key + "\" in a frame (expected position, orientation)");
      good = false;
    }
  }
  FrameAttr f;
  for (const char* key : {"position", "orientation"}) {
    if (!j.contains(key)) {
      r.error(path, std::string("a frame needs \"") + key + "\"");
      good = false;
    }
  }
  if (!good) return false;
  const std::string ppath = items + "/position";
  if (!r.point(j["position"], ppath, ppath, f.o_W)) good = false;
  double q[4];  // [x, y, z, w], the ROS order
  const std::string qpath = items + "/orientation";
  if (!r.numbers(j["orientation"], qpath, qpath, 4, "an orientation quaternion",
                 "numbers [x, y, z, w]", q))
    return false;
  if (!good) return false;
  const double norm = std::hypot(std::hypot(q[0], q[1]), std::hypot(q[2], q[3]));
  if (!(norm > 1e-12)) {
    r.error(qpath, "the orientation quaternion is zero, so it is no rotation");
    return false;
  }
  if (std::abs(norm - 1.0) > kQuaternionNormTolerance) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", norm);
    r.warning(qpath, std::string("the orientation quaternion has norm ") + buf +
                         ", not 1; it was normalised");
  }
  f.q_W = Eigen::Quaterniond(q[3] / norm, q[0] / norm, q[1] / norm, q[2] / norm);
  out = f;
  return true;
}

}  // namespace

std::string json_type_word(const json& j) {
  switch (j.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::string:
      return "a string";
    case json::value_t::array:
      return "an array";
    case json::value_t::object:
      return "an object";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
      return "a number";
    default:
      return "a value of another type";
  }
}

std::string json_pointer_append(const std::string& path, std::string_view token) {
  std::string out = path;
  out += '/';
  for (char c : token) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

bool parse_attribute_json(const json& j, const std::string& path, AttributeValue& out,
                          std::vector<JsonIssue>& issues) {
  Reader r(issues);
  constexpr const char* kShape =
      "an attribute must be an object with one of \"point\", \"line\", \"plane\" or \"frame\"";
  if (!j.is_object()) {
    r.error(path, std::string(kShape) + ", got " + json_type_word(j));
    return false;
  }
  if (j.size() != 1) {
    std::string keys;
    for (const auto& [key, value] : j.items()) keys += (keys.empty() ? "" : ", ") + key;
    r.error(path, j.empty() ? std::string(kShape) + ", got an empty object"
                            : "an attribute has exactly one kind, got " + std::to_string(j.size()) +
                                  " keys (" + keys + ")");
    return false;
  }
  const auto it = j.begin();
  const std::string& key = it.key();
  const std::string sub = json_pointer_append(path, key);
  AttributeValue value;
  bool good = false;
  if (key == "point") {
    Eigen::Vector3d p;
    good = r.point(*it, path, sub, p);
    if (good) value = PointAttr{p};
  } else if (key == "line") {
    good = parse_line(r, *it, path, sub, value);
  } else if (key == "plane") {
    good = parse_plane(r, *it, path, sub, value);
  } else if (key == "frame") {
    good = parse_frame(r, *it, path, sub, value);
  } else {
    r.error(sub, "unknown attribute kind \"" + key + "\" (expected point, line, plane or frame)");
  }
  if (!good || !r.ok()) return false;
  out = std::move(value);
  return true;
}

json attribute_to_json(const AttributeValue& v) {
  auto arr = [](const Eigen::Vector3d& p) { return json::array({p.x(), p.y(), p.z()}); };
  if (const auto* q = std::get_if<PointAttr>(&v)) return {{"point", arr(q->p_W)}};
  if (const auto* l = std::get_if<LineAttr>(&v))
    return {{"line", json::array({arr(l->a_W), arr(l->b_W)})}};
  if (const auto* s = std::get_if<PlaneAttr>(&v))
    return {{"plane", json::array({arr(s->a_W), arr(s->b_W), arr(s->c_W)})}};
  const auto& f = std::get<FrameAttr>(v);
  const auto& q = f.q_W;
  return {{"frame",
           {{"position", arr(f.o_W)}, {"orientation", json::array({q.x(), q.y(), q.z(), q.w()})}}}};
}

}  // namespace mdesc::descriptor
