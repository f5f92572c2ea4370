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
  bool closed = true;    ///< list: its ')' was found
  bool tainted = false;  ///< holds bytes already reported as invalid (a list: directly)
  /// A section read again after a missing or extra ')' was reported in it (SExprFile::recovery).
  bool recovered = false;
  std::uint32_t begin = 0;  ///< byte range in the file
  std::uint32_t end = 0;
  std::uint32_t child_count = 0;
  std::uint32_t child_begin = 0;  ///< list: its children are child_ids[child_begin, +child_count)
};

/// The last missing or extra ')' the reader reported and read past as if it were fixed.
struct Recovery {
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;
  std::uint32_t diagnostic = kNone;  ///< its index in the engine's diagnostics()
  bool has_fixit = false;            ///< the layout placed it for certain (a fix-it is attached)
  std::uint32_t begin = 0, end = 0;  ///< the bytes read again: every element starting there
};

/// The forms of one file.
struct SExprFile {
  source::FileId file = source::kNoFile;
  std::string_view text;                 ///< the whole file
  std::vector<SNode> nodes;              ///< arena
  std::vector<std::uint32_t> roots;      ///< top-level forms in order
  std::vector<std::uint32_t> child_ids;  ///< every list's children, contiguous per list
  std::uint32_t max_depth = 0;
  /// Set before the elements read again are handed to the ElementSink, so that the parser
  /// can settle what follows from it.
  Recovery recovery;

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
/// With a `sink`, one missing or extra ')' is recovered from by the layout: a line that starts
/// with `(:action`, another section or `:parameters`, `:precondition`, `:effect`, `:motion`,
/// and the indentation of the lines, say where a list was meant to end. The one ')' is
/// reported where it is missing or where the extra one stands (with a fix-it when every line
/// of the section then agrees with its indentation), and the section is read again as if it
/// were fixed, so that what follows is read as written (docs/lint.md).
///
/// With a `sink`, the elements of top-level forms are handed to it one by one and not kept:
/// memory then holds one section's tree rather than the whole file's (a 3 MB domain is
/// about 600k nodes). The returned roots keep their ranges and `closed`, with no children.
SExprFile read_sexprs(const source::SourceManager& sm, source::FileId file,
                      diag::DiagnosticEngine& diags, ElementSink* sink = nullptr);

}  // namespace mdesc::syntax
