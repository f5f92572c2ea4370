#include "mdesc/recognize/engine.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>

#include "mdesc/descriptor/registry.hpp"
#include "mdesc/ground/limits.hpp"
#include "mdesc/ground/print.hpp"
#include "mdesc/source/ascii.hpp"

namespace mdesc::recognize {
namespace {

using source::lower;

// The bytes of (schema, args): the MotionTable index key of a grounded action.
std::string action_key(ground::ActionRef a) {
  std::string k(sizeof(ground::SchemaId) + a.args.size() * sizeof(ground::ObjectId), '\0');
  std::memcpy(k.data(), &a.schema, sizeof a.schema);
  if (!a.args.empty()) std::memcpy(k.data() + sizeof a.schema, a.args.data(), a.args.size_bytes());
  return k;
}

// Which events can end `a`: a grasp one whose effects add an atom binding a manipulator to
// another object, a release one whose effects delete such an atom (docs/recognition.md,
// "State updates"). Conditional effects count: the event may end the action when they apply.
std::uint8_t event_ends_of(const ground::Task& task, ground::ActionRef a) {
  const ground::Schema& s = task.schemas[a.schema];
  if (s.effect == ground::kNoNode || task.is_manipulator.empty()) return 0;
  std::uint8_t ends = 0;
  std::vector<ground::NodeRef> stack{s.effect};
  while (!stack.empty()) {
    const ground::EffNode& n = task.effects[stack.back()];
    stack.pop_back();
    switch (n.kind) {
      case ground::EffKind::kAdd:
      case ground::EffKind::kDelete: {
        bool manipulator = false, other = false;
        for (const ground::Term& t : task.terms_of(n)) {
          // A quantified variable is some object: never the manipulator itself.
          const bool param = t.is_var && t.value < a.args.size();
          const bool is_m =
              (param || !t.is_var) && task.is_manipulator[param ? a.args[t.value] : t.value];
          (is_m ? manipulator : other) = true;
        }
        if (manipulator && other) ends |= n.kind == ground::EffKind::kAdd ? 1 : 2;
        break;
      }
      case ground::EffKind::kAnd:
        for (auto c : task.children_of(n)) stack.push_back(c);
        break;
      case ground::EffKind::kWhen:
      case ground::EffKind::kForall:
        stack.push_back(task.children[n.first_child]);
        break;
      case ground::EffKind::kNone:
        break;
    }
  }
  return ends;
}

std::size_t event_bit(trace::EventKind e) { return e == trace::EventKind::kGrasp ? 0 : 1; }

}  // namespace

MotionModel MotionModel::build(const ground::Task& task) {
  MotionModel m;
  m.schemas_.resize(task.schemas.size());
  for (ground::SchemaId s = 0; s < task.schemas.size(); ++s)
    for (const ground::MotionCall& call : task.schemas[s].motion) {
      // The table grounds a call through the action's arguments; a call on a constant has
      // none to go through, and lint rejects it (the object must be a parameter).
      if (!call.object.is_var) continue;
      SchemaCall sc;
      sc.id = call.descriptor;
      sc.weight = call.weight;
      sc.parameter = call.object.value;
      sc.attribute = call.attribute;
      sc.number = call.number;
      sc.range = call.range;
      m.schemas_[s].push_back(sc);
    }
  const std::size_t n_attr = task.attribute_names.size();
  for (ground::ObjectId o = 0; o < task.object_names.size(); ++o)
    for (ground::AttributeId a = 0; a < n_attr; ++a)
      if (const auto* v = task.attribute(o, a))
        m.geometry_.add(lower(task.object_names[o]), task.attribute_names[a], *v);
  if (task.reachability) {
    descriptor::ReachabilityModel reach;
    reach.sphere = descriptor::ReachabilityModel::Sphere{
        task.reachability->center_W, task.reachability->min_radius, task.reachability->max_radius};
    m.geometry_.set_reachability(reach);
  }
  return m;
}

Engine::Engine(const ground::Task& task, const MotionModel& model, EngineOptions options)
    : task_(&task),
      model_(&model),
      options_(options),
      grounder_(task),
      geometry_(model.initial_geometry()),
      recognizer_(make_recognizer(options.recognizer, options.params)) {
  refresh_feasible();
}

Engine::~Engine() = default;
Engine::Engine(Engine&&) noexcept = default;

descriptor::ActionIndex Engine::table_action(ground::ActionRef a) {
  std::string key = action_key(a);
  if (auto it = table_index_.find(key); it != table_index_.end()) return it->second;
  std::vector<descriptor::GroundedCall> calls;
  for (const SchemaCall& sc : model_->calls(a.schema)) {
    if (sc.parameter >= a.args.size()) continue;
    const ground::ObjectId obj = a.args[sc.parameter];
    auto g = geometry_.find(lower(task_->object_names[obj]), task_->attribute_names[sc.attribute]);
    if (!g) continue;  // the world lacks it: world validation reports that
    descriptor::GroundedCall call{sc.id, sc.weight, *g, sc.number};
    if (!descriptor::check_call(geometry_, call)) continue;
    calls.push_back(call);
  }
  auto idx = table_.add_action(calls, geometry_);
  table_index_.emplace(std::move(key), idx);
  if (table_ends_.size() <= idx) table_ends_.resize(idx + 1, 0);
  table_ends_[idx] = event_ends_of(*task_, a);
  return idx;
}

bool Engine::gates_open(descriptor::ActionIndex a) const {
  for (const auto& c : table_.calls(a))
    if (c.id == descriptor::DescriptorId::kReachable && !geometry_.gate_open(c.geometry))
      return false;
  return true;
}

void Engine::refresh_feasible() {
  const ground::GroundActionList& applicable = grounder_.applicable();
  feasible_.clear();
  table_ids_.clear();
  ends_.clear();
  for (auto a : applicable) {
    auto idx = table_action(a);
    if (!gates_open(idx)) continue;  // a closed `reachable` in :motion excludes the action
    feasible_.push(a.schema, a.args);
    table_ids_.push_back(idx);
    ends_.push_back(table_ends_[idx]);
  }
  table_.plan(table_ids_, plan_);
  const std::size_t n = feasible_.size();
  costs_.resize(n);
  evidence_.resize(n);
  scores_.assign(n, ActionScore{});
  reset_belief();
}

void Engine::reset_belief() {
  evidence_samples_ = 0;
  last_intention_.reset();
  last_endable_[0].reset();
  last_endable_[1].reset();
  recognizer_->reset(feasible_.size());
  auto p = recognizer_->probabilities();
  for (std::size_t k = 0; k < scores_.size(); ++k) scores_[k] = {std::nullopt, p[k]};
}

std::span<const ActionScore> Engine::step(const Sample& s) {
  double dt = s.dt.value_or(last_t_ ? s.t - *last_t_ : nominal_dt_);
  if (!std::isfinite(dt) || dt < 0) dt = 0;
  last_dt_ = dt;
  // A gap is reported, not a reset: it carries no evidence, and the sample after it weighs
  // one usual period (the operator's command is evidence, the pause before it is not).
  after_gap_ = s.gap || (last_t_ && dt > options_.max_gap);
  double dt_evidence = dt;
  if (after_gap_ || dt <= 0)
    dt_evidence = nominal_dt_;
  else
    nominal_dt_ = dt;
  last_t_ = s.t;
  sample_had_evidence_ = false;
  if (feasible_.empty()) return scores_;

  descriptor::MotionSample ms;
  ms.p_WE = s.p_WE;
  ms.v_WE = s.v_WE;
  ms.w_WE = s.w_WE;
  ms.dt = dt;
  const descriptor::PreparedSample prepared = descriptor::prepare(ms, options_.thresholds);
  descriptor::CostOptions copt;
  copt.thresholds = options_.thresholds;
  copt.lambda = options_.params.lambda;
  copt.d0 = options_.params.d0;
  plan_.cost(geometry_, prepared, copt, costs_);

  const bool want_goals = options_.recognizer == RecognizerKind::kMaxent ||
                          options_.recognizer == RecognizerKind::kFused;
  for (std::size_t k = 0; k < costs_.size(); ++k) {
    ActionEvidence& e = evidence_[k];
    switch (costs_[k].evidence) {
      case descriptor::Evidence::kCost:
        e.cost = costs_[k].cost;
        break;
      case descriptor::Evidence::kNone:
        e.cost.reset();
        break;
      case descriptor::Evidence::kExcluded:
        e.cost = 1.0;
        break;
    }
    sample_had_evidence_ = sample_had_evidence_ || e.cost.has_value();
    // The closest point of the first direction-of target, which the batch kernels computed.
    if (want_goals)
      e.goal_W = plan_.goal_W(k);
    else
      e.goal_W.reset();
  }
  if (sample_had_evidence_) {
    // Only evidence moves a belief: an idle sample leaves every recognizer as it was.
    ++evidence_samples_;
    SampleEvidence se;
    se.dt = dt_evidence;
    se.p_WE = s.p_WE;
    se.v_WE = s.v_WE;
    se.linear_idle = prepared.linear_idle;
    se.actions = evidence_;
    recognizer_->update(se);
    if (const auto i = intention()) {
      ground::GroundAction a = feasible_.value(*i);
      for (auto ev : {trace::EventKind::kGrasp, trace::EventKind::kRelease})
        if (ends_[*i] & (1u << event_bit(ev))) last_endable_[event_bit(ev)] = a;
      last_intention_ = std::move(a);
    }
  }
  auto p = recognizer_->probabilities();
  for (std::size_t k = 0; k < scores_.size(); ++k) scores_[k] = {evidence_[k].cost, p[k]};
  return scores_;
}

bool Engine::event_ends(std::size_t feasible_index, trace::EventKind event) const {
  return feasible_index < ends_.size() && (ends_[feasible_index] & (1u << event_bit(event)));
}

std::optional<ground::GroundAction> Engine::event_candidate(trace::EventKind event) const {
  const auto& a = last_endable_[event_bit(event)];
  if (a && feasible_index(*a)) return a;
  // A single feasible action is recognized symbolically, with or without motion.
  if (feasible_.size() == 1 && event_ends(0, event)) return feasible_.value(0);
  return std::nullopt;
}

std::optional<CommitResult> Engine::commit_event(trace::EventKind event) {
  auto a = event_candidate(event);
  if (!a) return std::nullopt;
  return commit(*a);
}

std::optional<std::size_t> Engine::intention() const {
  if (feasible_.empty()) return std::nullopt;
  if (feasible_.size() == 1) return 0;  // recognized symbolically
  // A tie is not an intention, and neither is a belief that no evidence has moved yet.
  if (!evidence_backed() || !top_is_strict()) return std::nullopt;
  return recognizer_->intention();
}

bool Engine::top_is_strict() const {
  auto p = recognizer_->probabilities();
  if (p.size() < 2) return !p.empty();
  double best = -1, second = -1;
  for (double v : p) {
    if (v > best) {
      second = best;
      best = v;
    } else if (v > second) {
      second = v;
    }
  }
  return best > second;
}

std::optional<std::size_t> Engine::top() const {
  if (feasible_.empty()) return std::nullopt;
  auto p = recognizer_->probabilities();
  return static_cast<std::size_t>(std::max_element(p.begin(), p.end()) - p.begin());
}

std::string Engine::name(ground::ActionRef a) const {
  std::string out = task_->schemas[a.schema].name;
  for (auto o : a.args) {
    out += ' ';
    out += task_->object_names[o];
  }
  return out;
}

std::string Engine::name(std::size_t feasible_index) const {
  return name(feasible_[feasible_index]);
}

diag::Expected<ground::GroundAction> Engine::parse_action(std::string_view text) const {
  return ground::parse_action(*task_, text);
}

std::optional<std::size_t> Engine::feasible_index(ground::ActionRef a) const {
  for (std::size_t k = 0; k < feasible_.size(); ++k) {
    auto f = feasible_[k];
    if (f.schema == a.schema &&
        std::equal(f.args.begin(), f.args.end(), a.args.begin(), a.args.end()))
      return k;
  }
  return std::nullopt;
}

CommitResult Engine::commit(ground::ActionRef a) {
  CommitResult r;
  r.action = ground::GroundAction{a.schema, {a.args.begin(), a.args.end()}};
  r.change = grounder_.apply(r.action);
  refresh_feasible();
  r.feasible_after = feasible_.size();
  return r;
}

diag::Status Engine::update_attribute(std::string_view object, std::string_view attribute,
                                      const descriptor::AttributeValue& value) {
  using diag::DiagId;
  auto obj = task_->find_object(object);
  if (!obj)
    return diag::failure(DiagId::WorldUnknownObject, fmt::format("unknown object \"{}\"", object));
  auto attr = task_->find_attribute(lower(attribute));
  auto g = geometry_.find(lower(object), lower(attribute));
  if (!attr || !g)
    return diag::failure(DiagId::WorldUnknownAttribute,
                         fmt::format("{} has no attribute \"{}\"", object, attribute));
  if (!geometry_.update(*g, value))
    return diag::failure(DiagId::WorldAttributeKind,
                         fmt::format("{}.{} is a {}, not a {}", object, attribute,
                                     descriptor::kind_name(geometry_.kind(*g)),
                                     descriptor::kind_name(descriptor::kind_of(value))));
  grounder_.set_attribute(*obj, *attr, value);
  // Gates may open or close: keep the belief when the feasible set stays the same.
  const ground::GroundActionList before = feasible_;
  const auto& applicable = grounder_.applicable();
  bool same = true;
  std::size_t k = 0;
  for (auto a : applicable) {
    if (!gates_open(table_action(a))) continue;
    if (k >= before.size() ||
        !(before.value(k) == ground::GroundAction{a.schema, {a.args.begin(), a.args.end()}})) {
      same = false;
      break;
    }
    ++k;
  }
  if (!same || k != before.size()) refresh_feasible();
  return {};
}

diag::Expected<ground::GroundActionList> grounded_actions(const ground::Task& task,
                                                          const MotionModel* model, bool reachable,
                                                          std::string_view schema) {
  std::optional<ground::SchemaId> only;
  if (!schema.empty()) {
    auto found = ground::find_schema_or_explain(task, schema);
    if (!found) return std::move(found).error();
    only = *found;
  }
  ground::GroundActionList list;
  try {
    list = reachable ? ground::Grounder(task).reachable()
                     : Engine(task, *model, EngineOptions{}).feasible();
  } catch (const ground::GroundingLimitExceeded& e) {
    return diag::failure(diag::DiagId::GroundingLimit, e.what());
  }
  if (only) return ground::only_schema(list, *only);
  return list;
}

}  // namespace mdesc::recognize
