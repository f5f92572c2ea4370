#include "mdesc/trace/diagnose.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "mdesc/diag/render.hpp"

namespace mdesc::trace {
namespace {

TEST(TraceDiagnose, StreamedErrorShowsItsLineAndCaretWithTheRealLineNumber) {
  std::string text = "{\"mdesc_trace\": 1}\n";
  for (int i = 0; i < 1000; ++i) text += "{\"t\": " + std::to_string(i) + ", \"label\": null}\n";
  text += "{\"t\": 1000, \"lable\": null}\n";
  std::istringstream in(text);
  auto reader = make_reader(in, TraceFormat::kNdjson);
  TraceRecord r;
  ReadStatus st;
  while ((st = reader->next(r)) == ReadStatus::kRecord) {
  }
  ASSERT_EQ(st, ReadStatus::kError);
  const TraceProblem& e = reader->error();
  EXPECT_EQ(e.line, 1002u);
  EXPECT_EQ(e.text, "{\"t\": 1000, \"lable\": null}");  // the line kept, not the trace
  source::SourceManager sm;
  diag::DiagnosticEngine engine;
  report_streamed(engine, sm, "<stdin>", e);
  ASSERT_EQ(engine.diagnostics().size(), 1u);
  EXPECT_EQ(engine.diagnostics()[0].id, diag::DiagId::TraceBadRecord);
  const std::string shown = diag::render_text(sm, engine.diagnostics());
  EXPECT_TRUE(shown.starts_with("<stdin>:1002:13: error: unknown key \"lable\"")) << shown;
  EXPECT_NE(shown.find("[MD0700]\n 1002 | {\"t\": 1000, \"lable\": null}\n"), std::string::npos)
      << shown;
  EXPECT_NE(shown.find("\n      |             ^~~~~~~"), std::string::npos) << shown;
}

TEST(TraceDiagnose, WholeTraceAndStreamedExcerptRenderAlike) {
  const std::string text = "{\"t\": 0}\n{\"t\": 1}\n{\"t\": 2, \"position\": \"x\"}\n";
  const TraceProblem p{diag::DiagId::TraceBadRecord, 3, 10, "msg"};
  source::SourceManager whole_sm, part_sm;
  diag::DiagnosticEngine whole, part;
  report(whole, whole_sm, whole_sm.add_buffer("a.ndjson", text), p);
  report_streamed(part, part_sm, "a.ndjson", p, "{\"t\": 2, \"position\": \"x\"}");
  EXPECT_EQ(diag::render_text(whole_sm, whole.diagnostics()),
            diag::render_text(part_sm, part.diagnostics()));
  EXPECT_NE(
      diag::render_text(part_sm, part.diagnostics()).find("a.ndjson:3:10: error: msg [MD0700]"),
      std::string::npos);
}

}  // namespace
}  // namespace mdesc::trace
