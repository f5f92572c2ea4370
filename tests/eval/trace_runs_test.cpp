// The traces of score and eval run by the eval library (mdesc/eval/trace_runs.hpp): the text
// handed back in trace order is the same on several threads as on one, and a trace that
// cannot be replayed has its rendered error and exit status 2 in its place.

#include "mdesc/eval/trace_runs.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "mdesc/recognize/load_report.hpp"
#include "support/files.hpp"
#include "support/paths.hpp"

namespace mdesc::eval {
namespace {

namespace fs = std::filesystem;

/// What the callback was told, as the CLI would print it.
struct Told {
  std::string out, err;
  std::vector<int> codes;  ///< one per trace end (the streamed pieces have no error and 0)
};

TraceEmit into(Told& told) {
  return [&told](std::string_view out, std::string_view err, int code) {
    told.out += out;
    told.err += err;
    told.codes.push_back(code);
    return true;
  };
}

class EvalTraceRuns : public ::testing::Test {
 protected:
  void SetUp() override {
    const fs::path root = testing::source_dir();
    recognize::ReportedLoad r =
        recognize::load_reported({(root / "domains" / "kitchen.pddl").string(),
                                  (root / "examples" / "kitchen" / "kitchen.world.json").string(),
                                  {},
                                  {},
                                  {}},
                                 {}, {});
    ASSERT_TRUE(r.task) << r.message << r.diagnostics;
    task_ = std::move(r.task);
    for (const char* name : {"pick-place-bottle-op1", "pick-place-cup-op1", "pick-place-cup-op2",
                             "pick-place-bottle-op2"})
      traces_.push_back(
          {(root / "examples" / "kitchen" / "study" / (std::string(name) + ".trace.ndjson"))
               .string(),
           task_.get()});
    bad_ = fs::temp_directory_path() / ("mdesc-trace-runs-" + std::to_string(::getpid()));
    fs::create_directories(bad_);
    ASSERT_TRUE(testing::write_text(bad_ / "bad.trace.ndjson", "{\"mdesc_trace\":1}\nnot json\n"));
  }
  void TearDown() override { fs::remove_all(bad_); }

  /// The traces with a broken one second.
  std::vector<TraceJob> with_a_bad_trace() const {
    std::vector<TraceJob> jobs = traces_;
    jobs.insert(jobs.begin() + 1, {(bad_ / "bad.trace.ndjson").string(), task_.get()});
    return jobs;
  }

  std::unique_ptr<recognize::LoadedTask> task_;
  std::vector<TraceJob> traces_;
  fs::path bad_;
};

TEST_F(EvalTraceRuns, ScoreOutputOnSeveralThreadsIsTheOutputOnOne) {
  Told one, four;
  ScoreRunOptions options;
  score_traces(traces_, options, into(one));
  options.jobs = 4;
  score_traces(traces_, options, into(four));
  EXPECT_FALSE(one.out.empty());
  EXPECT_EQ(four.out, one.out);
  EXPECT_EQ(four.err, "");
  EXPECT_EQ(four.codes, std::vector<int>(traces_.size(), 0));
  // Several traces: each names its trace, in the order given.
  const auto first = one.out.find("pick-place-bottle-op1");
  const auto last = one.out.find("pick-place-bottle-op2");
  ASSERT_NE(first, std::string::npos);
  ASSERT_NE(last, std::string::npos);
  EXPECT_LT(first, last);
}

TEST_F(EvalTraceRuns, ScoreHandsABadTracesErrorAndStatusInItsPlace) {
  for (unsigned jobs : {1u, 3u}) {
    Told told;
    ScoreRunOptions options;
    options.jobs = jobs;
    std::vector<int> ends;
    score_traces(with_a_bad_trace(), options,
                 [&](std::string_view out, std::string_view err, int code) {
                   told.out += out;
                   if (!err.empty()) ends.push_back(code);
                   told.err += err;
                   return true;
                 });
    EXPECT_EQ(ends, std::vector<int>{kTraceInputError}) << "jobs " << jobs;
    EXPECT_NE(told.err.find("bad.trace.ndjson:2"), std::string::npos) << told.err;
    EXPECT_NE(told.out.find("pick-place-bottle-op2"), std::string::npos);  // the rest ran
  }
}

TEST_F(EvalTraceRuns, EvalMetricsDoNotDependOnTheThreads) {
  const auto made = make_runs("bayes", {}, {});
  ASSERT_TRUE(made && made->size() == 1u);
  const std::vector<RunConfig>& runs = *made;
  Told one, four;
  EvalRunOptions options;
  const auto a = evaluate_traces(traces_, runs, options, into(one));
  options.jobs = 4;
  const auto b = evaluate_traces(traces_, runs, options, into(four));
  ASSERT_EQ(a.size(), traces_.size());
  ASSERT_EQ(b.size(), traces_.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(b[i].trace, traces_[i].path);
    EXPECT_GT(a[i].metrics[0].samples, 0u);
    EXPECT_EQ(b[i].metrics[0].samples, a[i].metrics[0].samples);
    EXPECT_EQ(b[i].metrics[0].top_tied, a[i].metrics[0].top_tied);
  }
  EXPECT_EQ(four.codes, std::vector<int>(traces_.size(), 0));
  EXPECT_EQ(one.err + four.err, "");
}

TEST_F(EvalTraceRuns, EvalHandsEachTracesErrorAndStatusInOrder) {
  const std::vector<RunConfig> runs = *make_runs("bayes", {}, {});
  Told told;
  EvalRunOptions options;
  options.jobs = 3;
  evaluate_traces(with_a_bad_trace(), runs, options, into(told));
  EXPECT_EQ(told.codes, (std::vector<int>{0, kTraceInputError, 0, 0, 0}));
  EXPECT_NE(told.err.find("bad.trace.ndjson:2"), std::string::npos) << told.err;
  EXPECT_EQ(told.out, "");
}

TEST(EvalTaskSet, ATraceWithoutAWorldSaysSoAndAWorldIsLoadedOnce) {
  const fs::path root = testing::source_dir();
  recognize::TaskSet tasks({(root / "domains" / "kitchen.pddl").string(), "", "", {}, {}}, {});
  std::string message, diagnostics;
  EXPECT_EQ(tasks.for_trace("-", message, diagnostics), nullptr);
  EXPECT_NE(message.find("give WORLD"), std::string::npos) << message;
  // With WORLD given, every trace shares the one task loaded for it.
  recognize::TaskSet given({(root / "domains" / "kitchen.pddl").string(),
                            (root / "examples" / "kitchen" / "kitchen.world.json").string(),
                            "",
                            {},
                            {}},
                           {});
  const auto* first = given.for_trace("one.trace.ndjson", message, diagnostics);
  ASSERT_NE(first, nullptr) << message << diagnostics;
  EXPECT_EQ(given.for_trace("two.trace.ndjson", message, diagnostics), first);
}

}  // namespace
}  // namespace mdesc::eval
