#include "mdesc/recognize/explain.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>

namespace mdesc::recognize {
namespace {

// Evaluates compiled conditions under a binding of variable slots to objects.
class ConditionEvaluator {
 public:
  ConditionEvaluator(const ground::Task& task, const ground::Grounder& g,
                     std::vector<ground::ObjectId> binding)
      : task_(task), grounder_(g), binding_(std::move(binding)) {}

  ground::ObjectId object(const ground::Term& t) const {
    return t.is_var ? binding_[t.value] : t.value;
  }

  bool eval(ground::NodeRef ref) {
    const ground::CondNode& n = task_.nodes[ref];
    switch (n.kind) {
      case ground::CondKind::kTrue:
        return true;
      case ground::CondKind::kFalse:
        return false;
      case ground::CondKind::kAtom: {
        args_.clear();
        for (const auto& t : task_.terms_of(n)) args_.push_back(object(t));
        return grounder_.holds(n.pred, args_);
      }
      case ground::CondKind::kEquals: {
        auto ts = task_.terms_of(n);
        return ts.size() == 2 && object(ts[0]) == object(ts[1]);
      }
      case ground::CondKind::kGeometric: {
        auto ts = task_.terms_of(n);
        if (ts.empty()) return false;
        const auto* v = task_.attribute(object(ts[0]), n.attribute);
        if (!v) return false;
        if (!task_.reachability) return true;  // no model: everything counts as reachable
        if (const auto* p = std::get_if<descriptor::PointAttr>(v))
          return task_.reachability->contains(p->p_W);
        if (const auto* f = std::get_if<descriptor::FrameAttr>(v))
          return task_.reachability->contains(f->o_W);
        return false;
      }
      case ground::CondKind::kNot:
        return !eval(task_.children_of(n)[0]);
      case ground::CondKind::kAnd:
        for (auto c : task_.children_of(n))
          if (!eval(c)) return false;
        return true;
      case ground::CondKind::kOr:
        for (auto c : task_.children_of(n))
          if (eval(c)) return true;
        return false;
      case ground::CondKind::kExists:
      case ground::CondKind::kForall:
        return quantify(n, 0, n.kind == ground::CondKind::kExists);
    }
    return false;
  }

  std::string spell(ground::NodeRef ref) const {
    const ground::CondNode& n = task_.nodes[ref];
    auto terms = [&] {
      std::string s;
      for (const auto& t : task_.terms_of(n)) {
        s += ' ';
        s += t.is_var && t.value >= bound_ ? var_name(t.value) : task_.object_names[object(t)];
      }
      return s;
    };
    auto kids = [&](const char* op) {
      std::string s = fmt::format("({}", op);
      for (auto c : task_.children_of(n)) {
        s += ' ';
        s += spell(c);
      }
      return s + ')';
    };
    switch (n.kind) {
      case ground::CondKind::kTrue:
        return "(and)";
      case ground::CondKind::kFalse:
        return "(or)";
      case ground::CondKind::kAtom:
        return fmt::format("({}{})", task_.predicates[n.pred].name, terms());
      case ground::CondKind::kEquals:
        return fmt::format("(={})", terms());
      case ground::CondKind::kGeometric:
        return fmt::format("({}{} {})", descriptor::info(n.descriptor).name, terms(),
                           task_.attribute_names[n.attribute]);
      case ground::CondKind::kNot:
        return kids("not");
      case ground::CondKind::kAnd:
        return kids("and");
      case ground::CondKind::kOr:
        return kids("or");
      case ground::CondKind::kExists:
      case ground::CondKind::kForall: {
        std::string vars;
        for (auto slot : task_.vars_of(n)) {
          if (!vars.empty()) vars += ' ';
          vars += var_name(slot);
        }
        return fmt::format("({} ({}) {})",
                           n.kind == ground::CondKind::kExists ? "exists" : "forall", vars,
                           spell(task_.children_of(n)[0]));
      }
    }
    return "?";
  }

  void set_bound(std::size_t params, const ground::Schema* schema) {
    bound_ = static_cast<std::uint32_t>(params);
    schema_ = schema;
  }

 private:
  std::string var_name(std::uint32_t slot) const {
    if (schema_ && slot < schema_->vars.size()) return schema_->vars[slot].name;
    return fmt::format("?v{}", slot);
  }

  bool quantify(const ground::CondNode& n, std::uint32_t k, bool exists) {
    auto slots = task_.vars_of(n);
    if (k == slots.size()) return eval(task_.children_of(n)[0]);
    const auto& dom = task_.quantified_domain(n.first_var, k);
    if (binding_.size() <= slots[k]) binding_.resize(slots[k] + 1);
    for (auto o : dom.objects) {
      binding_[slots[k]] = o;
      if (quantify(n, k + 1, exists) == exists) return exists;
    }
    return !exists;
  }

