// The GCC/Clang-style text renderer:
//
//   file.pddl:41:31: error: '?frame' is not a parameter of action 'stir' [MD0301]
//      41 |   :motion (rotate-around ?p ?frame)
//         |                             ^~~~~~
//         |           ~~~~~~~~~~~~~ label on the same line
//   fix-it: replace '?frame' with 'axis'
//      41 |   :motion (rotate-around ?p axis)
//         |                             ~~~~
//   file.pddl:12:3: note: declared here
//   note: parameters of 'stir' are ?l ?p ?m
//
// Columns in the location are 1-based bytes (as GCC and clang); carets are placed by display
// column, with tabs expanded and unprintable bytes shown as <U+XXXX> or <XX>.

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <string_view>
#include <vector>

#include "mdesc/diag/render.hpp"
#include "mdesc/source/enum_names.hpp"
#include "render_util.hpp"

namespace mdesc::diag {
namespace {

using detail::clamp;
using detail::position;

constexpr std::string_view kBold = "\x1b[1m";
constexpr std::string_view kRed = "\x1b[1;31m";
constexpr std::string_view kMagenta = "\x1b[1;35m";
constexpr std::string_view kCyan = "\x1b[1;36m";
constexpr std::string_view kGreen = "\x1b[1;32m";
constexpr std::string_view kReset = "\x1b[0m";
/// The colour of a severity's word ("error:"), as GCC paints it.
constexpr auto kSeverityStyles =
    source::enum_names<Severity>({kCyan, kMagenta, kRed}, kRed);  // note, warning, error

/// Ranges over more lines than this show only their first and last line.
constexpr std::uint32_t kMaxRangeLines = 3;
/// Quoted source text in fix-it headers is cut after this many characters.
constexpr std::size_t kMaxQuoted = 60;

/// Terminal columns taken by a printable code point: 0 for combining marks, 2 for the
/// East Asian wide and emoji blocks, else 1. Approximate (no full wcwidth table) but
/// right for everything a PDDL file plausibly holds.
std::uint32_t code_point_width(char32_t c) {
  if (c >= 0x0300 && c <= 0x036F) return 0;
  if ((c >= 0x1100 && c <= 0x115F) || (c >= 0x2E80 && c <= 0xA4CF) ||
      (c >= 0xAC00 && c <= 0xD7A3) || (c >= 0xF900 && c <= 0xFAFF) ||
      (c >= 0xFE30 && c <= 0xFE4F) || (c >= 0xFF00 && c <= 0xFF60) ||
      (c >= 0xFFE0 && c <= 0xFFE6) || (c >= 0x1F300 && c <= 0x1F64F) ||
      (c >= 0x1F900 && c <= 0x1F9FF) || (c >= 0x20000 && c <= 0x3FFFD))
    return 2;
  return 1;
}

/// One character of a source line as the terminal shows it. Its text is made only when the
/// glyph is printed (glyph_text): a line of megabytes is laid out, but only its window shown.
struct Glyph {
  enum class Kind : std::uint8_t { kText, kTab, kBadByte, kUnsafe };
  std::uint32_t byte = 0;    ///< offset in the line
  std::uint32_t column = 0;  ///< display column, 0-based
  std::uint32_t width = 0;
  std::uint8_t length = 1;  ///< bytes of the line it takes
  Kind kind = Kind::kText;
};

/// A source line laid out in display columns.
struct Layout {
  std::string_view line;  ///< the laid-out text; it outlives the layout
  std::vector<Glyph> glyphs;
  std::uint32_t width = 0;
  std::uint32_t bytes = 0;

