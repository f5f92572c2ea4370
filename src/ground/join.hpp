#pragma once
// Binding variables by joining literals with an index of atoms. At each step the unmatched
// literal with the fewest candidate atoms (given the variables bound so far) is matched next,
// so that facts constrain the search; variables that no literal binds are enumerated over
// their type's objects only at the end. Filters (conditions the join cannot use: negations,
// equalities, quantifiers, geometric gates) run as soon as all their variables are bound.

#include <bit>
#include <cstdint>
#include <span>
#include <vector>

#include "mdesc/ground/task.hpp"
#include "tables.hpp"

namespace mdesc::ground {

struct JoinLiteral {
  PredId pred = 0;
  std::vector<Term> terms;
};

struct JoinFilter {
  std::uint64_t needs = 0;  ///< variable slots that must be bound
  std::uint32_t id = 0;     ///< the caller's filter number
};

/// What to join: literals over variable slots [0, slot_count), the slots that every emitted
/// binding binds (`required`), their domains, and the filters.
struct JoinPlan {
  std::vector<JoinLiteral> literals;
  std::vector<JoinFilter> filters;
  std::uint32_t slot_count = 0;
  std::uint64_t required = 0;
  std::vector<const ObjectDomain*> domains;  ///< per slot
};

/// Free variable slots of a condition node (those its quantifiers do not bind).
std::uint64_t free_slots(const Task& task, NodeRef node);
std::uint64_t term_slots(std::span<const Term> terms);

/// Runs one join. `filter(id, binding) -> bool` and `emit(binding)` are called with the
/// binding array (slot -> object). `trigger`, when >= 0, is a literal already matched to
/// `trigger_atom` (semi-naive evaluation: only bindings that use the new atom).
template <class Filter, class Emit>
class Join {
 public:
  Join(const JoinPlan& plan, const FactIndex& index, const TupleTable& atoms, Filter& filter,
       Emit& emit)
      : plan_(plan), index_(index), atoms_(atoms), filter_(filter), emit_(emit) {}

  /// Runs with `binding` (size >= slot_count) as scratch space.
  void run(std::uint32_t* binding) {
    binding_ = binding;
    step(0, 0, 0);
  }

  /// Runs the bindings that match literal `trigger` to atom `atom`.
  void run_triggered(std::uint32_t* binding, std::uint32_t trigger, AtomId atom) {
    binding_ = binding;
    std::uint64_t bound = 0;
    if (!unify(plan_.literals[trigger], atom, 0, bound)) return;
    step(std::uint64_t{1} << trigger, bound, 0);
  }

 private:
  bool unify(const JoinLiteral& lit, AtomId atom, std::uint64_t bound, std::uint64_t& out) {
    const auto args = atoms_.values(atom);
    std::uint64_t now = bound;
    for (std::size_t k = 0; k < lit.terms.size(); ++k) {
      const Term& t = lit.terms[k];
      if (!t.is_var) {
        if (args[k] != t.value) return false;
        continue;
      }
      const std::uint64_t bit = std::uint64_t{1} << t.value;
      if (now & bit) {
        if (binding_[t.value] != args[k]) return false;
        continue;
      }
      if (!plan_.domains[t.value]->member[args[k]]) return false;  // wrong type
      binding_[t.value] = args[k];
      now |= bit;
    }
    out = now;
    return true;
  }

  std::span<const AtomId> candidates(const JoinLiteral& lit, std::uint64_t bound) const {
    std::span<const AtomId> best = index_.all(lit.pred);
    if (!index_.indexed(lit.pred)) return best;
    for (std::uint32_t k = 0; k < lit.terms.size(); ++k) {
      const Term& t = lit.terms[k];
      std::uint32_t object;
      if (!t.is_var)
        object = t.value;
      else if (bound & (std::uint64_t{1} << t.value))
        object = binding_[t.value];
      else
        continue;
      auto list = index_.with(lit.pred, k, object);
      if (list.size() < best.size()) best = list;
      if (best.empty()) break;
    }
    return best;
  }

  void step(std::uint64_t matched, std::uint64_t bound, std::uint64_t filtered) {
    for (std::uint32_t f = 0; f < plan_.filters.size(); ++f) {
      const std::uint64_t bit = std::uint64_t{1} << f;
      if ((filtered & bit) || (plan_.filters[f].needs & ~bound)) continue;
      if (!filter_(plan_.filters[f].id, binding_)) return;
      filtered |= bit;
    }
    const std::size_t n = plan_.literals.size();
    // Not every literal matched yet (n <= 63). A mask compare, not std::popcount: the release
    // build targets baseline x86-64, where popcount is a library call.
    if (matched != (std::uint64_t{1} << n) - 1) {
      // The unmatched literal with the fewest candidates.
      std::size_t pick = n;
      std::span<const AtomId> pick_list;
      for (std::size_t l = 0; l < n; ++l) {
        if (matched & (std::uint64_t{1} << l)) continue;
        auto list = candidates(plan_.literals[l], bound);
        if (pick == n || list.size() < pick_list.size()) {
          pick = l;
          pick_list = list;
          if (list.empty()) return;
        }
      }
      const JoinLiteral& lit = plan_.literals[pick];
      for (AtomId atom : pick_list) {
        std::uint64_t now;
        if (unify(lit, atom, bound, now)) step(matched | (std::uint64_t{1} << pick), now, filtered);
      }
      return;
    }
    const std::uint64_t open = plan_.required & ~bound;
    if (open == 0) {
      emit_(binding_);
      return;
    }
    const auto slot = static_cast<std::uint32_t>(std::countr_zero(open));
    for (ObjectId o : plan_.domains[slot]->objects) {
      binding_[slot] = o;
      step(matched, bound | (std::uint64_t{1} << slot), filtered);
    }
  }

  const JoinPlan& plan_;
  const FactIndex& index_;
  const TupleTable& atoms_;
  Filter& filter_;
  Emit& emit_;
  std::uint32_t* binding_ = nullptr;
};

}  // namespace mdesc::ground
