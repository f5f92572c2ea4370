#include "mdesc/descriptor/cost.hpp"

#include <nlohmann/json.hpp>

#include "kernel.hpp"
#include "mdesc/source/enum_names.hpp"

namespace mdesc::descriptor {
namespace {

// |v| (same units as v) without overflow or underflow in the squares; also the unit vector.
double robust_norm(const Eigen::Vector3d& v, Eigen::Vector3d& unit) {
  const double m = v.cwiseAbs().maxCoeff();
  if (!(m > 0.0) || !std::isfinite(m)) {
    unit.setZero();
    return std::isnan(m) ? 0.0 : m;  // an infinite component is no usable command either
  }
  const Eigen::Vector3d scaled = v / m;
  const double n = scaled.norm();
  unit = scaled / n;
  return m * n;
}

}  // namespace

PreparedSample prepare(const MotionSample& s, const MotionThresholds& th) {
  PreparedSample out;
  out.p_WE = s.p_WE;
  const double speed = robust_norm(s.v_WE, out.i_unit_W);  // m/s
  const double spin = robust_norm(s.w_WE, out.w_unit_W);   // rad/s
  out.linear_idle = !(speed >= th.eps_v) || !out.i_unit_W.allFinite() || out.i_unit_W.isZero(0);
  out.angular_idle = !(spin >= th.eps_w) || !out.w_unit_W.allFinite() || out.w_unit_W.isZero(0);
  if (out.linear_idle) out.i_unit_W.setZero();
  if (out.angular_idle) out.w_unit_W.setZero();
  return out;
}

namespace {
// In the order of Undefined.
constexpr auto kUndefinedReasons = source::enum_names<Undefined>(
    {"defined", "no linear command (|v| below eps_v)", "no angular command (|w| below eps_w)",
     "neither a linear nor an angular command",
     "the end effector is on the rotation axis (within eps_d)",
     "the attribute's kind is not accepted", "a gate, not a cost",
     "the geometry is too extreme to evaluate"},
    "?");
}  // namespace

std::string_view undefined_reason(Undefined why) { return kUndefinedReasons.name_of(why); }

CallEvaluation evaluate_prepared(DescriptorId id, const PreparedGeometry& g, double number,
                                 const PreparedSample& s, const MotionThresholds& th) {
  CallEvaluation e;
  double cost = 0.0;
  e.why = detail::evaluate_kernel<true>(id, g, number, s, th, cost, nullptr, &e);
  if (e.why == Undefined::kNo) e.cost = cost;
  if (!std::isfinite(e.angle_rad)) e.angle_rad = 0.0;
  if (!std::isfinite(e.distance_m) || (e.target_W && !e.target_W->allFinite())) {
    e.target_W.reset();
    e.distance_m = 0.0;
  }
  if (!e.reference_W.allFinite()) e.reference_W.setZero();
  return e;
}

std::optional<double> call_cost(DescriptorId id, const PreparedGeometry& g, double number,
                                const PreparedSample& s, const MotionThresholds& th) {
  double cost = 0.0;
  if (detail::evaluate_kernel<false>(id, g, number, s, th, cost, nullptr, nullptr) !=
      Undefined::kNo)
    return std::nullopt;
  return cost;
}

CallEvaluation evaluate_call(DescriptorId id, const AttributeValue& x, double number,
                             const MotionSample& s, const MotionThresholds& th) {
  return evaluate_prepared(id, prepare(x), number, prepare(s, th), th);
}

// ---- reachability ----------------------------------------------------------------------

bool ReachabilityModel::reachable(const Eigen::Vector3d& x_W) const {
  if (!sphere) return true;
  const double r = (x_W - sphere->center_W).norm();  // m
  return r >= sphere->min_radius && r <= sphere->max_radius;
}

bool gate_open(const ReachabilityModel& m, const PreparedGeometry& g) {
  if (g.kind != AttributeKind::kPoint && g.kind != AttributeKind::kFrame) return false;
  return m.reachable(g.anchor_W);
}

bool parse_reachability_json(const nlohmann::json& j, const std::string& path,
                             ReachabilityModel& out, std::vector<JsonIssue>& issues) {
  const std::size_t before = issues.size();
  auto error = [&](const std::string& p, std::string msg) {
    issues.push_back({JsonIssue::Severity::kError, p, std::move(msg)});
  };
  if (!j.is_object() || j.size() != 1 || !j.contains("sphere")) {
    if (j.is_object() && j.size() == 1)
      error(json_pointer_append(path, j.begin().key()),
            "unknown reachability model \"" + j.begin().key() + "\" (expected sphere)");
    else
      error(path,
            "reachability must be an object {\"sphere\": {\"center\": [x, y, z], "
            "\"min_radius\": R0, \"max_radius\": R1}}");
    return false;
  }
  const std::string sp = path + "/sphere";
  const auto& js = j["sphere"];
  if (!js.is_object()) {
    error(sp, "a sphere must be an object with center, min_radius and max_radius");
    return false;
  }
  for (const auto& [key, value] : js.items())
    if (key != "center" && key != "min_radius" && key != "max_radius")
      error(json_pointer_append(sp, key),
            "unknown key \"" + key + "\" in a sphere (expected center, min_radius, max_radius)");
  ReachabilityModel::Sphere s;
  // The center reads like a point attribute, so it gets the same checks and messages.
  if (!js.contains("center")) {
    error(sp, "a sphere needs \"center\"");
  } else {
    AttributeValue c;
    std::vector<JsonIssue> sub;
    const std::string cp = sp + "/center", inner = cp + "/point";
    if (parse_attribute_json(nlohmann::json{{"point", js["center"]}}, cp, c, sub))
      s.center_W = std::get<PointAttr>(c).p_W;
    for (auto& issue : sub) {
      // ".../center/point/1" -> ".../center/1": there is no "point" key in the file.
      if (issue.path.starts_with(inner)) issue.path = cp + issue.path.substr(inner.size());
      issues.push_back(std::move(issue));
    }
  }
  auto radius = [&](const char* key, double& r, bool required) {
    if (!js.contains(key)) {
      if (required) error(sp, std::string("a sphere needs \"") + key + "\"");
      return;
    }
    const auto& v = js[key];
    const std::string p = sp + "/" + key;
    if (!v.is_number())
      error(p, "expected a number (m)");
    else if (r = v.get<double>(); !std::isfinite(r) || r < 0.0)
      error(p, "a radius must be a finite number >= 0 (m)");
  };
  radius("min_radius", s.min_radius, false);
  radius("max_radius", s.max_radius, true);
  if (issues.size() == before && s.min_radius > s.max_radius)
    error(sp, "min_radius is larger than max_radius");
  for (std::size_t k = before; k < issues.size(); ++k)
    if (issues[k].severity == JsonIssue::Severity::kError) return false;
  out.sphere = s;
  return true;
}

nlohmann::json reachability_to_json(const ReachabilityModel& m) {
  if (!m.sphere) return nullptr;
  const auto& s = *m.sphere;
  return {{"sphere",
           {{"center", {s.center_W.x(), s.center_W.y(), s.center_W.z()}},
            {"min_radius", s.min_radius},
            {"max_radius", s.max_radius}}}};
}

}  // namespace mdesc::descriptor