  /// Display column where byte `b` of the line starts; the line end (and beyond) maps to
  /// the column after the last character.
  std::uint32_t column_of(std::uint32_t b) const {
    if (b >= bytes) return width;
    if (glyphs.empty()) return b;  // plain ASCII: one column per byte
    auto it = std::upper_bound(glyphs.begin(), glyphs.end(), b,
                               [](std::uint32_t x, const Glyph& g) { return x < g.byte; });
    return std::prev(it)->column;
  }
};

void append_glyph_text(std::string& out, const Layout& line, const Glyph& g) {
  switch (g.kind) {
    case Glyph::Kind::kText:
      out.append(line.line.substr(g.byte, g.length));
      return;
    case Glyph::Kind::kTab:
      out.append(g.width, ' ');
      return;
    case Glyph::Kind::kBadByte:
      out += fmt::format("<{:02X}>", static_cast<unsigned char>(line.line[g.byte]));
      return;
    case Glyph::Kind::kUnsafe:
      out += fmt::format("<U+{:04X}>",
                         static_cast<std::uint32_t>(detail::decode_utf8(line.line, g.byte).value));
      return;
  }
}

Layout layout(std::string_view line, unsigned tab_width) {
  Layout out;
  out.line = line;
  out.bytes = static_cast<std::uint32_t>(line.size());
  // Most lines are printable ASCII: a column per byte, and no glyphs to keep (a line of
  // megabytes then costs one scan).
  if (std::all_of(line.begin(), line.end(), [](char c) { return c >= 0x20 && c < 0x7F; })) {
    out.width = out.bytes;
    return out;
  }
  out.glyphs.reserve(line.size());
  const std::uint32_t tab = std::max(1u, tab_width);
  for (std::size_t i = 0; i < line.size();) {
    Glyph g;
    g.byte = static_cast<std::uint32_t>(i);
    g.column = out.width;
    const auto b = static_cast<unsigned char>(line[i]);
    if (b >= 0x20 && b < 0x7F) {  // the common case: one printable ASCII byte
      g.width = 1;
    } else if (b == '\t') {
      g.kind = Glyph::Kind::kTab;
      g.width = tab - out.width % tab;
    } else if (detail::CodePoint cp = detail::decode_utf8(line, i); cp.length == 0) {
      g.kind = Glyph::Kind::kBadByte;
      g.width = 4;  // <XX>
    } else if (detail::is_unsafe(cp.value)) {
      g.kind = Glyph::Kind::kUnsafe;
      g.width = cp.value > 0xFFFF ? 9 : 8;  // <U+XXXX> or <U+XXXXX>
      g.length = static_cast<std::uint8_t>(cp.length);
    } else {
      g.width = code_point_width(cp.value);
      g.length = static_cast<std::uint8_t>(cp.length);
    }
    out.width += g.width;
    out.glyphs.push_back(g);
    i += g.length;
  }
  return out;
}

/// The part of a laid-out line that is printed: all of it, or a window of at most
/// `max_width` columns around the focus with "..." where text was cut.
struct Shown {
  std::string text;
  std::uint32_t first = 0;  ///< first display column shown
  std::uint32_t last = 0;   ///< one past the last display column shown
  std::uint32_t shift = 0;  ///< screen columns before `first` (the leading "...")

  std::uint32_t screen(std::uint32_t column) const {
    return shift + std::clamp(column, first, last) - first;
  }
  bool contains(std::uint32_t begin, std::uint32_t end) const {
    return begin >= first && end <= last;
  }
};

Shown show(const Layout& line, std::uint32_t focus, unsigned max_width) {
  Shown out;
  std::uint32_t start = 0, stop = line.width;
  if (max_width > 0 && line.width > max_width) {
    start = focus > max_width / 3 ? focus - max_width / 3 : 0;
    stop = std::min(line.width, start + max_width);
    start = stop > max_width ? stop - max_width : 0;
  }
  if (line.glyphs.empty()) {  // plain ASCII (or empty): the window is a substring
    out.first = start;
    out.last = stop;
    if (start > 0) out.text = "...";
    out.shift = static_cast<std::uint32_t>(out.text.size());
    out.text.append(line.line.substr(start, stop - start));
    if (stop < line.width) out.text += "...";
    return out;
  }
  bool any = false;
  // Only the glyphs of the window are visited (columns only grow along the line), so a long
  // line costs its window, not its length, per diagnostic.
  auto from = std::lower_bound(line.glyphs.begin(), line.glyphs.end(), start,
                               [](const Glyph& g, std::uint32_t c) { return g.column < c; });
  for (auto it = from; it != line.glyphs.end(); ++it) {
    const Glyph& g = *it;
    if (g.column + g.width > stop) break;
    if (!any) {
      out.first = g.column;
      if (g.column > 0) out.text = "...";
      out.shift = static_cast<std::uint32_t>(out.text.size());
      any = true;
    }
    append_glyph_text(out.text, line, g);
    out.last = g.column + g.width;
  }
  if (!any) out.first = out.last = start;
  if (out.last < line.width) out.text += "...";
  if (line.glyphs.empty()) out.first = out.last = 0;
  return out;
}

/// An underline segment in display columns: `head` at `begin`, '~' up to `end`.
struct Mark {
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
  char head = '^';
};

std::string rstrip(std::string s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.pop_back();
  return s;
}

/// Byte offset of the start of `line` (1-based) in `file`.
std::uint32_t line_start(const source::SourceManager& sm, source::FileId file, std::uint32_t line) {
  std::string_view all = sm.text(file);
  std::string_view text = sm.line_text(file, line);
  if (text.data() == nullptr || all.data() == nullptr) return 0;
  return static_cast<std::uint32_t>(text.data() - all.data());
}

std::size_t first_non_blank(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
  return i;
}

std::size_t digits(std::uint32_t n) {
  std::size_t d = 1;
  while (n >= 10) n /= 10, ++d;
  return d;
}

/// Renders diagnostics into `out`, one render() call each.
class TextRenderer {
 public:
  TextRenderer(const source::SourceManager& sm, const TextOptions& options, std::string& out)
      : sm_(sm), options_(options), out_(out) {}

