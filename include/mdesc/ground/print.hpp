#pragma once
// How `mdesc ground` shows a list of grounded actions: text (one "(pick cup1 table1 jaco)" a
// line), JSON, NDJSON or CSV, or only their number. Written into a stream the caller passes.
//
// Example:
// ```
// ground::PrintOptions p;
// p.format = ground::PrintFormat::kJson;
// ground::print_actions(task, ground::Grounder(task).reachable(), p, std::cout);
// ```

#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>

#include "mdesc/diag/expected.hpp"
#include "mdesc/ground/grounder.hpp"
#include "mdesc/ground/task.hpp"

namespace mdesc::ground {

enum class PrintFormat { kText, kJson, kNdjson, kCsv };

struct PrintOptions {
  PrintFormat format = PrintFormat::kText;
  bool count = false;      ///< only the number of actions
  bool reachable = false;  ///< the list is the reachable set (JSON says "mode": "reachable")
  /// Text: the action names in bold (terminal escapes), each name passed through this filter
  /// first, since the stream is then written unfiltered. Unset: plain text.
  std::function<std::string(std::string_view)> bold_escaping;
};

void print_actions(const Task& task, const GroundActionList& list, const PrintOptions& options,
                   std::ostream& out);

/// The actions of `list` whose schema is `schema`, in their order.
GroundActionList only_schema(const GroundActionList& list, SchemaId schema);

/// The schema called `name` (ground --schema), or an MD0900 BadOptionValue failure saying that
/// the domain has no such action (and the closest name when one is near).
diag::Expected<SchemaId> find_schema_or_explain(const Task& task, std::string_view name);

}  // namespace mdesc::ground
