#include "mdesc/syntax/sexpr.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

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

constexpr std::uint32_t kNowhere = std::numeric_limits<std::uint32_t>::max();

// ---- layout ----------------------------------------------------------------
// How the recovery from one missing or extra ')' reads the layout (docs/lint.md, "Recovery
// from unbalanced parentheses"). Only a file whose parentheses went wrong is looked at this
// way: a balanced file is read exactly as written, whatever its indentation.

/// What a token that begins a line says about the lists open before it.
enum class LineKind : std::uint8_t {
  kSection,    ///< `(:action`, `(:predicates`, `(:init`, ...: directly inside (define ...)
  kActionKey,  ///< `:parameters`, `:precondition`, `:effect`, `:motion`: directly in an action
  kPlain,      ///< anything else: inside whatever list its column is inside
  kEnd,        ///< the end of the input: nothing is open
};

bool iequal(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if ((a[k] | 0x20) != (b[k] | 0x20)) return false;
  return true;
}

/// The atom that starts at `i` (up to the next space, parenthesis or comment).
std::string_view atom_at(std::string_view t, std::uint32_t i) {
  std::uint32_t e = i;
  while (e < t.size() && class_of(t[e]) == ByteClass::kAtom) ++e;
  return t.substr(i, e - i);
}

constexpr std::array kSectionWords = std::to_array<std::string_view>(
    {":requirements", ":types", ":constants", ":predicates", ":functions", ":attributes",
     ":derived", ":action", ":durative-action", ":constraints", ":axiom", ":domain", ":objects",
     ":init", ":goal", ":metric"});
constexpr std::array kActionWords =
    std::to_array<std::string_view>({":parameters", ":precondition", ":effect", ":motion"});

template <std::size_t N>
bool one_of(const std::array<std::string_view, N>& words, std::string_view w) {
  for (std::string_view k : words)
    if (iequal(k, w)) return true;
  return false;
}

LineKind line_kind(std::string_view t, std::uint32_t i) {
  if (i >= t.size()) return LineKind::kEnd;
  if (t[i] == '(' && i + 1 < t.size() && t[i + 1] == ':' &&
      one_of(kSectionWords, atom_at(t, i + 1)))
    return LineKind::kSection;
  if (t[i] == ':' && one_of(kActionWords, atom_at(t, i))) return LineKind::kActionKey;
  return LineKind::kPlain;
}

/// Column (bytes from the line's start) of `i`.
std::uint32_t column_of(std::string_view t, std::uint32_t i) {
  const std::size_t nl = i == 0 ? std::string_view::npos : t.rfind('\n', i - 1);
  return nl == std::string_view::npos ? i : static_cast<std::uint32_t>(i - nl - 1);
}
std::uint32_t line_of(std::string_view t, std::uint32_t i) {
  std::uint32_t line = 0;
  for (std::uint32_t k = 0; k < i && k < t.size(); ++k) line += t[k] == '\n';
  return line;
}
/// Whether only spaces stand between the start of its line and `i`.
bool begins_line(std::string_view t, std::uint32_t i) {
  for (std::uint32_t k = i; k > 0; --k) {
    const char c = t[k - 1];
    if (c == '\n') return true;
    if (c != ' ' && c != '\t' && c != '\r' && c != '\f' && c != '\v') return false;
  }
  return true;
}

/// Layout-guided recoveries per file at the most (a file has one or two mistakes of this kind
/// when it was written by hand; many are another kind of file, or garbage).
constexpr std::size_t kMaxRecoveries = 16;

/// One correction: a ')' inserted at `at` or the ')' at `at` ignored.
struct Correction {
  enum class Kind : std::uint8_t { kInsert, kSkip } kind = Kind::kInsert;
  std::uint32_t at = kNowhere;
  std::uint32_t list =
      kNowhere;  ///< the '(' the inserted ')' closes, or the skipped one would have
  std::uint32_t evidence = kNowhere;  ///< the line-first token that shows it, or the input's end
  bool layout_agrees = false;         ///< with it, every line of the span is where its column says
};

/// A list open during the scan of a span.
struct ScanOpen {
  std::uint32_t pos;
  std::uint32_t col;
  std::uint32_t line_start;  ///< offset of its line's start, to tell "opened on an earlier line"
};