  void render(const Diagnostic& d) {
    gutter_ = gutter_width(d);
    header(d.range, d.severity, detail::printable(d.message), code_string(d.id));
    std::vector<bool> inline_labels(d.labels.size(), false);
    if (d.range.valid()) snippet(d.range, d.labels, &inline_labels);
    fixits(d);
    for (std::size_t i = 0; i < d.labels.size(); ++i)
      if (!inline_labels[i]) located_note(d.labels[i].range, d.labels[i].message);
    for (const Note& n : d.notes) located_note(n.range, n.message);
  }

 private:
  std::string paint(std::string_view style, std::string_view text) const {
    if (!options_.color || text.empty()) return std::string(text);
    return fmt::format("{}{}{}", style, text, kReset);
  }

  static std::string_view severity_style(Severity s) { return kSeverityStyles.name_of(s); }

  /// Width of the line-number column: as GCC, at least 4 digits plus a leading space.
  std::size_t gutter_width(const Diagnostic& d) const {
    std::uint32_t max_line = 0;
    auto see = [&](source::SourceRange r) {
      if (r.valid()) max_line = std::max(max_line, detail::last_line(sm_, r));
    };
    see(d.range);
    for (const auto& l : d.labels) see(l.range);
    for (const auto& n : d.notes) see(n.range);
    for (const auto& f : d.fixits) see(f.range);
    return std::max<std::size_t>(4, digits(max_line)) + 1;
  }

  std::string location(source::SourceRange r) const {
    auto p = position(sm_, r.file, r.begin);
    return fmt::format("{}:{}:{}:", detail::printable(sm_.name(r.file)), p.line, p.column);
  }

  void header(source::SourceRange r, Severity severity, std::string_view message,
              std::string_view code) {
    if (r.valid()) out_ += paint(kBold, location(r)) + ' ';
    out_ += paint(severity_style(severity), fmt::format("{}:", severity_name(severity)));
    out_ += ' ';
    out_ += severity == Severity::kNote ? std::string(message) : paint(kBold, message);
    if (!code.empty()) out_ += fmt::format(" [{}]", code);
    out_ += '\n';
  }

  void source_line(std::uint32_t number, const Shown& shown) {
    out_ += rstrip(fmt::format("{:>{}} | {}", number, gutter_, shown.text)) + '\n';
  }

  void marks_line(const Shown& shown, std::vector<Mark> marks, std::string_view style,
                  std::string_view label = {}) {
    std::sort(marks.begin(), marks.end(),
              [](const Mark& a, const Mark& b) { return a.begin < b.begin; });
    std::string line = fmt::format("{:>{}} |", "", gutter_);
    std::uint32_t at = 0;
    bool first = true;
    for (const Mark& m : marks) {
      std::uint32_t b = shown.screen(m.begin);
      std::uint32_t e = std::max(shown.screen(m.end), b + 1);
      if (b < at) continue;  // overlaps the previous mark: one underline is enough
      line.append((first ? 1 : 0) + b - at, ' ');
      first = false;
      std::string underline(1, m.head);
      underline.append(e - b - 1, '~');
      line += paint(style, underline);
      at = e;
    }
    if (!label.empty()) line += ' ' + paint(style, label);
    out_ += line + '\n';
  }

