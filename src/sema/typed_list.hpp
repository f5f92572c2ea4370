#pragma once
// Shared by the table builder and the checker: resolving typed lists (`?a ?b - t`) with the
// diagnostics every such list can earn (unknown type, duplicate name).

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/sema/domain_model.hpp"
#include "suggest.hpp"

namespace mdesc::sema {

/// What a typed list declares, for messages: e.g. {"parameter", "action 'pick'"}, or
/// {"parameter", "predicate", "on"} for "predicate 'on'" formatted only when a message needs it.
struct ListContext {
  ListContext(std::string_view what_declared, std::string_view owned_by, std::string_view name = {})
      : what(what_declared), owner(owned_by), owner_name(name) {}
  std::string_view what;        ///< "parameter", "constant", "object", "variable"
  std::string_view owner;       ///< "action 'pick'", "predicate", "" (the domain)
  std::string_view owner_name;  ///< when set, the owner reads "OWNER 'OWNER_NAME'"
  std::string owner_text() const;
};

/// Resolves every entry's types. With `diags` (and `suggest`): an unknown type is reported once
/// per written occurrence (in `a b - t` the one `t` serves both names), a repeated name as
/// `duplicate_id` with a note at the first one.
std::vector<TypeSet> resolve_typed_list(const DomainModel& tables,
                                        std::span<const syntax::TypedName> list,
                                        diag::DiagnosticEngine* diags, Suggester* suggest,
                                        diag::DiagId duplicate_id, const ListContext& context);
/// The same, appending to `out` (one vector for many lists).
void resolve_typed_list_into(std::vector<TypeSet>& out, const DomainModel& tables,
                             std::span<const syntax::TypedName> list, diag::DiagnosticEngine* diags,
                             Suggester* suggest, diag::DiagId duplicate_id,
                             const ListContext& context);

/// Reports `name` as an unknown type (with did-you-mean over the domain's types).
void report_unknown_type(const DomainModel& tables, const syntax::Name& name,
                         diag::DiagnosticEngine& diags, Suggester& suggest);

/// "?o ?s ?m" (as written), or "none" for an empty list.
std::string list_names(std::span<const syntax::TypedName> list);

}  // namespace mdesc::sema