/// Reads the span [from, to] (`to` is the line-first token that showed the mistake, or the
/// end) with `outer` lists already open and says where one ')' is missing (`want_insert`) or
/// one is extra. `apply`, when set, is a correction made while scanning; the scan then only
/// reports whether some line still contradicts the layout (`Correction::at` stays kNowhere).
struct SpanScan {
  std::string_view t;
  std::vector<ScanOpen> outer;
  std::uint32_t from, to;
  bool want_insert;
  std::size_t expect_at_to;  ///< lists open at `to` once the span is right

  Correction run(const Correction* apply) const {
    std::vector<ScanOpen> st = outer;
    struct Closed {
      std::uint32_t pos;
      ScanOpen list;
      std::size_t depth;  ///< index the list had on the stack
    };
    std::vector<Closed> closed_since;  // ')' of lists opened on an earlier line, this line
    Correction found;
    std::uint32_t last_end = from;  // end of the last token read
    std::uint32_t line_start = from - column_of(t, from);
    bool at_line_start = begins_line(t, from);
    bool contradiction = false;
    std::uint32_t first_drop = kNowhere, first_drop_list = kNowhere;

    auto check_line = [&](std::uint32_t i) {
      const LineKind kind = line_kind(t, i);
      const std::uint32_t c = kind == LineKind::kEnd ? 0 : i - line_start;
      // A list closed on the line before, though this line is still inside it.
      for (const Closed& x : closed_since) {
        const bool premature = kind == LineKind::kSection     ? x.depth == 0
                               : kind == LineKind::kActionKey ? x.depth <= 1
                               : kind == LineKind::kPlain     ? x.list.col < c
                                                              : false;
        if (!premature) continue;
        contradiction = true;
        if (!want_insert && found.at == kNowhere && !apply) {
          found = {Correction::Kind::kSkip, x.pos, x.list.pos, i, false};
        }
      }
      closed_since.clear();
      // A list still open, though this line is outside it.
      const std::size_t keep = kind == LineKind::kSection     ? 1
                               : kind == LineKind::kActionKey ? 2
                               : kind == LineKind::kEnd       ? 0
                                                              : 2;
      for (std::size_t k = st.size(); k-- > keep;) {
        const bool outside = kind != LineKind::kPlain || st[k].col >= c;
        if (!outside || st[k].line_start == line_start) continue;
        contradiction = true;
        if (want_insert && found.at == kNowhere && !apply)
          found = {Correction::Kind::kInsert, last_end, st[k].pos, i, false};
      }
    };

    std::uint32_t i = from;
    const auto n = static_cast<std::uint32_t>(t.size());
    for (;;) {
      if (apply && apply->kind == Correction::Kind::kInsert && i == apply->at && !st.empty())
        st.pop_back();
      if (i >= n || i > to) break;
      const ByteClass k = class_of(t[i]);
      if (k == ByteClass::kSpace) {
        if (t[i] == '\n') {
          at_line_start = true;
          line_start = i + 1;
        }
        ++i;
        continue;
      }
      if (k == ByteClass::kComment) {
        const std::size_t eol = t.find('\n', i);
        i = eol == std::string_view::npos ? n : static_cast<std::uint32_t>(eol);
        continue;
      }
      if (at_line_start && i > from) check_line(i);
      at_line_start = false;
      if (i == to) break;
      if (k == ByteClass::kOpen) {
        st.push_back({i, i - line_start, line_start});
        last_end = ++i;
      } else if (k == ByteClass::kClose) {
        if (apply && apply->kind == Correction::Kind::kSkip && i == apply->at) {
          last_end = ++i;
          continue;
        }
        if (st.empty()) {
          contradiction = true;
          if (!want_insert && found.at == kNowhere && !apply)
            found = {Correction::Kind::kSkip, i, kNowhere, i, false};
        } else {
          const ScanOpen top = st.back();
          st.pop_back();
          if (st.size() < expect_at_to && first_drop == kNowhere) {
            first_drop = i;
            first_drop_list = top.pos;
          }
          if (top.line_start != line_start) closed_since.push_back({i, top, st.size()});
        }
        last_end = ++i;
      } else {
        while (i < n &&
               (class_of(t[i]) == ByteClass::kAtom || class_of(t[i]) == ByteClass::kInvalid))
          ++i;
        last_end = i;
      }
    }
    if (to >= n) check_line(n);
    if (apply) {
      Correction verdict;
      verdict.layout_agrees = !contradiction && st.size() == expect_at_to;
      return verdict;
    }
    if (found.at == kNowhere) {
      // The layout does not say: the ')' is missing at the end of the span, or the extra one
      // is the first that closes more than the span leaves open.
      if (want_insert && st.size() > expect_at_to)
        found = {Correction::Kind::kInsert, last_end, st[expect_at_to].pos, to, false};
      else if (!want_insert && first_drop != kNowhere)
        found = {Correction::Kind::kSkip, first_drop, first_drop_list, to, false};
    }
    return found;
  }
};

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
    std::uint32_t pending_before;   ///< pending.size() before the list itself went on it
  };
  std::vector<Open> stack;
  std::vector<std::uint32_t> pending;
  pending.reserve(256);
  // About one node per 4-8 bytes of PDDL. Pages of the reserve that are not used are never
  // touched, so streamed (the arrays then hold one section) it costs only address space,
  // and a large section is read without growing the arrays by copies.
  out.nodes.reserve(n / 4 + 16);
  out.child_ids.reserve(n / 4 + 16);

  // Recovery from a missing or extra ')' reads the layout, which needs the sections of a
  // definition one by one: only when streaming (as the parser does).
  const bool layout = sink != nullptr;
  // Streamed elements are held back until the next line's first token has shown that the
  // ')' which ended them was meant to: an extra ')' closes a section early, and what follows
  // on its line and after it then belongs to it again. The held elements are the last nodes
  // and child ids read, in order, from the first one's on.
  std::vector<std::uint32_t> held;
  std::uint32_t held_child_ids = 0;  // child_ids.size() when the first held element began
  std::uint32_t elements = 0;        // elements of the current root handed to the sink
  // Elements of the first root the sink has seen: with only `define` among them, the root
  // can still be read again from its '('.
  std::uint32_t first_root_streamed = 0;
  Open root_open{};  // the last root when it opened, to open it again
  bool at_line_start = true;
  std::uint32_t checks_from = 0;  // a span being read again is not checked again
  std::uint32_t last_recovery = kNowhere;
  // Every token a recovery was made at: two of them can each undo the other's reading (a ')'
  // with nothing open and the end of the input, one byte apart), so not only the last one.
  std::vector<std::uint32_t> recovered_at;
  std::vector<std::uint32_t> corrected_at;  // where the corrections were, reported
  std::optional<Correction> correction;     // to make while reading a span again
  std::uint32_t mark_recovered = kNowhere;  // the list a correction lies in, read again
  std::uint32_t invalid_reported_to = 0;    // invalid bytes before this were reported already
  std::uint32_t unmatched_reported_to = 0;  // and unmatched ')' before this

  auto release = [&] {
    if (held.empty()) return;
    const auto root = static_cast<std::uint32_t>(out.roots.size() - 1);
    for (std::uint32_t node : held) sink->element(out, node, root, elements++);
    if (out.roots.size() == 1) first_root_streamed += static_cast<std::uint32_t>(held.size());
    // Their subtrees are the last nodes and child ids read: forget them, unless a list
    // opened after them on their line is still open (`) (` between two sections); then they
    // stay as dead entries below it, as they are never looked at again.
    if (stack.size() <= 1) {
      out.nodes.resize(held.front());
      out.child_ids.resize(held_child_ids);
    }
    held.clear();
  };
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
    if (held.empty()) held_child_ids = child_ids_begin;
    held.push_back(idx);
    if (!layout) release();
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
    if (stack.empty()) root_open = top;
    completed(top.node, top.child_ids_begin);
  };

  // Line-first token at `p` (or the end, p == n): does the nesting agree with what the
  // token says? If not, and one ')' more or less explains it, report that one ')' and read
  // the section again as if it were fixed; returns where to go on reading.
  // `unmatched`: p is a ')' with nothing open, after the root closed on an earlier ')' of
  // elements still held: one of those closed too early (it wants the root still open).
  auto check_layout = [&](std::uint32_t p, bool unmatched = false) -> std::uint32_t {
    const LineKind kind = unmatched ? LineKind::kPlain : line_kind(t, p);
    const std::size_t depth = stack.size();
    // The depth the token wants; for a plain line only a section closed just before it,
    // though the line is indented into it, or a root closed too early, says anything.
    std::optional<std::size_t> want;
    if (kind == LineKind::kSection) want = 1;
    if (kind == LineKind::kActionKey) want = 2;
    if (kind == LineKind::kEnd) want = 0;
    if (unmatched) {
      want = 1;
    } else if (kind == LineKind::kPlain) {
      const std::uint32_t c = column_of(t, p);
      if (depth == 1 && !held.empty() && c > column_of(t, out.nodes[held.front()].begin) &&
          out.nodes[held.front()].kind == SNode::Kind::kList)
        want = 2;
      else if (depth == 0 && !out.roots.empty() &&
               out.nodes[out.roots.back()].kind == SNode::Kind::kList &&
               c > column_of(t, out.nodes[out.roots.back()].begin))
        want = 1;
    }
    if (!want || (kind == LineKind::kActionKey && depth == 2) || depth == *want) return p;
    if (kind == LineKind::kActionKey && depth < 2 && held.empty()) return p;
    const bool missing = depth > *want;
    if (missing ? depth - *want != 1 : *want - depth != 1) return p;  // more than one mistake
    // Read again and still wrong: leave it as it is. Past kMaxRecoveries the layout is not
    // read any more: each recovery reads a span again, and a run of unmatched ')' would
    // otherwise make one recovery (and one report) per ')', quadratic in the run.
    if (recovered_at.size() >= kMaxRecoveries ||
        std::find(recovered_at.begin(), recovered_at.end(), p) != recovered_at.end())
      return p;

    // The span to read again starts at the section the mistake is in: the open one, the one
    // held back, or (nothing of it streamed yet) the root itself.
    std::uint32_t from = kNowhere;
    // Nothing of the first root streamed yet: everything is read again from its start.
    auto read_all_again = [&] {
      from = out.nodes[out.roots[0]].begin;
      stack.clear();
      out.nodes.clear();
      out.child_ids.clear();
      pending.clear();
      out.roots.clear();
      held.clear();
      elements = 0;
      first_root_streamed = 0;
    };
    if (depth >= 2) {
      const Open s = stack[1];
      from = out.nodes[s.node].begin;
      stack.erase(stack.begin() + 1, stack.end());  // (not resize: it could grow)
      out.nodes.resize(s.node);
      out.child_ids.resize(s.child_ids_begin);
      pending.resize(s.pending_before);
    } else if (out.roots.size() > 1 && first_root_streamed <= 1) {
      // An extra ')' closed the first root before its head: what followed became roots.
      read_all_again();
    } else if (!held.empty() && (depth == 1 || out.roots.back() == root_open.node)) {
      from = out.nodes[held.front()].begin;
      if (depth == 0) {
        // An extra ')' closed the root: open it again (nothing after it is a root yet, or
        // those roots are dropped with the nodes read after the held elements).
        out.nodes[root_open.node].closed = false;
        stack.push_back(root_open);
      }
      out.nodes.resize(held.front());
      out.child_ids.resize(held_child_ids);
      held.clear();
    } else if (!out.roots.empty() && first_root_streamed <= 1) {
      read_all_again();
    } else {
      return p;
    }
    SpanScan scan{t, {}, from, p, missing, *want};
    for (const Open& o : stack) {
      const std::uint32_t b = out.nodes[o.node].begin;
      scan.outer.push_back({b, column_of(t, b), b - column_of(t, b)});
    }
    Correction c = scan.run(nullptr);
    if (c.at == kNowhere) {
      // Cannot place it (nothing to skip): read on as before, reporting nothing new.
      c = {missing ? Correction::Kind::kInsert : Correction::Kind::kSkip, kNowhere};
    } else {
      c.layout_agrees = scan.run(&c).layout_agrees;
    }
    last_recovery = p;
    recovered_at.push_back(p);
    const std::uint32_t evidence_line = line_of(t, c.evidence == kNowhere ? p : c.evidence) + 1;
    // Another recovery can find the same ')' again: it is reported once.
    const bool report = c.at != kNowhere && std::find(corrected_at.begin(), corrected_at.end(),
                                                      c.at) == corrected_at.end();
    if (report) corrected_at.push_back(c.at);
    if (report && missing) {
      auto& d = diags.report(diag::DiagId::UnbalancedOpen, {file, c.at, c.at},
                             "missing ')': a list opened earlier is still open here");
      if (c.list != kNowhere) d.label({file, c.list, c.list + 1}, "this '(' is not closed");
      d.note(
          kind == LineKind::kEnd && c.evidence >= n
              ? std::string("the input ends with it still open")
              : fmt::format(
                    "line {} begins outside it, so the ')' belongs at the end of the line before",
                    evidence_line));
      if (c.layout_agrees) d.fixit({file, c.at, c.at}, ")");
      out.recovery = {static_cast<std::uint32_t>(diags.diagnostics().size() - 1), c.layout_agrees,
                      from, p};
    } else if (report) {
      auto& d = diags.report(diag::DiagId::UnbalancedClose, {file, c.at, c.at + 1},
                             "extra ')': it closes a list that goes on after it");
      if (c.list != kNowhere) d.label({file, c.list, c.list + 1}, "it would close this '('");
      if (unmatched && c.evidence == p)
        d.note("the last ')' of the file then closes it: this one is one too many");
      else
        d.note(fmt::format("line {} is still inside that list, so this ')' is one too many",
                           evidence_line));
      if (c.layout_agrees) d.fixit({file, c.at, c.at + 1}, "");
      out.recovery = {static_cast<std::uint32_t>(diags.diagnostics().size() - 1), c.layout_agrees,
                      from, p};
    }
    if (c.at != kNowhere) {
      correction = c;
      mark_recovered = from;
    }
    checks_from = p;
    at_line_start = begins_line(t, from);
    return from;
  };

  std::uint32_t i = 0;
  // Skip a UTF-8 byte-order mark: editors on Windows write one.
  if (n >= 3 && t.substr(0, 3) == "\xEF\xBB\xBF") i = 3;
  std::size_t bad_runs = 0;
  // Reports the invalid bytes [b, e) (at most a few diagnostics per file, so that binary
  // garbage gives a readable answer); `name`, when not empty, is the word they make a name
  // with a control character.
  auto report_bad = [&](std::uint32_t b, std::uint32_t e, std::string_view name) {
    ++bad_runs;
    if (bad_runs > 4) return;
    if (bad_runs == 4) {
      diags.report(diag::DiagId::InvalidCharacter, {file, b, e},
                   "more invalid bytes follow; is this a PDDL text file?");
      return;
    }
    if (!name.empty()) {
      diags
          .report(diag::DiagId::ControlCharacterInName, {file, b, e},
                  fmt::format("the name '{}' holds a control character", diag::escape_name(name)))
          .note("names are printable ASCII; remove it, or end the name before it with a space");
      return;
    }
    const auto first = static_cast<unsigned char>(t[b]);
    std::string what = first == 0 ? "a NUL byte"
                       : first < 0x20 || first == 0x7F
                           ? fmt::format("control character 0x{:02X}", first)
                           : fmt::format("non-ASCII byte 0x{:02X}", first);
    auto& d = diags.report(diag::DiagId::InvalidCharacter, {file, b, e},
                           fmt::format("{} cannot appear in PDDL outside a comment", what));
    if (first >= 0x80) d.note("names in PDDL are ASCII; non-ASCII text is fine after ';'");
  };
  std::vector<std::pair<std::uint32_t, std::uint32_t>> fresh_runs;  // of the current word
  for (;;) {
    if (correction && correction->kind == Correction::Kind::kInsert && i == correction->at) {
      correction.reset();
      if (!stack.empty()) {
        out.nodes[stack.back().node].closed = true;
        close(i);
      }
    }
    if (i >= n) {
      // The end of the input is a line that closes everything (checked once).
      if (!layout || stack.empty() || last_recovery == n) break;
      const std::uint32_t go_on = check_layout(n);
      if (go_on == n) break;
      i = go_on;
      continue;
    }
    const auto c = static_cast<unsigned char>(t[i]);
    const ByteClass k = kByteClass[c];
    if (k != ByteClass::kSpace && k != ByteClass::kComment && layout) {
      if (at_line_start && i >= checks_from) {
        const std::uint32_t go_on = check_layout(i);
        if (go_on != i) {
          i = go_on;
          continue;
        }
        release();
      }
      at_line_start = false;
    }
    switch (k) {
      case ByteClass::kSpace:
        // Indentation comes in runs: skip them here rather than once around the switch per byte.
        do {
          if (t[i] == '\n') at_line_start = true;
          ++i;
        } while (i < n && class_of(t[i]) == ByteClass::kSpace);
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
        if (i == mark_recovered) {
          node.recovered = true;
          mark_recovered = kNowhere;
        }
        if (stack.empty()) {
          if (layout) release();  // a new root: what is held belongs to the one before
          elements = 0;
        }
        const auto idx = static_cast<std::uint32_t>(out.nodes.size());
        const auto pending_before = static_cast<std::uint32_t>(pending.size());
        out.nodes.push_back(node);
        append(idx);
        stack.push_back({idx, static_cast<std::uint32_t>(pending.size()),
                         static_cast<std::uint32_t>(out.child_ids.size()), pending_before});
        out.max_depth =
            std::max<std::uint32_t>(out.max_depth, static_cast<std::uint32_t>(stack.size()));
        ++i;
        break;
      }
      case ByteClass::kClose:
        if (correction && correction->kind == Correction::Kind::kSkip && i == correction->at) {
          correction.reset();  // reported: read on as if it were not there
        } else if (stack.empty()) {
          if (layout && i != last_recovery && !held.empty() && !out.roots.empty() &&
              out.roots.back() == root_open.node) {
            const std::uint32_t go_on = check_layout(i, true);
            if (go_on != i) {
              i = go_on;
              continue;
            }
          }
          if (i >= unmatched_reported_to) {  // a span read again: reported the first time
            unmatched_reported_to = i + 1;
            diags
                .report(diag::DiagId::UnbalancedClose, {file, i, i + 1},
                        "this ')' has no matching '('")
                .note("remove it, or add the '(' it was meant to close")
                .fixit({file, i, i + 1}, "");
          }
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
        fresh_runs.clear();
        while (i < n) {
          const ByteClass kk = class_of(t[i]);
          if (kk == ByteClass::kAtom) {
            has_atom_bytes = true;
            ++i;
            continue;
          }
          if (kk != ByteClass::kInvalid) break;
          const std::uint32_t b = i;
          while (i < n && class_of(t[i]) == ByteClass::kInvalid) ++i;
          node.tainted = true;
          if (b < invalid_reported_to) continue;  // a span read again: reported the first time
          invalid_reported_to = i;
          fresh_runs.emplace_back(b, i);
        }
        // A control character in a name (`d\x1bx`, `p\0q`) is one mistake of the name, reported
        // once with the name escaped; any other invalid byte run by itself.
        bool name_reported = false;
        for (const auto& [b, e] : fresh_runs) {
          if (!has_atom_bytes || !diag::has_control_character(t.substr(b, e - b))) {
            report_bad(b, e, {});
          } else if (!name_reported) {
            name_reported = true;
            report_bad(node.begin, i, t.substr(node.begin, i - node.begin));
          }
        }
        if (!has_atom_bytes) {
          // Only invalid bytes: reported, nothing to read; the list they stand in is marked,
          // so that `(\xFF)` is not also taken for an empty formula.
          if (!stack.empty()) out.nodes[stack.back().node].tainted = true;
          break;
        }
        node.end = i;
        if (stack.empty() && layout) release();
        const auto idx = static_cast<std::uint32_t>(out.nodes.size());
        out.nodes.push_back(node);
        append(idx);
        completed(idx, static_cast<std::uint32_t>(out.child_ids.size()));
        break;
      }
    }
  }
  if (layout) release();
  if (!stack.empty()) {
    // The innermost unclosed list is the best guess at where the ')' is missing; the
    // outer ones are unclosed only because of it.
    const SNode& inner = out.nodes[stack.back().node];
    auto& d = diags.report(diag::DiagId::UnbalancedOpen, {file, inner.begin, inner.begin + 1},
                           "this '(' is never closed");
    d.label({file, n, n}, "input ends here");
    if (stack.size() > 1)
      d.note(
          fmt::format("{} lists are open when the input ends; add the missing ')'", stack.size()));
    while (!stack.empty()) close(n);
  }
  return out;
}

}  // namespace mdesc::syntax