  const ground::Task& task_;
  const ground::Grounder& grounder_;
  std::vector<ground::ObjectId> binding_;
  std::vector<ground::ObjectId> args_;
  std::uint32_t bound_ = 0;
  const ground::Schema* schema_ = nullptr;
};

}  // namespace

std::vector<ConditionValue> explain_precondition(const ground::Task& task,
                                                 const ground::Grounder& grounder,
                                                 ground::ActionRef action) {
  std::vector<ConditionValue> out;
  const ground::Schema& schema = task.schemas[action.schema];
  if (schema.precondition == ground::kNoNode) return out;
  std::vector<ground::ObjectId> binding(action.args.begin(), action.args.end());
  binding.resize(schema.vars.size());
  ConditionEvaluator ev(task, grounder, binding);
  ev.set_bound(schema.param_count, &schema);
  const ground::CondNode& root = task.nodes[schema.precondition];
  std::vector<ground::NodeRef> parts;
  if (root.kind == ground::CondKind::kAnd)
    for (auto c : task.children_of(root)) parts.push_back(c);
  else
    parts.push_back(schema.precondition);
  for (auto p : parts) out.push_back({ev.spell(p), ev.eval(p), task.nodes[p].range});
  return out;
}

std::vector<CallExplanation> explain_motion(const Engine& engine, ground::ActionRef action,
                                            const Sample& s) {
  std::vector<CallExplanation> out;
  const auto& geo = engine.geometry();
  const auto& task = engine.task();
  descriptor::MotionSample ms;
  ms.p_WE = s.p_WE;
  ms.v_WE = s.v_WE;
  ms.w_WE = s.w_WE;
  ms.dt = s.dt.value_or(0.01);
  const auto prepared = descriptor::prepare(ms, engine.options().thresholds);
  for (const SchemaCall& sc : engine.model().calls(action.schema)) {
    if (sc.parameter >= action.args.size()) continue;
    CallExplanation e;
    e.id = sc.id;
    e.object = task.object_names[action.args[sc.parameter]];
    e.attribute = task.attribute_names[sc.attribute];
    e.weight = sc.weight;
    e.number = sc.number;
    e.range = sc.range;
    std::string obj = e.object;
    for (char& c : obj) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    auto g = geo.find(obj, e.attribute);
    if (!g) continue;
    e.kind = geo.kind(*g);
    if (sc.id == descriptor::DescriptorId::kReachable) {
      e.gate_open = geo.gate_open(*g);
      e.eval.why = descriptor::Undefined::kGate;
    } else {
      e.eval = descriptor::evaluate_prepared(sc.id, geo.prepared(*g), sc.number, prepared,
                                             engine.options().thresholds);
    }
    out.push_back(std::move(e));
  }
  return out;
}

std::optional<double> combined_cost(const Engine& engine, const std::vector<CallExplanation>& calls,
                                    const Sample& s) {
  double num = 0, den = 0;
  std::optional<Eigen::Vector3d> target;
  for (const auto& c : calls) {
    if (!target && c.id == descriptor::DescriptorId::kDirectionOf && c.eval.target_W)
      target = c.eval.target_W;
    if (!c.eval.cost) continue;
    num += c.weight * *c.eval.cost;
    den += c.weight;
  }
  if (den <= 0) return std::nullopt;
  double cost = num / den;
  const auto& p = engine.options().params;
  if (p.lambda > 0 && target) {
    const double d = (*target - s.p_WE).norm();
    cost += p.lambda * d / (d + p.d0);
  }
  return cost;
}

namespace {

SourcePlace place(const source::SourceManager& sm, source::SourceRange r) {
  if (!r.valid()) return {};
  const auto lc = sm.line_col(r.start());
  return {sm.name(r.file), lc.line, lc.column};
}

Feasibility feasibility(const Explanation& e) {
  if (e.conditions.empty()) return Feasibility::kNoPrecondition;
  if (e.applicable && e.feasible) return Feasibility::kHolds;
  if (e.applicable) return Feasibility::kGateClosed;
  return Feasibility::kFails;
}

/// The rank of feasible action `k` by probability, ties broken by feasible() order.
std::size_t rank_of(std::span<const ActionScore> scores, std::size_t k) {
  std::size_t rank = 1;
  for (std::size_t j = 0; j < scores.size(); ++j)
    if (j != k && (scores[j].p > scores[k].p || (scores[j].p == scores[k].p && j < k))) ++rank;
  return rank;
}

}  // namespace

diag::Expected<Explanation> explain(const Engine& engine, const source::SourceManager& sm,
                                    const Sample& s, std::string_view action) {
  auto parsed = engine.parse_action(action);
  if (!parsed) return std::move(parsed).error();
  const ground::GroundAction& a = *parsed;
  Explanation e;
  e.action = engine.name(a);
  e.sample = s;
  e.recognizer = engine.options().recognizer;
  for (auto& c : explain_precondition(engine.task(), engine.grounder(), a)) {
    e.failing += c.value ? 0 : 1;
    e.conditions.push_back({std::move(c.text), c.value, place(sm, c.range)});
  }
  e.applicable = engine.grounder().is_applicable(a);
  const auto feasible_at = engine.feasible_index(a);
  e.feasible = feasible_at.has_value();
  e.feasibility = feasibility(e);
  e.calls = explain_motion(engine, a, s);
  e.total_cost = combined_cost(engine, e.calls, s);
  e.feasible_count = engine.feasible().size();
  const auto scores = engine.scores();
  if (feasible_at) {
    e.rank = rank_of(scores, *feasible_at);
    e.p = scores[*feasible_at].p;
  }
  if (const auto top = engine.top()) e.top = RankedAction{engine.name(*top), scores[*top].p};
  if (const auto i = engine.intention()) e.intention = engine.name(*i);
  return e;
}

}  // namespace mdesc::recognize
