#include "explain.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "mdesc/recognize/explain.hpp"
#include "trace_runner.hpp"

namespace mdesc::cli {
namespace {

constexpr double kRadToDeg = 57.29577951308232;

std::string vec(const Eigen::Vector3d& v) {
  return fmt::format("({:.3f}, {:.3f}, {:.3f})", v.x(), v.y(), v.z());
}

/// Six significant digits: what a reader needs, and stable across optimisation levels.
double r6(double v) { return std::isfinite(v) ? std::stod(fmt::format("{:.6g}", v)) : 0.0; }

nlohmann::json vec_json(const Eigen::Vector3d& v) { return {r6(v.x()), r6(v.y()), r6(v.z())}; }

/// One plain sentence on what a call measured.
std::string describe(const recognize::CallExplanation& c) {
  using descriptor::DescriptorId;
  const auto& e = c.eval;
  if (c.id == DescriptorId::kReachable)
    return c.gate_open ? "within the arm's reach"
                       : "out of the arm's reach: the action is excluded";
  if (!e.cost)
    return fmt::format("no cost in this sample: {}", descriptor::undefined_reason(e.why));
  const double deg = e.angle_rad * kRadToDeg;
  const char* what = e.used_angular ? "the rotation" : "the move";
  switch (c.id) {
    case DescriptorId::kParallelTo:
      return c.kind == descriptor::AttributeKind::kPlane
                 ? fmt::format(
                       "{} is {:.0f} deg from the plane's normal (parallel to the plane is 90)",
                       what, deg)
                 : fmt::format("{} is {:.0f} deg off the axis (parallel is 0)", what, deg);
    case DescriptorId::kPerpendicularTo:
      return c.kind == descriptor::AttributeKind::kPlane
                 ? fmt::format(
                       "{} is {:.0f} deg off the plane's normal (perpendicular to the plane is 0)",
                       what, deg)
                 : fmt::format("{} makes {:.0f} deg with the axis (perpendicular is 90)", what,
                               deg);
    case DescriptorId::kDirectionOf:
    case DescriptorId::kOppositeTo:
      if (e.target_W)
        return fmt::format(
            "the nearest point {} is {:.3f} m away, {:.0f} deg off the move ({} is {})",
            vec(*e.target_W), e.distance_m, deg,
            c.id == DescriptorId::kDirectionOf ? "toward" : "away",
            c.id == DescriptorId::kDirectionOf ? "0" : "180");
      return fmt::format("{:.0f} deg off the direction to the target", deg);
    case DescriptorId::kAngleBetween:
      return fmt::format("{} makes {:.0f} deg with it (wanted {:g})", what, deg, c.number);
    case DescriptorId::kRotateAround:
      return e.used_angular
                 ? fmt::format("the rotation axis is {:.0f} deg off the attribute's axis", deg)
                 : fmt::format("the move is {:.0f} deg off the circle around the axis", deg);
    case DescriptorId::kTilt:
      return fmt::format(
          "the rotation axis makes {:.0f} deg with the attribute's axis (tilting is 90)", deg);
    case DescriptorId::kReachable:
      break;
  }
  return "";
}

struct Located {
  std::string file;
  std::uint32_t line = 0, column = 0;
};

Located locate(const source::SourceManager& sm, source::SourceRange r) {
  if (!r.valid()) return {};
  auto lc = sm.line_col(r.start());
  return {sm.name(r.file), lc.line, lc.column};
}

/// Runs the trace up to --at and keeps the engine's state there.
class StopAt final : public TraceListener {
 public:
  explicit StopAt(double at) : at_(at) {}
  void on_sample(const recognize::Engine&, const trace::TraceRecord& r) override {
    if (r.t >= at_ - 1e-9) {
      done_ = true;
      sample_.t = r.t;
      sample_.p_WE = r.position_W;
      sample_.v_WE = r.linear_W;
      sample_.w_WE = r.angular_W.value_or(Eigen::Vector3d::Zero());
      sample_.dt = r.dt > 0 ? r.dt : 0.01;
    }
  }
  bool done() const override { return done_; }
  recognize::Sample sample_;
  bool done_ = false;

