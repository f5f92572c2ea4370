#pragma once
// Applying fix-its to a buffer (what `mdesc lint --fix` writes back). Fix-its are only
// attached when certainly right, so they are applied without asking; this module only has
// to keep them from stepping on each other.

#include <span>
#include <string>
#include <vector>

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/source/source.hpp"

namespace mdesc::diag {

/// One edit that was made, in terms of the original buffer.
struct AppliedFix {
  DiagId id{};                ///< the diagnostic that proposed it
  source::SourceRange range;  ///< replaced bytes of the original text
  std::string removed;        ///< the original text of `range`
  std::string inserted;       ///< what replaced it
};

/// A diagnostic's fix-its that were left out, and why.
struct SkippedFix {
  DiagId id{};
  source::SourceRange range;  ///< the first fix-it of that diagnostic in this file
  std::string reason;         ///< e.g. "overlaps another fix-it"
};

struct FixResult {
  std::string text;                 ///< the buffer with every accepted edit applied
  std::vector<AppliedFix> applied;  ///< sorted by offset
  std::vector<SkippedFix> skipped;  ///< in diagnostic order
  bool changed() const { return !applied.empty(); }
};

/// Applies the fix-its of `diagnostics` that fall in `file`. A diagnostic's fix-its are
/// taken all or none: if one of them overlaps an edit already accepted (from an earlier
/// diagnostic) or lies outside the file, the diagnostic's fix-its are skipped. An edit
/// identical to one already accepted (same range, same text) is applied once. Ranges that
/// merely touch do not overlap; two insertions at the same offset do.
FixResult apply_fixits(const source::SourceManager& sm, source::FileId file,
                       std::span<const Diagnostic> diagnostics);

/// "3:17: replaced 'not(p)' with '(not (p))'", for reporting what --fix did.
std::string describe_fix(const source::SourceManager& sm, const AppliedFix& fix);

}  // namespace mdesc::diag