  /// The source lines of `r` with the range underlined; labels on a shown line (and
  /// inside the shown window) get their own underline with their message below it.
  void snippet(source::SourceRange r, std::span<const Label> labels,
               std::vector<bool>* shown_labels) {
    r = clamp(sm_, r);
    const std::uint32_t first_line = position(sm_, r.file, r.begin).line;
    const std::uint32_t end_line = detail::last_line(sm_, r);
    std::vector<std::uint32_t> lines;  // 0 stands for the elided middle
    if (end_line - first_line + 1 <= kMaxRangeLines) {
      for (std::uint32_t n = first_line; n <= end_line; ++n) lines.push_back(n);
    } else {
      lines = {first_line, 0, end_line};
    }
    for (std::uint32_t n : lines) {
      if (n == 0) {
        out_ += fmt::format("{:>{}} |\n", "...", gutter_);
        continue;
      }
      std::string_view text = sm_.line_text(r.file, n);
      const std::uint32_t start = line_start(sm_, r.file, n);
      const auto size = static_cast<std::uint32_t>(text.size());
      std::uint32_t b =
          n == first_line ? r.begin - start : static_cast<std::uint32_t>(first_non_blank(text));
      std::uint32_t e = n == end_line ? std::min(r.end - start, size) : size;
      const Layout& lay = line_layout(r.file, n, text);
      const std::uint32_t bc = lay.column_of(b), ec = std::max(lay.column_of(e), bc);
      Shown shown = show(lay, bc, options_.max_line_width);
      source_line(n, shown);
      if (n == first_line || b < e)
        marks_line(shown, {{bc, ec, n == first_line ? '^' : '~'}}, kGreen);
      for (std::size_t i = 0; shown_labels && i < labels.size(); ++i) {
        source::SourceRange lr = clamp(sm_, labels[i].range);
        if ((*shown_labels)[i] || lr.file != r.file) continue;
        if (position(sm_, lr.file, lr.begin).line != n || detail::last_line(sm_, lr) != n) continue;
        const std::uint32_t lb = lay.column_of(lr.begin - start);
        const std::uint32_t le = std::max(lay.column_of(lr.end - start), lb + 1);
        if (!shown.contains(lb, le)) continue;
        marks_line(shown, {{lb, le, '~'}}, kCyan, detail::printable(labels[i].message));
        (*shown_labels)[i] = true;
      }
    }
  }

  void located_note(source::SourceRange r, std::string_view message) {
    header(r, Severity::kNote, detail::printable(message), {});
    if (r.valid()) snippet(r, {}, nullptr);
  }

  /// "fix-it: insert '(', ' ' and ')'": the edits in words, a verb said once per run.
  void fix_header(const Diagnostic& d,
                  std::span<const std::pair<source::SourceRange, std::string_view>> edits,
                  bool with_location) {
    const source::SourceRange first = edits.front().first;
    if (with_location || first.file != d.range.file) out_ += paint(kBold, location(first)) + ' ';
    std::string words, last_verb;
    for (std::size_t i = 0; i < edits.size(); ++i) {
      std::string w =
          detail::edit_words(sm_.text(edits[i].first), edits[i].second, false, kMaxQuoted);
      std::string verb = w.substr(0, w.find(' '));
      if (i > 0) words += i + 1 == edits.size() ? " and " : ", ";
      words += verb == last_verb ? w.substr(verb.size() + 1) : w;
      last_verb = verb;
    }
    out_ += paint(kGreen, "fix-it:") + ' ' + words + '\n';
  }

