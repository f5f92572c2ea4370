// The test machinery must itself fail when it should: these tests feed it wrong cases.

#include <gtest/gtest.h>

#include "support/diff.hpp"
#include "support/process.hpp"
#include "support/verify.hpp"

namespace mdesc::testing {
namespace {

using diag::DiagId;
using diag::Diagnostic;
using diag::Severity;

Diagnostic at(source::FileId f, std::uint32_t begin, std::uint32_t end, Severity s,
              std::string message, DiagId id = DiagId::UnexpectedToken) {
  Diagnostic d;
  d.id = id;
  d.severity = s;
  d.range = {f, begin, end};
  d.message = std::move(message);
  return d;
}

constexpr std::string_view kInput =
    "; expect: error@+1 {{not a parameter}}\n"   // line 1
    "(p ?frame)\n"                               // line 2 (offset 39)
    "(q) ; expect: warning {{unused}}\n"         // line 3 (offset 50)
    "; expect: note@-2:4 {{declared here}}\n"    // line 4
    "; expect: error[MD0005]@* {{anywhere}}\n";  // line 5

std::uint32_t offset_of(std::string_view needle) {
  return static_cast<std::uint32_t>(kInput.find(needle));
}

TEST(Verify, EveryExpectationMetAndEveryDiagnosticExpected) {
  source::SourceManager sm;
  source::FileId f = sm.add_buffer("v.pddl", std::string(kInput));
  std::vector<Diagnostic> diags;
  diags.push_back(at(f, offset_of("?frame"), offset_of("?frame") + 6, Severity::kError,
                     "'?frame' is not a parameter"));
  diags.back().label({f, offset_of("(p ?frame)") + 3, offset_of("(p ?frame)") + 4},
                     "declared here");
  diags.push_back(
      at(f, offset_of("(q)"), offset_of("(q)") + 3, Severity::kWarning, "unused predicate"));
  diags.push_back(
      at(source::kNoFile, 0, 0, Severity::kError, "anywhere at all", DiagId::EmptyInput));
  std::vector<source::FileId> files{f};
  EXPECT_EQ(verify_diagnostics(sm, files, diags), "");
}

TEST(Verify, ReportsBothSidesOfAMismatch) {
  source::SourceManager sm;
  source::FileId f = sm.add_buffer("v.pddl", std::string(kInput));
  std::vector<Diagnostic> diags;
  // Right text, wrong line; the note is missing; the @* one has the wrong code.
  diags.push_back(
      at(f, offset_of("(q)"), offset_of("(q)") + 3, Severity::kError, "not a parameter"));
  diags.push_back(at(f, offset_of("(q)"), offset_of("(q)") + 3, Severity::kWarning, "unused"));
  diags.push_back(at(f, 0, 0, Severity::kError, "anywhere", DiagId::UnexpectedToken));
  std::vector<source::FileId> files{f};
  std::string report = verify_diagnostics(sm, files, diags);
  EXPECT_NE(report.find("expected but not seen:\n"
                        "  v.pddl:2: error {{not a parameter}} (directive on line 1)\n"
                        "  v.pddl:2:4: note {{declared here}} (directive on line 4)\n"
                        "  v.pddl:*: error[MD0005] {{anywhere}} (directive on line 5)\n"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("seen but not expected:\n"
                        "  v.pddl:3:1: error: not a parameter [MD0003]\n"
                        "  v.pddl:1:1: error: anywhere [MD0003]\n"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("all diagnostics:\nv.pddl:3:1: error: not a parameter [MD0003]\n"),
            std::string::npos)
      << report;
}

TEST(Verify, ColumnAndSeverityMustMatch) {
  source::SourceManager sm;
  source::FileId f = sm.add_buffer("c.pddl", "(p ?x) ; expect: error@+0:4 {{bad}}\n");
  std::vector<source::FileId> files{f};
  std::vector<Diagnostic> wrong_column{at(f, 0, 2, Severity::kError, "bad")};
  EXPECT_NE(verify_diagnostics(sm, files, wrong_column), "");
  std::vector<Diagnostic> wrong_kind{at(f, 3, 5, Severity::kWarning, "bad")};
  EXPECT_NE(verify_diagnostics(sm, files, wrong_kind), "");
  std::vector<Diagnostic> right{at(f, 3, 5, Severity::kError, "very bad")};
  EXPECT_EQ(verify_diagnostics(sm, files, right), "");
}

TEST(Verify, MalformedDirectivesAndMissingExpectationsFail) {
  source::SourceManager sm;
  std::vector<Diagnostic> none;
  auto check = [&](std::string text, std::string_view problem) {
    source::FileId f = sm.add_buffer("m.pddl", std::move(text));
    std::vector<source::FileId> files{f};
    std::string report = verify_diagnostics(sm, files, none);
    EXPECT_NE(report.find(problem), std::string::npos) << report;
  };
  check("; expect: eror@+1 {{x}}\n(x)\n",
        "m.pddl:1: malformed expectation: expected error, warning or note");
  check("; expect: error@+1 {{x\n(x)\n", "'{{' without '}}'");
  check("; expect: error@-3 {{x}}\n", "before the start of the file");
  check("; expect: error[MD9999] {{x}}\n", "unknown code 'MD9999'");
  check("; expected: error {{x}}\n", "write 'expect:' or 'expect-no-diagnostics'");
  check("; expect: error@+1\n", "expected '{{text}}'");
  check("(define (domain d))\n", "no expectations");
  check("; expect-no-diagnostics\n; expect: error {{x}}\n",
        "'expect-no-diagnostics' together with expectations");
  source::FileId clean = sm.add_buffer("ok.pddl", "; expect-no-diagnostics\n(define (domain d))\n");
  std::vector<source::FileId> files{clean};
  EXPECT_EQ(verify_diagnostics(sm, files, none), "");
  std::vector<Diagnostic> one{at(clean, 0, 1, Severity::kWarning, "surprise")};
  EXPECT_NE(verify_diagnostics(sm, files, one).find("seen but not expected"), std::string::npos);
}

TEST(Verify, SeveralTextsInOneDirectiveAndUnlocatedNotes) {
  source::SourceManager sm;
  source::FileId f = sm.add_buffer("n.pddl",
                                   "; expect: error@+1 {{first}} {{second}}\n"
                                   "(x) ; expect: note {{parameters are}}\n");
  std::vector<Diagnostic> diags{at(f, 40, 43, Severity::kError, "first"),
                                at(f, 40, 43, Severity::kError, "second")};
  diags.back().note("parameters are ?a ?b");
  std::vector<source::FileId> files{f};
  EXPECT_EQ(verify_diagnostics(sm, files, diags), "");
}

TEST(Diff, ShowsChangedLinesWithContextAndInvisibleDifferences) {
  EXPECT_EQ(line_diff("a\nb\n", "a\nb\n"), "");
  EXPECT_EQ(line_diff("a\nb\nc\n", "a\nB\nc\n"),
            "--- expected\n+++ actual\n@@ expected line 1 @@\n a\n-b\n+B\n c\n");
  EXPECT_EQ(line_diff("x\n", "x"),
            "--- expected\n+++ actual\n@@ expected line 1 @@\n-x\n+x<no newline at end>\n");
  EXPECT_NE(line_diff("x\n", "x \n").find("+x <trailing space>"), std::string::npos);
  EXPECT_NE(line_diff("x\n", "x\r\n").find("+x\\r"), std::string::npos);
  std::string a, b;
  for (int i = 0; i < 20; ++i) a += std::to_string(i) + "\n";
  b = a;
  b.replace(b.find("15\n"), 3, "fifteen\n");
  b.replace(b.find("2\n"), 2, "two\n");
  EXPECT_EQ(line_diff(a, b),
            "--- expected\n+++ actual\n@@ expected line 1 @@\n 0\n 1\n-2\n+two\n 3\n 4\n 5\n"
            "@@ expected line 13 @@\n 12\n 13\n 14\n-15\n+fifteen\n 16\n 17\n 18\n");
}

TEST(Process, SplitWords) {
  EXPECT_EQ(split_words("lint  domains/k.pddl --format json\n"),
            (std::vector<std::string>{"lint", "domains/k.pddl", "--format", "json"}));
  EXPECT_EQ(split_words(R"(a 'b c' "d \"e\"" f\ g '')"),
            (std::vector<std::string>{"a", "b c", "d \"e\"", "f g", ""}));
}

TEST(Process, CapturesOutputsExitCodeAndStdin) {
  ProcessOptions o;
  o.stdin_text = "from stdin";
  o.env["MDESC_TEST_VAR"] = "v";
  o.cwd = "/tmp";
  auto r = run_process(
      {"/bin/sh", "-c", "cat; echo \" $MDESC_TEST_VAR $(pwd)\"; echo err >&2; exit 3"}, o);
  EXPECT_EQ(r.out, "from stdin v /tmp\n");
  EXPECT_EQ(r.err, "err\n");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.signal, 0);
  ProcessOptions quick;
  quick.timeout = std::chrono::milliseconds(200);
  auto slow = run_process({"/bin/sh", "-c", "sleep 5"}, quick);
  EXPECT_TRUE(slow.timed_out);
  auto missing = run_process({"/nonexistent/program"}, {});
  EXPECT_EQ(missing.exit_code, 127);
}

}  // namespace
}  // namespace mdesc::testing
