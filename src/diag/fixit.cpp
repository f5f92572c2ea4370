#include "mdesc/diag/fixit.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "render_util.hpp"

namespace mdesc::diag {
namespace {

struct Edit {
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
  std::string replacement;
  DiagId id{};
};

bool same(const Edit& a, const Edit& b) {
  return a.begin == b.begin && a.end == b.end && a.replacement == b.replacement;
}

/// Whether applying both edits would be ambiguous. Edits that only touch are fine; two
/// insertions at one offset are not (their order would be a guess), nor is an insertion
/// strictly inside a replaced range.
bool overlaps(const Edit& a, const Edit& b) {
  const bool a_insert = a.begin == a.end, b_insert = b.begin == b.end;
  if (a_insert && b_insert) return a.begin == b.begin;
  if (a_insert) return b.begin < a.begin && a.begin < b.end;
  if (b_insert) return a.begin < b.begin && b.begin < a.end;
  return a.begin < b.end && b.begin < a.end;
}

}  // namespace

FixResult apply_fixits(const source::SourceManager& sm, source::FileId file,
                       std::span<const Diagnostic> diagnostics) {
  const std::string_view text = sm.text(file);
  const auto size = static_cast<std::uint32_t>(text.size());
  std::vector<Edit> accepted;
  FixResult result;
  for (const Diagnostic& d : diagnostics) {
    std::vector<Edit> mine;
    std::string reason;
    source::SourceRange first;
    for (const FixIt& f : d.fixits) {
      if (f.range.file != file) continue;
      if (!first.valid()) first = f.range;
      Edit e{f.range.begin, f.range.end, f.replacement, d.id};
      if (e.begin > e.end || e.end > size) {
        reason = "its range lies outside the file";
        break;
      }
      // Identical to an accepted edit (two diagnostics proposing the same insertion, say):
      // already done.
      if (std::any_of(accepted.begin(), accepted.end(),
                      [&](const Edit& x) { return same(x, e); }) ||
          std::any_of(mine.begin(), mine.end(), [&](const Edit& x) { return same(x, e); }))
        continue;
      auto clash = [&](const Edit& x) { return overlaps(x, e); };
      if (std::any_of(accepted.begin(), accepted.end(), clash)) {
        reason = "it overlaps a fix-it of an earlier diagnostic";
        break;
      }
      if (std::any_of(mine.begin(), mine.end(), clash)) {
        reason = "its fix-its overlap each other";
        break;
      }
      mine.push_back(std::move(e));
    }
    if (!reason.empty()) {
      result.skipped.push_back({d.id, first, std::move(reason)});
      continue;
    }
    for (Edit& e : mine) accepted.push_back(std::move(e));
  }
  // Insertions sort before a replacement starting at the same offset; overlaps were refused,
  // so this order is the only one.
  std::stable_sort(accepted.begin(), accepted.end(), [](const Edit& a, const Edit& b) {
    return a.begin != b.begin ? a.begin < b.begin : a.end < b.end;
  });
  std::uint32_t at = 0;
  for (const Edit& e : accepted) {
    result.text.append(text.substr(at, e.begin - at));
    result.text += e.replacement;
    result.applied.push_back({e.id,
                              {file, e.begin, e.end},
                              std::string(text.substr(e.begin, e.end - e.begin)),
                              e.replacement});
    at = e.end;
  }
  result.text.append(text.substr(at));
  return result;
}

std::string describe_fix(const source::SourceManager& sm, const AppliedFix& fix) {
  detail::Position p = detail::position(sm, fix.range.file, fix.range.begin);
  return fmt::format("{}:{}:{}: {} [{}]", detail::printable(sm.name(fix.range.file)), p.line,
                     p.column, detail::edit_words(fix.removed, fix.inserted, true),
                     code_string(fix.id));
}

}  // namespace mdesc::diag