 private:
  double at_;
};

}  // namespace

void setup_explain(CLI::App& app, RunState& state) {
  auto o = std::make_shared<ExplainOptions>();
  auto* sub = app.add_subcommand("explain", "Say in plain words why an action is (not) recognized");
  sub->add_option("DOMAIN", o->paths.domain, "PDDL domain file")->required();
  sub->add_option("WORLD", o->paths.world, "World: a *.world.json file or a PDDL problem")
      ->required();
  sub->add_option("ACTION", o->action, "Grounded action, e.g. \"pick sponge1 table1 jaco\"")
      ->required();
  auto* lin = sub->add_option("--linear", o->linear, "Commanded linear velocity VX VY VZ (m/s)")
                  ->expected(3);
  sub->add_option("--angular", o->angular, "Commanded angular velocity WX WY WZ (rad/s)")
      ->expected(3);
  sub->add_option("--position", o->position,
                  "End-effector position X Y Z (m); default: the world's manipulator")
      ->expected(3);
  auto* tr =
      sub->add_option("--trace", o->trace, "Take the command and the state from this trace ...");
  auto* at = sub->add_option("--at", o->at, "... at the first sample at or after this time (s)");
  tr->needs(at);
  at->needs(tr);
  tr->excludes(lin);
  add_recognizer_options(sub, o->recognizer);
  const std::map<std::string, ExplainFormat> formats{{"text", ExplainFormat::kText},
                                                     {"json", ExplainFormat::kJson}};
  sub->add_option("--format", o->format, "Output format: text or json")
      ->transform(CLI::CheckedTransformer(formats, CLI::ignore_case))
      ->default_str("text");
  add_world_options(sub, o->paths, o->color);
  sub->footer(
      "Examples:\n"
      "  mdesc explain domains/kitchen.pddl examples/kitchen/kitchen.world.json \\\n"
      "      \"pick sponge1 table1 jaco\" --linear 0.05 0.05 -0.1\n"
      "  mdesc explain domains/kitchen.pddl examples/kitchen/kitchen.world.json \\\n"
      "      \"place sponge1 table1 jaco\" --trace examples/kitchen/pick-sponge.trace.ndjson --at "
      "2.5\n"
      "\n"
      "Exit status: 0 success (whether or not the action is feasible), 2 usage or input error.");
  sub->final_callback([o, &state] { state.exit_code = run_explain(*o, state.io); });
}

int run_explain(const ExplainOptions& o, Io& io) {
  auto session = load_session(o.paths, io, o.color);
  if (!session) return kExitInput;
  RecognizerCli rec = o.recognizer;
  if (!resolve_recognizer(rec, io)) return kExitInput;
  const recognize::EngineOptions eo = rec.engine;
  const recognize::RecognizerKind kind = eo.recognizer;

  // The state and sample: from the trace at --at, or the world's initial state and the
  // command given on the command line.
  std::optional<recognize::Engine> engine;
  recognize::Sample sample;
  if (!o.trace.empty()) {
    if (!std::isfinite(*o.at)) {
      io.err << "mdesc: error: --at takes a finite time in seconds\n";
      return kExitInput;
    }
    StopAt stop(*o.at);
    std::string err;
    TraceRunOptions ro;
    ro.max_gap = eo.max_gap;
    engine.emplace(*session->task, *session->model, eo);
    if (int code = run_trace(*engine, o.trace, ro, stop, err); code != kExitOk) {
      io.err << err;
      return code;
    }
    if (!stop.done_) {
      io.err << fmt::format("mdesc: error: '{}' has no sample at or after t = {} s\n", o.trace,
                            *o.at);
      return kExitInput;
    }
    sample = stop.sample_;
  } else {
    engine.emplace(*session->task, *session->model, eo);
    if (o.position.size() == 3)
      sample.p_WE = Eigen::Vector3d(o.position[0], o.position[1], o.position[2]);
    else if (session->world->manipulator)
      sample.p_WE = session->world->manipulator->p_WE;
    if (o.linear.size() == 3) sample.v_WE = Eigen::Vector3d(o.linear[0], o.linear[1], o.linear[2]);
    if (o.angular.size() == 3)
      sample.w_WE = Eigen::Vector3d(o.angular[0], o.angular[1], o.angular[2]);
    if (!sample.p_WE.allFinite() || !sample.v_WE.allFinite() || !sample.w_WE.allFinite()) {
      io.err << "mdesc: error: --position, --linear and --angular take finite numbers\n";
      return kExitInput;
    }
    sample.dt = 0.01;
    engine->step(sample);
  }

  auto parsed = engine->parse_action(o.action);
  if (!parsed.action) {
    io.err << fmt::format("mdesc: error: {}\n", parsed.error);
    return kExitInput;
  }
  const ground::GroundAction& action = *parsed.action;
  const std::string name = engine->name(action);
  const auto conditions =
      recognize::explain_precondition(*session->task, engine->grounder(), action);
  const bool applicable = engine->grounder().is_applicable(action);
  const auto feasible_at = engine->feasible_index(action);
  const auto calls = recognize::explain_motion(*engine, action, sample);
  const auto total = recognize::combined_cost(*engine, calls, sample);
  const auto scores = engine->scores();
  std::size_t rank = 0;
  if (feasible_at) {
    rank = 1;
    for (std::size_t k = 0; k < scores.size(); ++k)
      if (k != *feasible_at && (scores[k].p > scores[*feasible_at].p ||
                                (scores[k].p == scores[*feasible_at].p && k < *feasible_at)))
        ++rank;
  }
  const auto top = engine->top();
  const auto intention = engine->intention();

  if (o.format == ExplainFormat::kJson) {
    nlohmann::json j;
    j["action"] = name;
    j["t"] = sample.t;
    j["recognizer"] = recognize::recognizer_name(kind);
    j["applicable"] = applicable;
    j["feasible"] = feasible_at.has_value();
    auto& pre = j["preconditions"] = nlohmann::json::array();
    for (const auto& c : conditions) {
      auto at = locate(session->sm, c.range);
      pre.push_back({{"condition", c.text},
                     {"value", c.value},
                     {"file", at.file},
                     {"line", at.line},
                     {"column", at.column}});
    }
    j["command"] = {{"position", vec_json(sample.p_WE)},
                    {"linear", vec_json(sample.v_WE)},
                    {"angular", vec_json(sample.w_WE)}};
    auto& ds = j["descriptors"] = nlohmann::json::array();
    for (const auto& c : calls) {
      nlohmann::json d = {{"descriptor", descriptor::info(c.id).name},
                          {"object", c.object},
                          {"attribute", c.attribute},
                          {"kind", descriptor::kind_name(c.kind)},
                          {"weight", r6(c.weight)},
                          {"explanation", describe(c)}};
      if (c.id == descriptor::DescriptorId::kReachable) {
        d["gate_open"] = c.gate_open;
      } else {
        d["cost"] = c.eval.cost ? nlohmann::json(r6(*c.eval.cost)) : nlohmann::json(nullptr);
        if (!c.eval.cost)
          d["undefined"] = descriptor::undefined_reason(c.eval.why);
        else
          d["angle_deg"] = r6(c.eval.angle_rad * kRadToDeg);
        if (c.eval.target_W) {
          d["target"] = vec_json(*c.eval.target_W);
          d["distance"] = r6(c.eval.distance_m);
        }
      }
      ds.push_back(std::move(d));
    }
    j["total_cost"] = total ? nlohmann::json(r6(*total)) : nlohmann::json(nullptr);
    j["feasible_count"] = engine->feasible().size();
    if (feasible_at) {
      j["rank"] = rank;
      j["p"] = r6(scores[*feasible_at].p);
    } else {
      j["rank"] = nullptr;
      j["p"] = 0.0;
    }
    j["top"] = top ? nlohmann::json({{"action", engine->name(*top)}, {"p", r6(scores[*top].p)}})
                   : nlohmann::json(nullptr);
    j["intention"] = intention ? nlohmann::json(engine->name(*intention)) : nlohmann::json(nullptr);
    io.out << j.dump(2) << '\n';
    return kExitOk;
  }

  auto& out = io.out;
  out << fmt::format("({}) at t = {:.3f} s, {} recognizer\n\n", name, sample.t,
                     recognize::recognizer_name(kind));
  std::size_t failing = 0;
  for (const auto& c : conditions) failing += c.value ? 0 : 1;
  if (conditions.empty())
    out << "Feasible: yes, it has no precondition.\n";
  else if (applicable && feasible_at && conditions.size() == 1)
    out << "Feasible: yes, its precondition holds.\n";
  else if (applicable && feasible_at)
    out << fmt::format("Feasible: yes, all {} preconditions hold.\n", conditions.size());
  else if (applicable)
    out << "Feasible: no, its preconditions hold but a reachable gate in :motion is closed.\n";
  else
    out << fmt::format("Feasible: no, {} of {} precondition{} {} false.\n", failing,
                       conditions.size(), conditions.size() == 1 ? "" : "s",
                       failing == 1 ? "is" : "are");
  std::size_t width = 0;
  for (const auto& c : conditions) width = std::max(width, c.text.size());
  width = std::min<std::size_t>(width, 50);
  for (const auto& c : conditions) {
    auto at = locate(session->sm, c.range);
    out << fmt::format("  {:<5}  {:<{}}  {}:{}{}\n", c.value ? "true" : "FALSE", c.text, width,
                       at.file, at.line, c.value ? "" : "   <- fails");
  }
  out << fmt::format("\nCommand: v = {} m/s (|v| = {:.3f}), w = {} rad/s, hand at {} m\n",
                     vec(sample.v_WE), sample.v_WE.norm(), vec(sample.w_WE), vec(sample.p_WE));
  if (calls.empty())
    out << "Motion: the action has no :motion, so motion gives no evidence for it.\n";
  for (const auto& c : calls) {
    std::string head = fmt::format("{} {}.{} ({})", descriptor::info(c.id).name, c.object,
                                   c.attribute, descriptor::kind_name(c.kind));
    if (c.weight != 1.0) head = fmt::format("{} x {}", c.weight, head);
    std::string cost = c.id == descriptor::DescriptorId::kReachable
                           ? (c.gate_open ? "open" : "CLOSED")
                       : c.eval.cost ? fmt::format("{:.3f}", *c.eval.cost)
                                     : std::string("  -  ");
    out << fmt::format("  {:<40} cost {:>6}  {}\n", head, cost, describe(c));
  }
  if (total)
    out << fmt::format("  total C = {:.3f} (0 = the motion matches perfectly, 1 = the opposite)\n",
                       *total);
  out << '\n';
  if (feasible_at)
    out << fmt::format("Rank: {} of {} feasible action{}, p = {:.3f}.", rank,
                       engine->feasible().size(), engine->feasible().size() == 1 ? "" : "s",
                       scores[*feasible_at].p);
  else
    out << fmt::format("Rank: not ranked; it is not among the {} feasible action{}.",
                       engine->feasible().size(), engine->feasible().size() == 1 ? "" : "s");
  if (top && (!feasible_at || *top != *feasible_at))
    out << fmt::format(" The top is ({}) with p = {:.3f}.", engine->name(*top), scores[*top].p);
  out << fmt::format(" Intention: {}.\n",
                     intention ? "(" + engine->name(*intention) + ")" : std::string("uncertain"));
  return kExitOk;
}

}  // namespace mdesc::cli
