#pragma once
// Tokens and s-expressions with exact byte ranges. The reader is iterative (explicit stack)
// and stores nodes in a flat arena, so neither reading nor destroying a 200k-deep input
// recurses.

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/source/source.hpp"

namespace mdesc::syntax {

/// One node: a list or an atom (symbol, ?variable, :keyword or number: all kept as text).
/// Kept small (20 bytes): a 3 MB domain has about half a million of them.
struct SNode {
  enum class Kind : std::uint8_t { kList, kAtom };
  Kind kind = Kind::kAtom;
  bool closed = true;            ///< list: its ')' was found
  bool tainted = false;          ///< holds bytes already reported as invalid (a list: directly)
  std::uint32_t begin = 0;       ///< byte range in the file
  std::uint32_t end = 0;
  std::uint32_t child_count = 0;
  std::uint32_t child_begin = 0;  ///< list: its children are child_ids[child_begin, +child_count)
};

/// The forms of one file.
struct SExprFile {
  source::FileId file = source::kNoFile;
  std::string_view text;              ///< the whole file
  std::vector<SNode> nodes;           ///< arena
  std::vector<std::uint32_t> roots;   ///< top-level forms in order
  std::vector<std::uint32_t> child_ids;  ///< every list's children, contiguous per list
  std::uint32_t max_depth = 0;

  const SNode& node(std::uint32_t i) const { return nodes[i]; }
  std::string_view text_of(const SNode& n) const { return text.substr(n.begin, n.end - n.begin); }
  source::SourceRange range_of(const SNode& n) const { return {file, n.begin, n.end}; }
  /// Children of a list as indices (a view: no allocation).
  std::span<const std::uint32_t> children(const SNode& n) const {
    if (n.child_count == 0) return {};
    return {child_ids.data() + n.child_begin, n.child_count};
  }
};

/// Receives, in file order, each element of a top-level form (the sections of a
/// (define ...)) as soon as the element is complete.
class ElementSink {
 public:
  virtual ~ElementSink() = default;
  /// `node` and its subtree are complete in `sx`; `root` counts the top-level forms from 0,
  /// `position` the elements of that form. The subtree is forgotten after the call.
  virtual void element(const SExprFile& sx, std::uint32_t node, std::uint32_t root,
                       std::uint32_t position) = 0;
};

/// Reads every top-level form of a file, reporting unbalanced parentheses and bytes that
/// cannot be part of PDDL. Comments (`;` to end of line) are skipped.
///
/// With a `sink`, the elements of top-level forms are handed to it one by one and not kept:
/// memory then holds one section's tree rather than the whole file's (a 3 MB domain is
/// about 600k nodes). The returned roots keep their ranges and `closed`, with no children.
SExprFile read_sexprs(const source::SourceManager& sm, source::FileId file,
                      diag::DiagnosticEngine& diags, ElementSink* sink = nullptr);

}  // namespace mdesc::syntax
