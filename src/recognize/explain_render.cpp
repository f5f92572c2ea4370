// The text and JSON renderings of an Explanation (what `mdesc explain` prints).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "mdesc/recognize/explain.hpp"

namespace mdesc::recognize {
namespace {

constexpr double kRadToDeg = 57.29577951308232;

std::string vec(const Eigen::Vector3d& v) {
  return fmt::format("({:.3f}, {:.3f}, {:.3f})", v.x(), v.y(), v.z());
}

/// Six significant digits: what a reader needs, and stable across optimisation levels.
double r6(double v) { return std::isfinite(v) ? std::stod(fmt::format("{:.6g}", v)) : 0.0; }

nlohmann::json vec_json(const Eigen::Vector3d& v) { return {r6(v.x()), r6(v.y()), r6(v.z())}; }

nlohmann::json number_or_null(const std::optional<double>& v) {
  return v ? nlohmann::json(r6(*v)) : nlohmann::json(nullptr);
}

std::string describe_angle(const CallExplanation& c, double deg) {
  using descriptor::DescriptorId;
  const bool plane = c.kind == descriptor::AttributeKind::kPlane;
  const char* what = c.eval.used_angular ? "the rotation" : "the move";
  switch (c.id) {
    case DescriptorId::kParallelTo:
      return plane ? fmt::format(
                         "{} is {:.0f} deg from the plane's normal (parallel to the plane is 90)",
                         what, deg)
                   : fmt::format("{} is {:.0f} deg off the axis (parallel is 0)", what, deg);
    case DescriptorId::kPerpendicularTo:
      return plane
                 ? fmt::format(
                       "{} is {:.0f} deg off the plane's normal (perpendicular to the plane is 0)",
                       what, deg)
                 : fmt::format("{} makes {:.0f} deg with the axis (perpendicular is 90)", what,
                               deg);
    case DescriptorId::kAngleBetween:
      return fmt::format("{} makes {:.0f} deg with it (wanted {:g})", what, deg, c.number);
    default:
      return "";
  }
}

/// The text lines of the precondition: the verdict, then each conjunct with its place.
void text_preconditions(const Explanation& e, std::string& out) {
  const auto n = e.conditions.size();
  auto it = std::back_inserter(out);
  switch (e.feasibility) {
    case Feasibility::kNoPrecondition:
      out += "Feasible: yes, it has no precondition.\n";
      break;
    case Feasibility::kHolds:
      if (n == 1)
        out += "Feasible: yes, its precondition holds.\n";
      else
        fmt::format_to(it, "Feasible: yes, all {} preconditions hold.\n", n);
      break;
    case Feasibility::kGateClosed:
      out += "Feasible: no, its preconditions hold but a reachable gate in :motion is closed.\n";
      break;
    case Feasibility::kFails:
      fmt::format_to(it, "Feasible: no, {} of {} precondition{} {} false.\n", e.failing, n,
                     n == 1 ? "" : "s", e.failing == 1 ? "is" : "are");
      break;
  }
  std::size_t width = 0;
  for (const auto& c : e.conditions) width = std::max(width, c.text.size());
  width = std::min<std::size_t>(width, 50);
  for (const auto& c : e.conditions)
    fmt::format_to(it, "  {:<5}  {:<{}}  {}:{}{}\n", c.value ? "true" : "FALSE", c.text, width,
                   c.at.file, c.at.line, c.value ? "" : "   <- fails");
}

/// The text lines of the command and of each descriptor call with its cost.
void text_motion(const Explanation& e, std::string& out) {
  auto it = std::back_inserter(out);
  const Sample& s = e.sample;
  fmt::format_to(it, "\nCommand: v = {} m/s (|v| = {:.3f}), w = {} rad/s, hand at {} m\n",
                 vec(s.v_WE), s.v_WE.norm(), vec(s.w_WE), vec(s.p_WE));
  if (e.calls.empty())
    out += "Motion: the action has no :motion, so motion gives no evidence for it.\n";
  for (const auto& c : e.calls) {
    std::string head = fmt::format("{} {}.{} ({})", descriptor::info(c.id).name, c.object,
                                   c.attribute, descriptor::kind_name(c.kind));
    if (c.weight != 1.0) head = fmt::format("{} x {}", c.weight, head);
    std::string cost = c.id == descriptor::DescriptorId::kReachable
                           ? (c.gate_open ? "open" : "CLOSED")
                       : c.eval.cost ? fmt::format("{:.3f}", *c.eval.cost)
                                     : std::string("  -  ");
    fmt::format_to(it, "  {:<40} cost {:>6}  {}\n", head, cost, describe_call(c));
  }
  if (e.total_cost)
    fmt::format_to(it, "  total C = {:.3f} (0 = the motion matches perfectly, 1 = the opposite)\n",
                   *e.total_cost);
}

/// The last line: the rank, the top action when it is another one, the intention.
void text_rank(const Explanation& e, std::string& out) {
  auto it = std::back_inserter(out);
  const char* plural = e.feasible_count == 1 ? "" : "s";
  if (e.rank)
    fmt::format_to(it, "Rank: {} of {} feasible action{}, p = {:.3f}.", *e.rank, e.feasible_count,
                   plural, e.p);
  else
    fmt::format_to(it, "Rank: not ranked; it is not among the {} feasible action{}.",
                   e.feasible_count, plural);
  if (e.top && (!e.feasible || e.top->action != e.action))
    fmt::format_to(it, " The top is ({}) with p = {:.3f}.", e.top->action, e.top->p);
  fmt::format_to(it, " Intention: {}.\n", e.intention ? "(" + *e.intention + ")" : "uncertain");
}

nlohmann::json call_json(const CallExplanation& c) {
  nlohmann::json d = {{"descriptor", descriptor::info(c.id).name},
                      {"object", c.object},
                      {"attribute", c.attribute},
                      {"kind", descriptor::kind_name(c.kind)},
                      {"weight", r6(c.weight)},
                      {"explanation", describe_call(c)}};
  if (c.id == descriptor::DescriptorId::kReachable) {
    d["gate_open"] = c.gate_open;
    return d;
  }
  d["cost"] = number_or_null(c.eval.cost);
  if (!c.eval.cost)
    d["undefined"] = descriptor::undefined_reason(c.eval.why);
  else
    d["angle_deg"] = r6(c.eval.angle_rad * kRadToDeg);
  if (c.eval.target_W) {
    d["target"] = vec_json(*c.eval.target_W);
    d["distance"] = r6(c.eval.distance_m);
  }
  return d;
}

}  // namespace

std::string describe_call(const CallExplanation& c) {
  using descriptor::DescriptorId;
  const auto& e = c.eval;
  if (c.id == DescriptorId::kReachable)
    return c.gate_open ? "within the arm's reach"
                       : "out of the arm's reach: the action is excluded";
  if (!e.cost)
    return fmt::format("no cost in this sample: {}", descriptor::undefined_reason(e.why));
  const double deg = e.angle_rad * kRadToDeg;
  switch (c.id) {
    case DescriptorId::kDirectionOf:
    case DescriptorId::kOppositeTo:
      if (e.target_W)
        return fmt::format(
            "the nearest point {} is {:.3f} m away, {:.0f} deg off the move ({} is {})",
            vec(*e.target_W), e.distance_m, deg,
            c.id == DescriptorId::kDirectionOf ? "toward" : "away",
            c.id == DescriptorId::kDirectionOf ? "0" : "180");
      return fmt::format("{:.0f} deg off the direction to the target", deg);
    case DescriptorId::kRotateAround:
      return e.used_angular
                 ? fmt::format("the rotation axis is {:.0f} deg off the attribute's axis", deg)
                 : fmt::format("the move is {:.0f} deg off the circle around the axis", deg);
    case DescriptorId::kTilt:
      return fmt::format(
          "the rotation axis makes {:.0f} deg with the attribute's axis (tilting is 90)", deg);
    default:
      return describe_angle(c, deg);
  }
}

std::string render_explanation_text(const Explanation& e) {
  std::string out = fmt::format("({}) at t = {:.3f} s, {} recognizer\n\n", e.action, e.sample.t,
                                recognizer_name(e.recognizer));
  text_preconditions(e, out);
  text_motion(e, out);
  out += '\n';
  text_rank(e, out);
  return out;
}

std::string render_explanation_json(const Explanation& e) {
  nlohmann::json j;
  j["action"] = e.action;
  j["t"] = e.sample.t;
  j["recognizer"] = recognizer_name(e.recognizer);
  j["applicable"] = e.applicable;
  j["feasible"] = e.feasible;
  auto& pre = j["preconditions"] = nlohmann::json::array();
  for (const auto& c : e.conditions)
    pre.push_back({{"condition", c.text},
                   {"value", c.value},
                   {"file", c.at.file},
                   {"line", c.at.line},
                   {"column", c.at.column}});
  j["command"] = {{"position", vec_json(e.sample.p_WE)},
                  {"linear", vec_json(e.sample.v_WE)},
                  {"angular", vec_json(e.sample.w_WE)}};
  auto& ds = j["descriptors"] = nlohmann::json::array();
  for (const auto& c : e.calls) ds.push_back(call_json(c));
  j["total_cost"] = number_or_null(e.total_cost);
  j["feasible_count"] = e.feasible_count;
  j["rank"] = e.rank ? nlohmann::json(*e.rank) : nlohmann::json(nullptr);
  j["p"] = e.rank ? r6(e.p) : 0.0;
  j["top"] = e.top ? nlohmann::json({{"action", e.top->action}, {"p", r6(e.top->p)}})
                   : nlohmann::json(nullptr);
  j["intention"] = e.intention ? nlohmann::json(*e.intention) : nlohmann::json(nullptr);
  return j.dump(2) + '\n';
}

}  // namespace mdesc::recognize
