#pragma once
// Which actions of a domain a world can never make applicable: lint's MD0620.

#include <cstdint>

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/syntax/ast.hpp"
#include "mdesc/world/symbols.hpp"
#include "mdesc/world/world.hpp"

namespace mdesc::ground {

/// The work `check_applicability` may spend (limits.hpp's steps): a kitchen-sized world takes
/// a few thousand; a world with many objects and an action with many parameters may not be
/// worth linting for this.
inline constexpr std::uint64_t kApplicabilityBudget = 2'000'000;

/// Reports MD0620 (a warning) at the name of each action of `domain` that no combination of
/// the world's objects can ever make applicable, even with deletes ignored (relaxed
/// reachability from the world's facts; `reachable` gates count as open, since objects move).
/// Reports nothing when the domain and world cannot be compiled for grounding (numeric
/// fluents, durative actions: what `mdesc ground` refuses is its business) or when the check
/// would take more than `budget` steps of work. Returns the number of actions reported.
std::size_t check_applicability(const syntax::Domain& domain, const world::World& world,
                                diag::DiagnosticEngine& engine,
                                std::uint64_t budget = kApplicabilityBudget);
/// The same against the symbols of the model the domain's check resolved, which is then not
/// built again (lint's one model of the domain).
std::size_t check_applicability(const world::DomainSymbols& symbols, const world::World& world,
                                diag::DiagnosticEngine& engine,
                                std::uint64_t budget = kApplicabilityBudget);

}  // namespace mdesc::ground
