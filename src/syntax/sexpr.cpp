#include "mdesc/syntax/sexpr.hpp"

#include <fmt/format.h>

#include <array>

namespace mdesc::syntax {
namespace {

// What a byte starts: the lexer looks each byte up once instead of testing it several times.
enum class ByteClass : std::uint8_t { kSpace, kComment, kOpen, kClose, kAtom, kInvalid };

constexpr std::array<ByteClass, 256> make_byte_classes() {
  std::array<ByteClass, 256> classes{};
  for (int c = 0; c < 256; ++c) {
    // Printable ASCII other than the structural characters and ';' is part of an atom.
    classes[c] = c > ' ' && c < 0x7F ? ByteClass::kAtom : ByteClass::kInvalid;
  }
  for (unsigned char c : {' ', '\t', '\n', '\r', '\f', '\v'}) classes[c] = ByteClass::kSpace;
  classes[';'] = ByteClass::kComment;
  classes['('] = ByteClass::kOpen;
  classes[')'] = ByteClass::kClose;
  return classes;
}
constexpr std::array<ByteClass, 256> kByteClass = make_byte_classes();

ByteClass class_of(char c) { return kByteClass[static_cast<unsigned char>(c)]; }

}  // namespace

SExprFile read_sexprs(const source::SourceManager& sm, source::FileId file,
                      diag::DiagnosticEngine& diags, ElementSink* sink) {
  SExprFile out;
  out.file = file;
  out.text = sm.text(file);
  const std::string_view t = out.text;
  const auto n = static_cast<std::uint32_t>(t.size());

  // Open lists, innermost last. Every element read goes on `pending` (a top-level one on
  // `roots`); when its list closes, the list's run of `pending` moves to `child_ids`, so
  // each list's children end up contiguous without links between siblings.
  struct Open {
    std::uint32_t node;
    std::uint32_t pending_begin;
    std::uint32_t child_ids_begin;  ///< child_ids.size() when the list opened
    std::uint32_t elements = 0;     ///< a streamed root: elements handed to the sink so far
  };
  std::vector<Open> stack;
  std::vector<std::uint32_t> pending;
  pending.reserve(256);
  // About one node per 4-8 bytes of PDDL. Pages of the reserve that are not used are never
  // touched, so streamed (the arrays then hold one section) it costs only address space,
  // and a large section is read without growing the arrays by copies.
  out.nodes.reserve(n / 4 + 16);
  out.child_ids.reserve(n / 4 + 16);

  // A streamed element (a child of a root) goes to the sink instead of `pending`.
  auto streamed = [&] { return sink != nullptr && stack.size() == 1; };
  auto append = [&](std::uint32_t idx) {
    if (stack.empty())
      out.roots.push_back(idx);
    else if (!streamed())
      pending.push_back(idx);
  };
  // Element `idx`, which began when child_ids had `child_ids_begin` entries, is complete.
  auto completed = [&](std::uint32_t idx, std::uint32_t child_ids_begin) {
    if (!streamed()) return;
    sink->element(out, idx, static_cast<std::uint32_t>(out.roots.size() - 1), stack.back().elements++);
    // Its subtree is the last nodes and child ids read: forget them.
    out.nodes.resize(idx);
    out.child_ids.resize(child_ids_begin);
  };
  auto close = [&](std::uint32_t end) {
    const Open top = stack.back();
    stack.pop_back();
    SNode& node = out.nodes[top.node];
    node.end = end;
    node.child_begin = static_cast<std::uint32_t>(out.child_ids.size());
    node.child_count = static_cast<std::uint32_t>(pending.size() - top.pending_begin);
    out.child_ids.insert(out.child_ids.end(), pending.begin() + top.pending_begin, pending.end());
    pending.resize(top.pending_begin);
    completed(top.node, top.child_ids_begin);
  };

  std::uint32_t i = 0;
  // Skip a UTF-8 byte-order mark: editors on Windows write one.
  if (n >= 3 && t.substr(0, 3) == "\xEF\xBB\xBF") i = 3;
  std::size_t bad_runs = 0;
  while (i < n) {
    const auto c = static_cast<unsigned char>(t[i]);
    switch (kByteClass[c]) {
      case ByteClass::kSpace:
        // Indentation comes in runs: skip them here rather than once around the switch per byte.
        do ++i;
        while (i < n && class_of(t[i]) == ByteClass::kSpace);
        break;
      case ByteClass::kComment: {
        const std::size_t eol = t.find('\n', i);
        i = eol == std::string_view::npos ? n : static_cast<std::uint32_t>(eol);
        break;
      }
      case ByteClass::kOpen: {
        SNode node;
        node.kind = SNode::Kind::kList;
        node.closed = false;
        node.begin = i;
        node.end = i + 1;
        const auto idx = static_cast<std::uint32_t>(out.nodes.size());
        out.nodes.push_back(node);
        append(idx);
        stack.push_back({idx, static_cast<std::uint32_t>(pending.size()),
                         static_cast<std::uint32_t>(out.child_ids.size())});
        out.max_depth = std::max<std::uint32_t>(out.max_depth, static_cast<std::uint32_t>(stack.size()));
        ++i;
        break;
      }
      case ByteClass::kClose:
        if (stack.empty()) {
          diags.report(diag::DiagId::UnbalancedClose, {file, i, i + 1},
                       "this ')' has no matching '('")
              .note("remove it, or add the '(' it was meant to close");
        } else {
          out.nodes[stack.back().node].closed = true;
          close(i + 1);
        }
        ++i;
        break;
      case ByteClass::kAtom:
      case ByteClass::kInvalid: {
        // A word: atom bytes, and bytes that cannot be PDDL (NUL, control characters,
        // non-ASCII outside comments) where they stand. Each run of invalid bytes gets one
        // diagnostic, at most a few per file so that binary garbage gives a readable answer;
        // a word that also has atom bytes stays one atom, marked tainted, so that `fr\0ee`
        // is one mistake and not two names besides.
        SNode node;
        node.begin = i;
        bool has_atom_bytes = false;
        while (i < n) {
          const ByteClass k = class_of(t[i]);
          if (k == ByteClass::kAtom) {
            has_atom_bytes = true;
            ++i;
            continue;
          }
          if (k != ByteClass::kInvalid) break;
          const std::uint32_t b = i;
          const auto first = static_cast<unsigned char>(t[i]);
          while (i < n && class_of(t[i]) == ByteClass::kInvalid) ++i;
          node.tainted = true;
          ++bad_runs;
          if (bad_runs <= 3) {
            std::string what = first == 0 ? "a NUL byte"
                               : first < 0x20 || first == 0x7F
                                   ? fmt::format("control character 0x{:02X}", first)
                                   : fmt::format("non-ASCII byte 0x{:02X}", first);
            auto& d = diags.report(diag::DiagId::InvalidCharacter, {file, b, i},
                                   fmt::format("{} cannot appear in PDDL outside a comment", what));
            if (first >= 0x80) d.note("names in PDDL are ASCII; non-ASCII text is fine after ';'");
          } else if (bad_runs == 4) {
            diags.report(diag::DiagId::InvalidCharacter, {file, b, i},
                         "more invalid bytes follow; is this a PDDL text file?");
          }
        }
        if (!has_atom_bytes) {
          // Only invalid bytes: reported, nothing to read; the list they stand in is marked,
          // so that `(\xFF)` is not also taken for an empty formula.
          if (!stack.empty()) out.nodes[stack.back().node].tainted = true;
          break;
        }
        node.end = i;
        const auto idx = static_cast<std::uint32_t>(out.nodes.size());
        out.nodes.push_back(node);
        append(idx);
        completed(idx, static_cast<std::uint32_t>(out.child_ids.size()));
        break;
      }
    }
  }
  if (!stack.empty()) {
    // The innermost unclosed list is the best guess at where the ')' is missing; the
    // outer ones are unclosed only because of it.
    const SNode& inner = out.nodes[stack.back().node];
    auto& d = diags.report(diag::DiagId::UnbalancedOpen, {file, inner.begin, inner.begin + 1},
                           "this '(' is never closed");
    d.label({file, n, n}, "input ends here");
    if (stack.size() > 1)
      d.note(fmt::format("{} lists are open when the input ends; add the missing ')'",
                         stack.size()));
    while (!stack.empty()) close(n);
  }
  return out;
}

}  // namespace mdesc::syntax
