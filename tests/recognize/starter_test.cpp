// The starter files of `mdesc init` (mdesc/recognize/starter.hpp), in process: they load
// without a warning, are in the canonical layout, and the trace replays on the world.
// (tests/cli/init_test.cpp writes them with the binary and lints, grounds and scores them.)

#include "mdesc/recognize/starter.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/diag/render.hpp"
#include "mdesc/recognize/engine.hpp"
#include "mdesc/recognize/load.hpp"
#include "mdesc/recognize/replay.hpp"
#include "mdesc/syntax/format.hpp"
#include "support/files.hpp"

namespace mdesc::recognize {
namespace {

namespace fs = std::filesystem;

TEST(RecognizeStarter, TheThreeFilesInOrder) {
  const auto files = starter_files();
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].name, "starter.pddl");
  EXPECT_EQ(files[1].name, "starter.world.json");
  EXPECT_EQ(files[2].name, "starter.trace.ndjson");
  // The trace names the world beside it.
  EXPECT_NE(files[2].text.find(R"("world":"starter.world.json")"), std::string::npos);
}

TEST(RecognizeStarter, LoadsWithoutAWarningAndIsLaidOutCanonically) {
  const auto files = starter_files();
  diag::DiagnosticEngine diags;
  LoadOptions options;
  options.hygiene = true;
  const LoadResult r =
      load_task({files[0].name, files[1].name, "", files[0].text, files[1].text}, diags, options);
  ASSERT_TRUE(r.ok()) << diag::render_text(r.task->sm, diags.diagnostics());
  EXPECT_TRUE(diags.diagnostics().empty()) << diag::render_text(r.task->sm, diags.diagnostics());
  EXPECT_EQ(syntax::format_pddl(files[0].text), files[0].text);
}

TEST(RecognizeStarter, TheTraceReplaysAndFavoursThePick) {
  const auto files = starter_files();
  diag::DiagnosticEngine diags;
  LoadResult r = load_task({files[0].name, files[1].name, "", files[0].text, files[1].text}, diags);
  ASSERT_TRUE(r.ok());
  const fs::path dir = fs::temp_directory_path() / ("mdesc-starter-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path trace = dir / files[2].name;
  ASSERT_TRUE(testing::write_text(trace, files[2].text));
  Engine engine(*r.task->task, *r.task->model, {});
  TraceListener nothing;
  const ReplayOutcome out = replay_trace(engine, trace.string(), {}, nothing);
  fs::remove_all(dir);
  ASSERT_FALSE(out.error) << out.error->to_string();
  ASSERT_FALSE(engine.scores().empty());
  std::size_t best = 0;
  for (std::size_t k = 1; k < engine.scores().size(); ++k)
    if (engine.scores()[k].p > engine.scores()[best].p) best = k;
  EXPECT_EQ(engine.name(best), "pick block1 table1 arm");
}

}  // namespace
}  // namespace mdesc::recognize
