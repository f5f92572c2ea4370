#include "mdesc/syntax/sexpr.hpp"

#include <fmt/format.h>

namespace mdesc::syntax {
namespace {

bool is_space(unsigned char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
// Printable ASCII other than the structural characters and ';'.
bool is_atom_char(unsigned char c) {
  return c > ' ' && c < 0x7F && c != '(' && c != ')' && c != ';';
}

}  // namespace

SExprFile read_sexprs(const source::SourceManager& sm, source::FileId file,
                      diag::DiagnosticEngine& diags) {
  SExprFile out;
  out.file = file;
  out.text = sm.text(file);
  const std::string_view t = out.text;
  const auto n = static_cast<std::uint32_t>(t.size());

  // Open lists, innermost last, with the last child seen in each (for sibling links).
  struct Open {
    std::uint32_t node;
    std::uint32_t last_child;
  };
  std::vector<Open> stack;
  out.nodes.reserve(n / 4 + 16);  // about one node per 4-8 bytes of PDDL
  std::uint32_t last_root = SNode::kNone;

  auto append = [&](std::uint32_t idx) {
    if (stack.empty()) {
      out.roots.push_back(idx);
      last_root = idx;
      return;
    }
    Open& top = stack.back();
    SNode& parent = out.nodes[top.node];
    if (top.last_child == SNode::kNone)
      parent.first_child = idx;
    else
      out.nodes[top.last_child].next_sibling = idx;
    top.last_child = idx;
    ++parent.child_count;
  };
  (void)last_root;

  std::uint32_t i = 0;
  // Skip a UTF-8 byte-order mark: editors on Windows write one.
  if (n >= 3 && t.substr(0, 3) == "\xEF\xBB\xBF") i = 3;
  std::size_t bad_runs = 0;
  while (i < n) {
    const auto c = static_cast<unsigned char>(t[i]);
    if (is_space(c)) {
      ++i;
    } else if (c == ';') {
      while (i < n && t[i] != '\n') ++i;
    } else if (c == '(') {
      SNode node;
      node.kind = SNode::Kind::kList;
      node.closed = false;
      node.begin = i;
      node.end = i + 1;
      out.nodes.push_back(node);
      auto idx = static_cast<std::uint32_t>(out.nodes.size() - 1);
      append(idx);
      stack.push_back({idx, SNode::kNone});
      out.max_depth = std::max<std::uint32_t>(out.max_depth, static_cast<std::uint32_t>(stack.size()));
      ++i;
    } else if (c == ')') {
      if (stack.empty()) {
        diags.report(diag::DiagId::UnbalancedClose, {file, i, i + 1},
                     "this ')' has no matching '('")
            .note("remove it, or add the '(' it was meant to close");
      } else {
        SNode& node = out.nodes[stack.back().node];
        node.closed = true;
        node.end = i + 1;
        stack.pop_back();
      }
      ++i;
    } else if (is_atom_char(c)) {
      std::uint32_t b = i;
      while (i < n && is_atom_char(static_cast<unsigned char>(t[i]))) ++i;
      SNode node;
      node.begin = b;
      node.end = i;
      out.nodes.push_back(node);
      append(static_cast<std::uint32_t>(out.nodes.size() - 1));
    } else {
      // A run of bytes that cannot be PDDL (NUL, control characters, non-ASCII outside
      // comments): one diagnostic per run, and at most a few per file so that binary
      // garbage gives a readable answer.
      std::uint32_t b = i;
      while (i < n) {
        auto d = static_cast<unsigned char>(t[i]);
        if (is_space(d) || d == '(' || d == ')' || d == ';' || is_atom_char(d)) break;
        ++i;
      }
      ++bad_runs;
      if (bad_runs <= 3) {
        std::string what = c == 0 ? "a NUL byte" : c < 0x20 || c == 0x7F
                                       ? fmt::format("control character 0x{:02X}", c)
                                       : fmt::format("non-ASCII byte 0x{:02X}", c);
        auto& d = diags.report(diag::DiagId::InvalidCharacter, {file, b, i},
                               fmt::format("{} cannot appear in PDDL outside a comment", what));
        if (c >= 0x80) d.note("names in PDDL are ASCII; non-ASCII text is fine after ';'");
      } else if (bad_runs == 4) {
        diags.report(diag::DiagId::InvalidCharacter, {file, b, i},
                     "more invalid bytes follow; is this a PDDL text file?");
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
    for (auto& o : stack) out.nodes[o.node].end = n;
  }
  // Lay every list's children out contiguously, so the parser can take them as spans.
  out.child_ids.reserve(out.nodes.size());
  for (auto& node : out.nodes) {
    if (node.kind != SNode::Kind::kList) continue;
    node.child_begin = static_cast<std::uint32_t>(out.child_ids.size());
    for (auto c = node.first_child; c != SNode::kNone; c = out.nodes[c].next_sibling)
      out.child_ids.push_back(c);
  }
  return out;
}

}  // namespace mdesc::syntax
