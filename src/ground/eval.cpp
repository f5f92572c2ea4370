#include "eval.hpp"

#include <array>

namespace mdesc::ground {
Eigen::Vector3d gate_point_W(const descriptor::AttributeValue& v) {
  struct Visitor {
    Eigen::Vector3d operator()(const descriptor::PointAttr& p) const { return p.p_W; }
    Eigen::Vector3d operator()(const descriptor::LineAttr& l) const {
      return 0.5 * (l.a_W + l.b_W);
    }
    Eigen::Vector3d operator()(const descriptor::PlaneAttr& s) const {
      return s.b_W + 0.5 * (s.a_W - s.b_W) + 0.5 * (s.c_W - s.b_W);
    }
    Eigen::Vector3d operator()(const descriptor::FrameAttr& f) const { return f.o_W; }
  };
  return std::visit(Visitor{}, v);
}

std::optional<AtomId> Evaluator::find_atom(const CondNode& n, const std::uint32_t* binding) const {
  std::array<std::uint32_t, 16> small{};
  std::vector<std::uint32_t> large;
  std::uint32_t* args = small.data();
  if (n.term_count > small.size()) {
    large.resize(n.term_count);
    args = large.data();
  }
  const Term* t = task_.terms.data() + n.first_term;
  for (std::uint32_t k = 0; k < n.term_count; ++k)
    args[k] = t[k].is_var ? binding[t[k].value] : t[k].value;
  return atoms_.find(n.pred, {args, n.term_count});
}

bool Evaluator::gate(const CondNode& n, const std::uint32_t* binding) const {
  const Term& t = task_.terms[n.first_term];
  const ObjectId o = t.is_var ? binding[t.value] : t.value;
  const auto& value = (*geometry_.attributes)[o * geometry_.attribute_count + n.attribute];
  if (!value) return false;  // no geometry, no reach (validation reports the missing attribute)
  if (!geometry_.reachability->has_value()) return true;  // no model: everything is in reach
  return (*geometry_.reachability)->contains(gate_point_W(*value));
}

bool Evaluator::holds(NodeRef ref, std::uint32_t* binding) const {
  const CondNode& n = task_.nodes[ref];
  switch (n.kind) {
    case CondKind::kTrue:
      return true;
    case CondKind::kFalse:
      return false;
    case CondKind::kAtom: {
      auto a = find_atom(n, binding);
      return a && truth_.test(*a);
    }
    case CondKind::kEquals: {
      const Term& x = task_.terms[n.first_term];
      const Term& y = task_.terms[n.first_term + 1];
      return (x.is_var ? binding[x.value] : x.value) == (y.is_var ? binding[y.value] : y.value);
    }
    case CondKind::kGeometric:
      return gate(n, binding);
    case CondKind::kNot:
      return !holds(task_.children[n.first_child], binding);
    case CondKind::kAnd:
      for (auto c : task_.children_of(n))
        if (!holds(c, binding)) return false;
      return true;
    case CondKind::kOr:
      for (auto c : task_.children_of(n))
        if (holds(c, binding)) return true;
      return false;
    case CondKind::kExists: {
      const NodeRef body = task_.children[n.first_child];
      return any_assignment(n, 0, binding, [&] { return holds(body, binding); });
    }
    case CondKind::kForall: {
      const NodeRef body = task_.children[n.first_child];
      return !any_assignment(n, 0, binding, [&] { return !holds(body, binding); });
    }
  }
  return false;
}

bool Evaluator::possible(NodeRef ref, std::uint32_t* binding, bool negated) const {
  const CondNode& n = task_.nodes[ref];
  switch (n.kind) {
    case CondKind::kTrue:
      return !negated;
    case CondKind::kFalse:
      return negated;
    case CondKind::kAtom: {
      if (negated && task_.predicates[n.pred].fluent) return true;  // deletes are relaxed away
      auto a = find_atom(n, binding);
      return (a && truth_.test(*a)) != negated;
    }
    case CondKind::kEquals:
    case CondKind::kGeometric:
      return holds(ref, binding) != negated;
    case CondKind::kNot:
      return possible(task_.children[n.first_child], binding, !negated);
    case CondKind::kAnd:
    case CondKind::kOr: {
      // (and ..) and (not (or ..)) need every part; (or ..) and (not (and ..)) one part.
      const bool every = (n.kind == CondKind::kAnd) != negated;
      for (auto c : task_.children_of(n))
        if (possible(c, binding, negated) != every) return !every;
      return every;
    }
    case CondKind::kExists:
    case CondKind::kForall: {
      const NodeRef body = task_.children[n.first_child];
      const bool some = (n.kind == CondKind::kExists) != negated;
      if (some)
        return any_assignment(n, 0, binding, [&] { return possible(body, binding, negated); });
      return !any_assignment(n, 0, binding, [&] { return !possible(body, binding, negated); });
    }
  }
  return false;
}

}  // namespace mdesc::ground
