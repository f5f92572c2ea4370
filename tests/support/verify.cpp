#include "support/verify.hpp"

#include <fmt/format.h>

#include <cctype>

#include "mdesc/diag/render.hpp"

namespace mdesc::testing {
namespace {

using diag::Severity;

bool is_space(char c) { return c == ' ' || c == '\t'; }

void skip_spaces(std::string_view& s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
}

bool consume(std::string_view& s, std::string_view word) {
  if (s.substr(0, word.size()) != word) return false;
  s.remove_prefix(word.size());
  return true;
}

std::optional<std::uint32_t> number(std::string_view& s) {
  std::uint64_t n = 0;
  std::size_t i = 0;
  while (i < s.size() && i < 9 && std::isdigit(static_cast<unsigned char>(s[i])))
    n = n * 10 + static_cast<std::uint64_t>(s[i++] - '0');
  if (i == 0) return std::nullopt;
  s.remove_prefix(i);
  return static_cast<std::uint32_t>(n);
}

/// Parses one directive after `expect`; appends expectations or a problem.
void parse_directive(std::string_view s, source::FileId file, std::uint32_t line,
                     const std::string& where, Expectations& out) {
  auto fail = [&](std::string_view why) {
    out.problems.push_back(fmt::format("{}: malformed expectation: {}", where, why));
  };
  if (!consume(s, ":")) return fail("write 'expect:' or 'expect-no-diagnostics'");
  skip_spaces(s);
  Expectation e;
  e.file = file;
  e.written_at = line;
  if (consume(s, "error")) {
    e.kind = Severity::kError;
  } else if (consume(s, "warning")) {
    e.kind = Severity::kWarning;
  } else if (consume(s, "note")) {
    e.kind = Severity::kNote;
  } else {
    return fail("expected error, warning or note");
  }
  if (consume(s, "[")) {
    std::size_t close = s.find(']');
    if (close == std::string_view::npos) return fail("'[' without ']'");
    auto code = diag::find_diagnostic(s.substr(0, close));
    if (!code) return fail(fmt::format("unknown code '{}'", s.substr(0, close)));
    e.code = code;
    s.remove_prefix(close + 1);
  }
  e.line = line;
  if (consume(s, "@")) {
    if (consume(s, "*")) {
      e.line.reset();
    } else {
      int sign = consume(s, "+") ? 1 : consume(s, "-") ? -1 : 0;
      auto n = number(s);
      if (!n) return fail("'@' must be followed by +N, -N, N or *");
      std::int64_t target =
          sign == 0 ? *n : static_cast<std::int64_t>(line) + sign * static_cast<std::int64_t>(*n);
      if (target < 1) return fail("the line it points at is before the start of the file");
      e.line = static_cast<std::uint32_t>(target);
    }
  }
  // `:COL` after a line reference, or alone for "this line, column COL".
  if (e.line && consume(s, ":")) {
    e.column = number(s);
    if (!e.column || *e.column == 0) return fail("':' must be followed by a column (1-based)");
  }
  skip_spaces(s);
  bool any = false;
  while (consume(s, "{{")) {
    std::size_t close = s.find("}}");
    if (close == std::string_view::npos) return fail("'{{' without '}}'");
    e.text = std::string(s.substr(0, close));
    out.items.push_back(e);
    any = true;
    s.remove_prefix(close + 2);
    skip_spaces(s);
  }
  if (!any) fail("expected '{{text}}'");
}

/// One thing the producers reported that an expectation can match.
struct Seen {
  source::FileId file = source::kNoFile;
  std::uint32_t line = 0, column = 0;
  Severity kind = Severity::kError;
  diag::DiagId code{};
  std::string text;
  bool expected = false;
};

std::string describe(const source::SourceManager& sm, const Seen& s) {
  std::string where = s.file == source::kNoFile
                          ? "<no location>"
                          : fmt::format("{}:{}:{}", sm.name(s.file), s.line, s.column);
  return fmt::format("{}: {}: {} [{}]", where, diag::severity_name(s.kind), s.text,
                     diag::code_string(s.code));
}

std::string describe(const source::SourceManager& sm, const Expectation& e) {
  std::string line = e.line ? std::to_string(*e.line) : "*";
  if (e.column) line += fmt::format(":{}", *e.column);
  std::string code = e.code ? fmt::format("[{}]", diag::code_string(*e.code)) : "";
  return fmt::format("{}:{}: {}{} {{{{{}}}}} (directive on line {})", sm.name(e.file), line,
                     diag::severity_name(e.kind), code, e.text, e.written_at);
}

bool matches(const Expectation& e, const Seen& s) {
  if (e.kind != s.kind || (e.code && *e.code != s.code)) return false;
  if (e.line) {
    if (s.file != e.file || s.line != *e.line) return false;
    if (e.column && s.column != *e.column) return false;
  } else if (s.file != e.file && s.file != source::kNoFile) {
    return false;
  }
  return s.text.find(e.text) != std::string::npos;
}

std::vector<Seen> flatten(const source::SourceManager& sm,
                          std::span<const diag::Diagnostic> diagnostics) {
  std::vector<Seen> out;
  auto at = [&](source::SourceRange r, Severity kind, diag::DiagId code, const std::string& text,
                const Seen* fallback) {
    Seen s;
    if (r.valid()) {
      auto lc =
          sm.line_col({r.file, std::min<std::uint32_t>(
                                   r.begin, static_cast<std::uint32_t>(sm.text(r.file).size()))});
      s.file = r.file, s.line = lc.line, s.column = lc.column;
    } else if (fallback) {
      s.file = fallback->file, s.line = fallback->line, s.column = fallback->column;
    }
    s.kind = kind, s.code = code, s.text = text;
    out.push_back(std::move(s));
  };
  for (const diag::Diagnostic& d : diagnostics) {
    at(d.range, d.severity, d.id, d.message, nullptr);
    Seen primary = out.back();
    for (const auto& l : d.labels) at(l.range, Severity::kNote, d.id, l.message, &primary);
    for (const auto& n : d.notes) at(n.range, Severity::kNote, d.id, n.message, &primary);
  }
  return out;
}

}  // namespace

Expectations parse_expectations(const source::SourceManager& sm, source::FileId file) {
  Expectations out;
  std::string_view text = sm.text(file);
  std::uint32_t lines = 1;
  for (char c : text) lines += c == '\n';
  for (std::uint32_t n = 1; n <= lines; ++n) {
    std::string_view line = sm.line_text(file, n);
    for (std::size_t at = line.find(';'); at != std::string_view::npos;
         at = line.find(';', at + 1)) {
      std::string_view rest = line.substr(at);
      while (!rest.empty() && (rest.front() == ';' || is_space(rest.front())))
        rest.remove_prefix(1);
      std::string where = fmt::format("{}:{}", sm.name(file), n);
      if (consume(rest, "expect-no-diagnostics")) {
        out.no_diagnostics = true;
      } else if (consume(rest, "expect")) {
        parse_directive(rest, file, n, where, out);
      } else {
        continue;
      }
      break;  // one directive per comment: the rest of the line is its text
    }
  }
  return out;
}

std::string verify_diagnostics(const source::SourceManager& sm,
                               std::span<const source::FileId> files,
                               std::span<const diag::Diagnostic> diagnostics) {
  Expectations all;
  for (source::FileId f : files) {
    Expectations e = parse_expectations(sm, f);
    all.items.insert(all.items.end(), e.items.begin(), e.items.end());
    all.problems.insert(all.problems.end(), e.problems.begin(), e.problems.end());
    all.no_diagnostics = all.no_diagnostics || e.no_diagnostics;
  }
  if (all.items.empty() && !all.no_diagnostics && all.problems.empty())
    all.problems.push_back(
        "no expectations: add '; expect-no-diagnostics' if the input must stay clean");
  if (!all.items.empty() && all.no_diagnostics)
    all.problems.push_back("'expect-no-diagnostics' together with expectations");

  std::vector<Seen> seen = flatten(sm, diagnostics);
  std::vector<bool> met(all.items.size(), false);
  // Expectations with a line first, so that `@*` cannot take a diagnostic a precise one wants.
  for (bool any_line : {false, true}) {
    for (Seen& s : seen) {
      if (s.expected) continue;
      for (std::size_t i = 0; i < all.items.size(); ++i) {
        if (met[i] || all.items[i].line.has_value() == any_line || !matches(all.items[i], s))
          continue;
        met[i] = s.expected = true;
        break;
      }
    }
  }

  std::string report;
  for (std::size_t i = 0; i < all.items.size(); ++i) {
    if (met[i]) continue;
    if (report.find("expected but not seen") == std::string::npos)
      report += "expected but not seen:\n";
    report += "  " + describe(sm, all.items[i]) + '\n';
  }
  bool header = false;
  for (const Seen& s : seen) {
    if (s.expected) continue;
    if (!header) report += "seen but not expected:\n";
    header = true;
    report += "  " + describe(sm, s) + '\n';
  }
  if (!all.problems.empty()) {
    report += "problems with the expectations:\n";
    for (const auto& p : all.problems) report += "  " + p + '\n';
  }
  if (!report.empty() && !diagnostics.empty())
    report += "all diagnostics:\n" + diag::render_text(sm, diagnostics);
  return report;
}

}  // namespace mdesc::testing
