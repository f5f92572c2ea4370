#pragma once
// The -W flags of `mdesc lint` (no-X, error=X, error), turned into DiagOptions. X is a group,
// a name in either spelling, a code, or "all"; a name that matches nothing is an error with
// the closest name suggested.
//
// Example:
// ```
// diag::DiagOptions o;
// std::ostringstream messages;
// if (!diag::apply_warning_flags({"no-hygiene", "error=unused"}, o, messages))
// fail(messages.str());
// ```

#include <iosfwd>
#include <string>
#include <vector>

#include "mdesc/diag/diagnostic.hpp"

namespace mdesc::diag {

/// Everything -W may name: groups, codes, names (both spellings) and "all".
std::vector<std::string> warning_names();

/// Adds `flags` to `options`. Usage errors ("mdesc: error: ...") and notes on flags that do
/// nothing ("mdesc: warning: ..."), one a line, go to `messages`; false after an error (the
/// other flags are still applied).
bool apply_warning_flags(const std::vector<std::string>& flags, DiagOptions& options,
                         std::ostream& messages);

}  // namespace mdesc::diag
