// Exact output of the text renderer (compared as whole strings, as ninja's parser tests do),
// the JSON and SARIF structures, and fix-it application.

#include "mdesc/diag/render.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <ctime>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mdesc/diag/fixit.hpp"
#include "support/sarif.hpp"

namespace mdesc::diag {
namespace {

using source::FileId;
using source::SourceManager;
using source::SourceRange;

/// The range of the `nth` occurrence (0-based) of `needle` in the file's text.
SourceRange find(const SourceManager& sm, FileId f, std::string_view needle, int nth = 0) {
  std::string_view text = sm.text(f);
  std::size_t at = text.find(needle);
  for (int i = 0; i < nth && at != std::string_view::npos; ++i) at = text.find(needle, at + 1);
  EXPECT_NE(at, std::string_view::npos) << needle;
  return {f, static_cast<std::uint32_t>(at), static_cast<std::uint32_t>(at + needle.size())};
}

Diagnostic error_at(SourceRange r, std::string message, DiagId id = DiagId::UnexpectedToken) {
  Diagnostic d;
  d.id = id;
  d.severity = Severity::kError;
  d.range = r;
  d.message = std::move(message);
  return d;
}

constexpr std::string_view kStir =
    "(define (domain d)\n"
    "  (:action stir :parameters (?l ?p ?m)\n"
    "  :motion (rotate-around ?p ?frame)))\n";

TEST(RenderText, CaretUnderPrimaryRangeAndNote) {
  SourceManager sm;
  FileId f = sm.add_buffer("t.pddl", std::string(kStir));
  Diagnostic d = error_at(find(sm, f, "?frame"), "'?frame' is not a parameter of action 'stir'");
  d.note("parameters of 'stir' are ?l ?p ?m");
  EXPECT_EQ(render_text(sm, d),
            "t.pddl:3:29: error: '?frame' is not a parameter of action 'stir' [MD0003]\n"
            "    3 |   :motion (rotate-around ?p ?frame)))\n"
            "      |                             ^~~~~~\n"
            "note: parameters of 'stir' are ?l ?p ?m\n");
}

TEST(RenderText, LabelsOnTheSameLineAndElsewhere) {
  SourceManager sm;
  FileId f = sm.add_buffer("t.pddl", std::string(kStir));
  Diagnostic d = error_at(find(sm, f, "?frame"), "not a parameter");
  d.severity = Severity::kWarning;
  d.label(find(sm, f, "rotate-around"), "takes an object and an attribute");
  d.label(find(sm, f, "(?l ?p ?m)"), "parameters declared here");
  d.note("located note", find(sm, f, "stir"));
  EXPECT_EQ(render_text(sm, d),
            "t.pddl:3:29: warning: not a parameter [MD0003]\n"
            "    3 |   :motion (rotate-around ?p ?frame)))\n"
            "      |                             ^~~~~~\n"
            "      |            ~~~~~~~~~~~~~ takes an object and an attribute\n"
            "t.pddl:2:29: note: parameters declared here\n"
            "    2 |   (:action stir :parameters (?l ?p ?m)\n"
            "      |                             ^~~~~~~~~~\n"
            "t.pddl:2:12: note: located note\n"
            "    2 |   (:action stir :parameters (?l ?p ?m)\n"
            "      |            ^~~~\n");
}

TEST(RenderText, TabsExpandAndColumnsStayInBytes) {
  SourceManager sm;
  FileId f = sm.add_buffer("tab.pddl", "\t(on\t?x)\n");
  Diagnostic d = error_at(find(sm, f, "?x"), "unknown");
  EXPECT_EQ(render_text(sm, d),
            "tab.pddl:1:6: error: unknown [MD0003]\n"
            "    1 |         (on     ?x)\n"
            "      |                 ^~\n");
  TextOptions narrow;
  narrow.tab_width = 4;
  EXPECT_EQ(render_text(sm, d, narrow),
            "tab.pddl:1:6: error: unknown [MD0003]\n"
            "    1 |     (on ?x)\n"
            "      |         ^~\n");
}

TEST(RenderText, CrlfLinesShowWithoutCarriageReturn) {
  SourceManager sm;
  FileId f = sm.add_buffer("crlf.pddl", "(a)\r\n(bad ?x)\r\n");
  Diagnostic d = error_at(find(sm, f, "bad"), "bad");
  EXPECT_EQ(render_text(sm, d),
            "crlf.pddl:2:2: error: bad [MD0003]\n"
            "    2 | (bad ?x)\n"
            "      |  ^~~\n");
}

TEST(RenderText, UnprintableBytesAreShownSafely) {
  SourceManager sm;
  // NUL, an invalid byte, a right-to-left override (Trojan Source) and a valid 'é'.
  constexpr char kLine[] = "(a\0b \xff \xe2\x80\xae \xc3\xa9 ?x)\n";
  FileId f = sm.add_buffer("bin.pddl", std::string(kLine, sizeof kLine - 1));
  Diagnostic d = error_at(find(sm, f, "?x"), "message with \x01 control");
  EXPECT_EQ(render_text(sm, d),
            "bin.pddl:1:15: error: message with <U+0001> control [MD0003]\n"
            "    1 | (a<U+0000>b <FF> <U+202E> \xc3\xa9 ?x)\n"
            "      |                             ^~\n");
}

TEST(RenderText, MultiLineRangesShowFirstAndLastLine) {
  SourceManager sm;
  FileId f = sm.add_buffer("m.pddl", "(and (p)\n     (q))\n(x\n y\n z\n w)\n");
  SourceRange two = find(sm, f, "(and (p)\n     (q))");
  EXPECT_EQ(render_text(sm, error_at(two, "two lines")),
            "m.pddl:1:1: error: two lines [MD0003]\n"
            "    1 | (and (p)\n"
            "      | ^~~~~~~~\n"
            "    2 |      (q))\n"
            "      |      ~~~~\n");
  SourceRange four = find(sm, f, "(x\n y\n z\n w)");
  EXPECT_EQ(render_text(sm, error_at(four, "four lines")),
            "m.pddl:3:1: error: four lines [MD0003]\n"
            "    3 | (x\n"
            "      | ^~\n"
            "  ... |\n"
            "    6 |  w)\n"
            "      |  ~~\n");
}

TEST(RenderText, EmptyRangeAtEndOfInputAndEmptyFile) {
  SourceManager sm;
  FileId f = sm.add_buffer("eof.pddl", "(define (domain d)");
  auto end = static_cast<std::uint32_t>(sm.text(f).size());
  EXPECT_EQ(render_text(sm, error_at({f, end, end}, "input ends here")),
            "eof.pddl:1:19: error: input ends here [MD0003]\n"
            "    1 | (define (domain d)\n"
            "      |                   ^\n");
  FileId empty = sm.add_buffer("empty.pddl", "");
  EXPECT_EQ(render_text(sm, error_at({empty, 0, 0}, "no definition", DiagId::EmptyInput)),
            "empty.pddl:1:1: error: no definition [MD0005]\n"
            "    1 |\n"
            "      | ^\n");
  // A producer's range past the end is clamped, never read out of bounds.
  EXPECT_EQ(render_text(sm, error_at({f, end + 5, end + 50}, "clamped")),
            render_text(sm, error_at({f, end, end}, "clamped")));
}

TEST(RenderText, DiagnosticWithoutLocation) {
  SourceManager sm;
  EXPECT_EQ(render_text(sm, error_at({}, "no place")), "error: no place [MD0003]\n");
}

TEST(RenderText, FixItsShowTheLineAfterTheEdit) {
  SourceManager sm;
  FileId f = sm.add_buffer("fix.pddl",
                           "(:requirements :strips)\n"
                           "  :precondition not(bound ?s ?m)\n");
  Diagnostic d = error_at(find(sm, f, "not(bound ?s ?m)"), "write (not ...)");
  d.fixit(find(sm, f, "not(bound ?s ?m)"), "(not (bound ?s ?m))");
  EXPECT_EQ(render_text(sm, d),
            "fix.pddl:2:17: error: write (not ...) [MD0003]\n"
            "    2 |   :precondition not(bound ?s ?m)\n"
            "      |                 ^~~~~~~~~~~~~~~~\n"
            "fix-it: replace 'not(bound ?s ?m)' with '(not (bound ?s ?m))'\n"
            "    2 |   :precondition (not (bound ?s ?m))\n"
            "      |                 ~~~~~~~~~~~~~~~~~~~\n");

  // An insertion on another line, and a removal; both are shown on their own lines.
  Diagnostic e = error_at(find(sm, f, "not"), "needs a requirement");
  SourceRange strips = find(sm, f, ":strips");
  e.fixit({f, strips.end, strips.end}, " :negative-preconditions");
  e.fixit(find(sm, f, "  :precondition "), "");
  EXPECT_EQ(render_text(sm, e),
            "fix.pddl:2:17: error: needs a requirement [MD0003]\n"
            "    2 |   :precondition not(bound ?s ?m)\n"
            "      |                 ^~~\n"
            "fix-it: insert ' :negative-preconditions'\n"
            "    1 | (:requirements :strips :negative-preconditions)\n"
            "      |                       ~~~~~~~~~~~~~~~~~~~~~~~~\n"
            "fix-it: remove '  :precondition '\n"
            "    2 | not(bound ?s ?m)\n"
            "      | ^\n");
}

TEST(RenderText, SeveralFixItsOnOneLineShareOneHeaderAndLine) {
  SourceManager sm;
  FileId f = sm.add_buffer("n.pddl", "  :precondition not(p ?x)\n");
  SourceRange n = find(sm, f, "not(p ?x)");
  Diagnostic d = error_at(n, "prefix not");
  d.fixit({f, n.begin, n.begin}, "(");
  d.fixit({f, n.begin + 3, n.begin + 3}, " ");
  d.fixit({f, n.end, n.end}, ")");
  d.fixit(find(sm, f, "?x"), "?y");
  EXPECT_EQ(render_text(sm, d),
            "n.pddl:1:17: error: prefix not [MD0003]\n"
            "    1 |   :precondition not(p ?x)\n"
            "      |                 ^~~~~~~~~\n"
            "fix-it: insert '(', ' ', ')' and replace '?x' with '?y'\n"
            "    1 |   :precondition (not (p ?y))\n"
            "      |                 ~   ~   ~~ ~\n");
}

TEST(RenderText, FixItAcrossLinesIsDescribedWithItsLocation) {
  SourceManager sm;
  FileId f = sm.add_buffer("f.pddl", "((on ?s)\n (free ?m))\n");
  Diagnostic d = error_at(find(sm, f, "((on ?s)\n (free ?m))"), "bare list");
  d.fixit(find(sm, f, "((on ?s)\n (free ?m))"), "(and (on ?s)\n (free ?m))");
  std::string out = render_text(sm, d);
  EXPECT_NE(out.find("f.pddl:1:1: fix-it: replace '((on ?s)\\n (free ?m))' with "
                     "'(and (on ?s)\\n (free ?m))'\n"),
            std::string::npos)
      << out;
}

TEST(RenderText, LongLinesShowAWindowAroundTheCaret) {
  SourceManager sm;
  std::string line = "(" + std::string(400, 'a') + " ?target " + std::string(400, 'b') + ")";
  FileId f = sm.add_buffer("long.pddl", line + "\n");
  std::string out = render_text(sm, error_at(find(sm, f, "?target"), "here"));
  std::size_t source_line = out.find("    1 | ");
  std::size_t caret_line = out.find("      | ", source_line);
  ASSERT_NE(caret_line, std::string::npos) << out;
  std::string shown = out.substr(source_line + 8, out.find('\n', source_line) - source_line - 8);
  std::string carets = out.substr(caret_line + 8, out.find('\n', caret_line) - caret_line - 8);
  EXPECT_LE(shown.size(), 160u + 6u);  // the window plus two "..."
  EXPECT_EQ(shown.substr(0, 3), "...");
  EXPECT_EQ(shown.substr(shown.size() - 3), "...");
  // The caret still points at the target.
  std::size_t caret = carets.find('^');
  ASSERT_NE(caret, std::string::npos);
  EXPECT_EQ(shown.substr(caret, 7), "?target");
  EXPECT_EQ(carets.substr(caret), "^~~~~~~");
}

TEST(RenderText, ColourOnlyWhenAsked) {
  SourceManager sm;
  FileId f = sm.add_buffer("c.pddl", std::string(kStir));
  Diagnostic d = error_at(find(sm, f, "?frame"), "msg");
  d.note("a note");
  d.fixit(find(sm, f, "?frame"), "axis");
  std::string plain = render_text(sm, d);
  EXPECT_EQ(plain.find('\x1b'), std::string::npos);
  TextOptions colour;
  colour.color = true;
  std::string coloured = render_text(sm, d, colour);
  EXPECT_NE(coloured.find("\x1b[1mc.pddl:3:29:\x1b[0m"), std::string::npos);
  EXPECT_NE(coloured.find("\x1b[1;31merror:\x1b[0m"), std::string::npos);
  EXPECT_NE(coloured.find("\x1b[1;32m^~~~~~\x1b[0m"), std::string::npos);
  EXPECT_NE(coloured.find("\x1b[1;32mfix-it:\x1b[0m"), std::string::npos);
  EXPECT_NE(coloured.find("\x1b[1;36mnote:\x1b[0m"), std::string::npos);
  d.severity = Severity::kWarning;
  EXPECT_NE(render_text(sm, d, colour).find("\x1b[1;35mwarning:\x1b[0m"), std::string::npos);
}

TEST(RenderText, SummaryLine) {
  EXPECT_EQ(summary_line(0, 0), "");
  EXPECT_EQ(summary_line(1, 0), "1 error generated.\n");
  EXPECT_EQ(summary_line(0, 2), "2 warnings generated.\n");
  EXPECT_EQ(summary_line(3, 1), "3 errors and 1 warning generated.\n");
}

TEST(RenderJson, FieldsAndPositions) {
  SourceManager sm;
  FileId f = sm.add_buffer("j.pddl", std::string(kStir));
  Diagnostic d = error_at(find(sm, f, "?frame"), "not a parameter");
  d.label(find(sm, f, "(?l ?p ?m)"), "declared here");
  d.note("without location");
  d.fixit(find(sm, f, "?frame"), "axis");
  Diagnostic w = error_at({}, "nowhere", DiagId::EmptyInput);
  w.severity = Severity::kWarning;
  std::vector<Diagnostic> all{d, w};
  auto doc = nlohmann::json::parse(render_json(sm, all, 4));
  EXPECT_EQ(doc["version"], 1);
  ASSERT_EQ(doc["diagnostics"].size(), 2u);
  const auto& j = doc["diagnostics"][0];
  EXPECT_EQ(j["code"], "MD0003");
  EXPECT_EQ(j["name"], "unexpected-token");
  EXPECT_EQ(j["group"], "syntax");
  EXPECT_EQ(j["severity"], "error");
  EXPECT_EQ(j["message"], "not a parameter");
  EXPECT_EQ(j["file"], "j.pddl");
  EXPECT_EQ(j["begin"], (nlohmann::json{{"line", 3}, {"column", 29}, {"offset", 86}}));
  EXPECT_EQ(j["end"], (nlohmann::json{{"line", 3}, {"column", 35}, {"offset", 92}}));
  EXPECT_EQ(j["labels"][0]["message"], "declared here");
  EXPECT_EQ(j["labels"][0]["begin"]["line"], 2);
  EXPECT_EQ(j["notes"][0]["message"], "without location");
  EXPECT_TRUE(j["notes"][0]["file"].is_null());
  EXPECT_EQ(j["fixits"][0]["replacement"], "axis");
  EXPECT_EQ(j["fixits"][0]["begin"]["column"], 29);
  EXPECT_TRUE(doc["diagnostics"][1]["begin"].is_null());
  EXPECT_EQ(doc["summary"], (nlohmann::json{{"errors", 1}, {"warnings", 1}, {"dropped", 4}}));
  // Keys come in a fixed order (stable output for diffs and golden tests).
  std::string text = render_json(sm, all, 4);
  EXPECT_LT(text.find("\"code\""), text.find("\"severity\""));
  EXPECT_LT(text.find("\"message\""), text.find("\"labels\""));
}

TEST(RenderJson, InvalidUtf8DoesNotThrow) {
  SourceManager sm;
  FileId f = sm.add_buffer("bad\xff.pddl", "\xff\xfe");
  std::vector<Diagnostic> all{error_at({f, 0, 1}, "byte \xff")};
  std::string out;
  ASSERT_NO_THROW(out = render_json(sm, all));
  EXPECT_TRUE(nlohmann::json::accept(out));
}

/// The JSON rendering as it was made before the direct writer: nlohmann's ordered DOM,
/// dumped with two-space indent and invalid UTF-8 replaced. The oracle of the byte-for-byte
/// test below (the schema's layout must not change with the writer).
std::string json_through_dom(const SourceManager& sm, const std::vector<Diagnostic>& all,
                             std::size_t dropped) {
  using Json = nlohmann::ordered_json;
  auto put_range = [&](Json& j, SourceRange r) {
    if (!r.valid()) {
      j["file"] = nullptr;
      j["begin"] = nullptr;
      j["end"] = nullptr;
      return;
    }
    const auto size = static_cast<std::uint32_t>(sm.text(r.file).size());
    r.begin = std::min(r.begin, size);
    r.end = std::clamp(r.end, r.begin, size);
    auto position = [&](std::uint32_t offset) {
      const source::LineCol lc = sm.line_col({r.file, offset});
      return Json{{"line", lc.line}, {"column", lc.column}, {"offset", offset}};
    };
    j["file"] = sm.name(r.file);
    j["begin"] = position(r.begin);
    j["end"] = position(r.end);
  };
  Json doc;
  doc["version"] = 1;
  doc["diagnostics"] = Json::array();
  std::size_t errors = 0, warnings = 0;
  for (const Diagnostic& d : all) {
    errors += d.severity == Severity::kError;
    warnings += d.severity == Severity::kWarning;
    Json j;
    j["code"] = code_string(d.id);
    j["name"] = flag_name(d.id);
    j["group"] = info(d.id).group;
    j["severity"] = severity_name(d.severity);
    j["message"] = d.message;
    put_range(j, d.range);
    j["labels"] = Json::array();
    for (const Label& l : d.labels) {
      Json x;
      put_range(x, l.range);
      x["message"] = l.message;
      j["labels"].push_back(std::move(x));
    }
    j["notes"] = Json::array();
    for (const Note& n : d.notes) {
      Json x;
      x["message"] = n.message;
      put_range(x, n.range);
      j["notes"].push_back(std::move(x));
    }
    j["fixits"] = Json::array();
    for (const FixIt& f : d.fixits) {
      Json x;
      put_range(x, f.range);
      x["replacement"] = f.replacement;
      j["fixits"].push_back(std::move(x));
    }
    doc["diagnostics"].push_back(std::move(j));
  }
  doc["summary"] = Json{{"errors", errors}, {"warnings", warnings}, {"dropped", dropped}};
  return doc.dump(2, ' ', false, Json::error_handler_t::replace) + '\n';
}

TEST(RenderJson, ByteForByteAsTheDomRendering) {
  SourceManager sm;
  EXPECT_EQ(render_json(sm, {}), json_through_dom(sm, {}, 0));
  // Every escape, control characters, valid multi-byte text, and every kind of invalid
  // UTF-8 (stray continuation, overlong, surrogate, beyond U+10FFFF, truncated at the end
  // and in the middle), in messages, replacements and file names.
  const std::vector<std::string> texts = {
      "plain",
      "quote \" backslash \\ slash /",
      std::string("\b\f\n\r\t \x01\x1f\x7f end"),
      std::string("nul \0 inside", 12),
      "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\xa4\x96",
      "stray \x80 continuation",
      "overlong \xc0\xaf and \xe0\x80\xaf",
      "surrogate \xed\xa0\x80",
      "beyond \xf4\x90\x80\x80",
      "cut at the end \xe2\x82",
      "cut \xe2\x82 in the middle",
      "\xff\xfe",
      "",
  };
  FileId f = sm.add_buffer("j\xe9.pddl", std::string(kStir) + "\xff tail\n");
  FileId g = sm.add_buffer("other.pddl", "(define (problem p))\n");
  std::vector<Diagnostic> all;
  for (std::size_t i = 0; i < texts.size(); ++i) {
    Diagnostic d = error_at(find(sm, f, "?frame"), texts[i]);
    if (i % 3 == 1) d.severity = Severity::kWarning;
    if (i % 3 == 2) d.range = {};
    if (i % 2 == 0) d.label(find(sm, f, "(?l ?p ?m)"), texts[(i + 1) % texts.size()]);
    if (i % 4 == 0) d.label({g, 0, 7}, texts[i]);
    if (i % 2 == 1) d.note(texts[(i + 2) % texts.size()]);
    if (i % 3 == 0) d.note(texts[i], {g, 8, 1000});  // clamped to the file
    if (i % 2 == 0) d.fixit(find(sm, f, "?frame"), texts[(i + 3) % texts.size()]);
    if (i % 5 == 0) d.fixit({f, 0, 0}, texts[i]);
    all.push_back(std::move(d));
    EXPECT_EQ(render_json(sm, all, i), json_through_dom(sm, all, i)) << "after text " << i;
  }
}

TEST(RenderSarif, RequiredStructureRulesAndResults) {
  SourceManager sm;
  FileId f = sm.add_buffer("dir with space/s.pddl", std::string(kStir));
  FileId in = sm.add_buffer("<stdin>", "(x)\n");
  Diagnostic d = error_at(find(sm, f, "?frame"), "not a parameter");
  d.label(find(sm, f, "(?l ?p ?m)"), "declared here");
  d.note("unlocated");
  d.fixit(find(sm, f, "?frame"), "axis");
  Diagnostic w = error_at({in, 1, 2}, "from stdin", DiagId::EmptyInput);
  w.severity = Severity::kWarning;
  std::vector<Diagnostic> all{d, w};
  auto log = nlohmann::json::parse(render_sarif(sm, all, {"0.1.0", ""}));
  testing::expect_valid_sarif(log);
  const auto& run = log["runs"][0];
  EXPECT_EQ(run["tool"]["driver"]["version"], "0.1.0");
  EXPECT_FALSE(run["tool"]["driver"].contains("informationUri"));
  EXPECT_EQ(run["tool"]["driver"]["rules"].size(), all_diagnostics().size());
  const auto& r = run["results"][0];
  EXPECT_EQ(r["ruleId"], "MD0003");
  EXPECT_EQ(run["tool"]["driver"]["rules"][r["ruleIndex"].get<std::size_t>()]["id"], "MD0003");
  EXPECT_EQ(r["level"], "error");
  const auto& loc = r["locations"][0]["physicalLocation"];
  EXPECT_EQ(loc["artifactLocation"]["uri"], "dir%20with%20space/s.pddl");
  EXPECT_EQ(loc["region"]["startLine"], 3);
  EXPECT_EQ(loc["region"]["startColumn"], 29);
  EXPECT_EQ(loc["region"]["endColumn"], 35);
  EXPECT_EQ(r["relatedLocations"][0]["message"]["text"], "declared here");
  EXPECT_EQ(r["properties"]["notes"][0], "unlocated");
  const auto& rep = r["fixes"][0]["artifactChanges"][0]["replacements"][0];
  EXPECT_EQ(rep["insertedContent"]["text"], "axis");
  EXPECT_EQ(rep["deletedRegion"]["byteLength"], 6);
  const auto& r2 = run["results"][1];
  EXPECT_EQ(r2["level"], "warning");
  EXPECT_FALSE(r2["locations"][0]["physicalLocation"]["artifactLocation"].contains("uri"));
}

TEST(RenderSarif, ColumnsCountCodePoints) {
  SourceManager sm;
  FileId f = sm.add_buffer("/abs/u.pddl", "(caf\xc3\xa9 ?x)\n");
  std::vector<Diagnostic> all{error_at(find(sm, f, "?x"), "m")};
  auto log = nlohmann::json::parse(render_sarif(sm, all));
  const auto& loc = log["runs"][0]["results"][0]["locations"][0]["physicalLocation"];
  EXPECT_EQ(loc["artifactLocation"]["uri"], "file:///abs/u.pddl");
  EXPECT_EQ(loc["region"]["startColumn"], 7);  // byte column 8
  EXPECT_EQ(loc["region"]["byteOffset"], 7);
}

TEST(FixIts, AppliesNonOverlappingEditsInOffsetOrder) {
  SourceManager sm;
  FileId f = sm.add_buffer("a.pddl", "(:requirements :strips)\n:precondition not(p)\n");
  Diagnostic late = error_at(find(sm, f, "not(p)"), "prefix not");
  late.fixit(find(sm, f, "not(p)"), "(not (p))");
  Diagnostic early = error_at(find(sm, f, ":strips"), "requirement");
  SourceRange strips = find(sm, f, ":strips");
  early.fixit({f, strips.end, strips.end}, " :negative-preconditions");
  // The same insertion proposed twice is made once.
  Diagnostic again = early;
  std::vector<Diagnostic> all{late, early, again};
  FixResult r = apply_fixits(sm, f, all);
  EXPECT_EQ(r.text, "(:requirements :strips :negative-preconditions)\n:precondition (not (p))\n");
  ASSERT_EQ(r.applied.size(), 2u);
  EXPECT_EQ(r.applied[0].inserted, " :negative-preconditions");
  EXPECT_EQ(r.applied[1].removed, "not(p)");
  EXPECT_TRUE(r.skipped.empty());
  EXPECT_EQ(describe_fix(sm, r.applied[1]),
            "a.pddl:2:15: replaced 'not(p)' with '(not (p))' [MD0003]");
  EXPECT_EQ(describe_fix(sm, r.applied[0]),
            "a.pddl:1:23: inserted ' :negative-preconditions' [MD0003]");
}

TEST(FixIts, OverlapsSkipTheWholeLaterDiagnostic) {
  SourceManager sm;
  FileId f = sm.add_buffer("a.pddl", "abcdef");
  FileId other = sm.add_buffer("b.pddl", "zzz");
  Diagnostic first = error_at({f, 1, 3}, "first");
  first.fixit({f, 1, 3}, "X");
  Diagnostic second = error_at({f, 2, 4}, "second");
  second.fixit({f, 5, 5}, "tail");  // fine on its own...
  second.fixit({f, 2, 4}, "Y");     // ...but this one overlaps `first`
  Diagnostic insert_inside = error_at({f, 2, 2}, "inside");
  insert_inside.fixit({f, 2, 2}, "I");
  Diagnostic touching = error_at({f, 3, 3}, "touching");
  touching.fixit({f, 3, 3}, "T");
  Diagnostic two_inserts = error_at({f, 3, 3}, "same point");
  two_inserts.fixit({f, 3, 3}, "U");
  Diagnostic outside = error_at({f, 0, 0}, "outside");
  outside.fixit({f, 4, 99}, "");
  Diagnostic elsewhere = error_at({other, 0, 1}, "other file");
  elsewhere.fixit({other, 0, 1}, "Q");
  std::vector<Diagnostic> all{first,       second,  insert_inside, touching,
                              two_inserts, outside, elsewhere};
  FixResult r = apply_fixits(sm, f, all);
  EXPECT_EQ(r.text, "aXTdef");
  ASSERT_EQ(r.skipped.size(), 4u);
  EXPECT_EQ(r.skipped[0].reason, "it overlaps a fix-it of an earlier diagnostic");
  EXPECT_EQ(r.skipped[0].range, (SourceRange{f, 5, 5}));
  EXPECT_EQ(r.skipped[3].reason, "its range lies outside the file");
  FixResult none = apply_fixits(sm, other, {});
  EXPECT_FALSE(none.changed());
  EXPECT_EQ(none.text, "zzz");
}

TEST(FixIts, InsertionBeforeAReplacementAtTheSameOffset) {
  SourceManager sm;
  FileId f = sm.add_buffer("a.pddl", "(p)");
  Diagnostic d = error_at({f, 0, 3}, "x");
  d.fixit({f, 1, 2}, "q");
  d.fixit({f, 1, 1}, "not ");
  std::vector<Diagnostic> all{d};
  EXPECT_EQ(apply_fixits(sm, f, all).text, "(not q)");
}

// A fuzzer's timeout: thousands of errors on one long line laid the whole line out for each
// of them (quadratic). Now the layout is kept for the next diagnostic on the same line and
// only the shown window is visited: 3,000 errors on a 100,000-character line take a few ms
// (before: tens of seconds). The bound leaves a wide margin for sanitizers and a busy machine.
TEST(RenderText, ManyErrorsOnOneLongLineRenderInLinearTime) {
  SourceManager sm;
  std::string line;
  for (int i = 0; i < 25000; ++i) line += "(p ";
  line += "\n";
  FileId f = sm.add_buffer("long.pddl", line);
  std::vector<Diagnostic> diags;
  for (std::uint32_t k = 0; k < 3000; ++k) {
    const std::uint32_t at = k * 25;  // spread over the line
    diags.push_back(error_at({f, at, at + 2}, "unexpected '('"));
  }
  const std::clock_t start = std::clock();
  const std::string out = render_text(sm, diags);
  const double cpu_s = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  EXPECT_LT(cpu_s, 2.0);
  // The output is what one render per diagnostic gives, windowed to max_line_width.
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 3000 * 3);
  EXPECT_EQ(out.substr(out.find('\n') + 1, 19), std::string("    1 | (p (p (p (p"));
  const std::string one = render_text(sm, diags[1500]);
  EXPECT_NE(out.find(one), std::string::npos);
}

}  // namespace
}  // namespace mdesc::diag
