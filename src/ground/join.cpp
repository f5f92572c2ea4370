#include "join.hpp"

#include "plan.hpp"

namespace mdesc::ground {

std::uint64_t term_slots(std::span<const Term> terms) {
  std::uint64_t mask = 0;
  for (const Term& t : terms)
    if (t.is_var) mask |= std::uint64_t{1} << t.value;
  return mask;
}

std::uint64_t free_slots(const Task& task, NodeRef ref) {
  const CondNode& n = task.nodes[ref];
  std::uint64_t mask = term_slots(task.terms_of(n));
  for (auto c : task.children_of(n)) mask |= free_slots(task, c);
  for (auto slot : task.vars_of(n)) mask &= ~(std::uint64_t{1} << slot);
  return mask;
}

std::vector<const ObjectDomain*> slot_domains(const Task& task, const std::vector<Variable>& vars) {
  std::vector<const ObjectDomain*> out;
  for (const auto& v : vars) out.push_back(&task.domains[v.domain]);
  return out;
}

void add_conjuncts(const Task& task, NodeRef ref, std::vector<NodeRef>& out) {
  if (ref == kNoNode) return;
  const CondNode& n = task.nodes[ref];
  if (n.kind == CondKind::kAnd) {
    for (auto c : task.children_of(n)) add_conjuncts(task, c, out);
    return;
  }
  if (n.kind == CondKind::kTrue) return;
  out.push_back(ref);
}

ExactPlan plan_exact(const Task& task, const std::vector<Variable>& vars, std::uint64_t required,
                     NodeRef condition) {
  ExactPlan p;
  p.join.slot_count = static_cast<std::uint32_t>(vars.size());
  p.join.required = required;
  p.join.domains = slot_domains(task, vars);
  std::vector<NodeRef> conjuncts;
  add_conjuncts(task, condition, conjuncts);
  std::vector<NodeRef> rest;
  for (NodeRef c : conjuncts) {
    const CondNode& n = task.nodes[c];
    if (n.kind == CondKind::kAtom && p.join.literals.size() < 63) {
      auto terms = task.terms_of(n);
      p.join.literals.push_back({n.pred, {terms.begin(), terms.end()}});
    } else {
      rest.push_back(c);
    }
  }
  // Filters beyond the 64 a join tracks are checked together at the end.
  for (std::size_t i = 0; i < rest.size(); ++i) {
    if (i < 63 || rest.size() <= 64) {
      p.join.filters.push_back({free_slots(task, rest[i]), static_cast<std::uint32_t>(i)});
      p.filters.push_back({rest[i]});
    } else {
      p.join.filters.back().needs |= free_slots(task, rest[i]);
      p.filters.back().push_back(rest[i]);
    }
  }
  return p;
}

}  // namespace mdesc::ground
