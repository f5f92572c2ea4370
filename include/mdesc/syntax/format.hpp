#pragma once
// The canonical layout of a PDDL domain or problem (`mdesc fmt`): one section per line group,
// actions as in domains/kitchen.pddl, comments kept where they stand. Only whitespace
// changes: the tokens, and so the meaning, are exactly those of the input.

#include <string>
#include <string_view>
#include <vector>

namespace mdesc::syntax {

/// What the canonical layout of a file keeps and what it may change.
struct FormatOptions {
  /// Lines longer than this are broken, if they can be (a long name is never split).
  std::size_t width = 100;
};

/// The canonical layout of `text`, which must read without unbalanced parentheses (the
/// caller lints it first: formatting never guesses at structure). Idempotent:
/// format_pddl(format_pddl(x)) == format_pddl(x).
std::string format_pddl(std::string_view text, const FormatOptions& options = {});

/// The tokens of `text` in order: atoms, "(" and ")"; with `comments`, each comment too
/// (from ';' to the end of its line, trailing spaces dropped). Two files with the same
/// tokens have the same meaning; the test of format_pddl compares them.
std::vector<std::string_view> pddl_tokens(std::string_view text, bool comments = false);

}  // namespace mdesc::syntax
