#pragma once
// A line diff for test failure messages: what was expected, what came out.

#include <string>
#include <string_view>

namespace mdesc::testing {

/// Unified-style diff (`-expected`, `+actual`, three lines of context, `@@ line @@` hunks).
/// Empty when the texts are equal. Differences a reader cannot see (a missing final newline,
/// trailing spaces, carriage returns) are spelled out.
std::string line_diff(std::string_view expected, std::string_view actual);

}  // namespace mdesc::testing