  /// Each line touched by fix-its is shown as it reads after them, with the new text
  /// underlined; fix-its spanning lines are described in words only.
  void fixits(const Diagnostic& d) {
    struct Group {
      source::FileId file;
      std::uint32_t line;
      std::vector<std::pair<source::SourceRange, std::string_view>> edits;
    };
    std::vector<Group> groups;
    for (const FixIt& f : d.fixits) {
      source::SourceRange r = clamp(sm_, f.range);
      if (!r.valid()) continue;
      const std::uint32_t line = position(sm_, r.file, r.begin).line;
      if (detail::last_line(sm_, r) != line || f.replacement.find('\n') != std::string::npos) {
        const std::pair<source::SourceRange, std::string_view> edit{r, f.replacement};
        fix_header(d, {&edit, 1}, true);
        continue;
      }
      auto g = std::find_if(groups.begin(), groups.end(),
                            [&](const Group& x) { return x.file == r.file && x.line == line; });
      if (g == groups.end()) g = groups.insert(groups.end(), Group{r.file, line, {}});
      g->edits.emplace_back(r, f.replacement);
    }
    for (Group& g : groups) {
      fix_header(d, g.edits, false);
      std::stable_sort(g.edits.begin(), g.edits.end(),
                       [](const auto& a, const auto& b) { return a.first.begin < b.first.begin; });
      const std::uint32_t start = line_start(sm_, g.file, g.line);
      std::string_view old_text = sm_.line_text(g.file, g.line);
      std::string fixed;
      std::vector<std::pair<std::uint32_t, std::uint32_t>> inserted;  // byte spans in `fixed`
      std::uint32_t at = 0;
      for (const auto& [r, text] : g.edits) {
        const std::uint32_t b =
            std::min<std::uint32_t>(r.begin - start, static_cast<std::uint32_t>(old_text.size()));
        const std::uint32_t e =
            std::min<std::uint32_t>(r.end - start, static_cast<std::uint32_t>(old_text.size()));
        if (b < at) continue;  // overlapping fix-its: show the first only
        fixed.append(old_text.substr(at, b - at));
        const auto ib = static_cast<std::uint32_t>(fixed.size());
        fixed.append(text);
        inserted.emplace_back(ib, static_cast<std::uint32_t>(fixed.size()));
        at = std::max(e, b);
      }
      fixed.append(old_text.substr(std::min<std::size_t>(at, old_text.size())));
      Layout lay = layout(fixed, options_.tab_width);
      std::vector<Mark> marks;
      for (auto [b, e] : inserted) {
        const std::uint32_t bc = lay.column_of(b);
        marks.push_back(b == e ? Mark{bc, bc + 1, '^'} : Mark{bc, lay.column_of(e), '~'});
        if (b != e && marks.back().end <= bc) marks.back().end = bc + 1;
      }
      Shown shown = show(lay, marks.empty() ? 0 : marks.front().begin, options_.max_line_width);
      source_line(g.line, shown);
      marks_line(shown, marks, kGreen);
    }
  }

  /// The layout of source line `n`, kept for the next call: diagnostics come sorted by
  /// place, so many in a row quote the same line, and laying out a long line for each of
  /// them made a file of many errors on one long line quadratic (a fuzzer's timeout).
  const Layout& line_layout(source::FileId file, std::uint32_t n, std::string_view text) {
    if (!(cached_line_ == n && cached_file_ == file)) {
      cached_layout_ = layout(text, options_.tab_width);
      cached_file_ = file;
      cached_line_ = n;
    }
    return cached_layout_;
  }

  const source::SourceManager& sm_;
  const TextOptions& options_;
  std::string& out_;
  source::FileId cached_file_{};
  std::uint32_t cached_line_ = 0;  ///< 0: nothing cached (lines count from 1)
  Layout cached_layout_;
  std::size_t gutter_ = 5;
};

}  // namespace

std::string render_text(const source::SourceManager& sm, const Diagnostic& diagnostic,
                        const TextOptions& options) {
  std::string out;
  TextRenderer(sm, options, out).render(diagnostic);
  return out;
}

std::string render_text(const source::SourceManager& sm, std::span<const Diagnostic> diagnostics,
                        const TextOptions& options) {
  std::string out;
  TextRenderer renderer(sm, options, out);  // one for all: it keeps the last line's layout
  for (const Diagnostic& d : diagnostics) renderer.render(d);
  return out;
}

std::string summary_line(std::size_t errors, std::size_t warnings) {
  auto count = [](std::size_t n, std::string_view what) {
    return fmt::format("{} {}{}", n, what, n == 1 ? "" : "s");
  };
  if (errors && warnings)
    return fmt::format("{} and {} generated.\n", count(errors, "error"),
                       count(warnings, "warning"));
  if (errors) return count(errors, "error") + " generated.\n";
  if (warnings) return count(warnings, "warning") + " generated.\n";
  return {};
}

}  // namespace mdesc::diag
