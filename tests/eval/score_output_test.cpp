// eval::ScoreWriter, the output of `mdesc score`: per sample (text, NDJSON, CSV), the
// summary's segments and the commit lines, fed by an engine as the replay feeds it.
#include "mdesc/eval/score_output.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "mdesc/ground/limits.hpp"
#include "recognize/kitchen.hpp"

namespace mdesc::eval {
namespace {

using recognize::Kitchen;

/// The text formatted so far.
std::string text(const fmt::memory_buffer& b) { return std::string(b.data(), b.size()); }

/// A kitchen engine, and a writer of `options` into `out`.
struct Scoring {
  explicit Scoring(ScoreOutputOptions options, std::string trace = "a", bool many = false)
      : engine(k.engine()), writer(options, std::move(trace), many, options.top, out) {}
  /// Steps the engine down over the sponge at time t and tells the writer of it.
  void sample(double t) {
    engine.step(recognize::moving(t, {0.55, 0.25, 0.25 - t * 0.1}, {0, 0, -0.1}));
    trace::TraceRecord r;
    r.t = t;
    r.has_sample = true;
    writer.on_sample(engine, r);
  }
  std::string printed() const { return text(out); }

  Kitchen k;
  recognize::Engine engine;
  fmt::memory_buffer out;
  ScoreWriter writer;
};

TEST(EvalScoreOutput, CsvHeaderHasATraceColumnOnlyForSeveralTraces) {
  EXPECT_EQ(score_csv_header(false, false, 1), "kind,t,intention,p,feasible,action1,cost1,p1\n");
  EXPECT_EQ(score_csv_header(false, true, 0), "trace,kind,t,intention,p,feasible\n");
  EXPECT_EQ(score_csv_header(true, false, 3), "kind,start,end,intention,p_max,samples,feasible\n");
}

TEST(EvalScoreOutput, CsvColumnsAreTopOrEveryReachableAction) {
  Kitchen k;
  EXPECT_EQ(*score_csv_columns(2, false, {&*k.task}), 2u);
  EXPECT_EQ(*score_csv_columns(0, true, {&*k.task}), 0u);  // the summary has no ranking
  const std::size_t all = *score_csv_columns(0, false, {&*k.task, &*k.task});
  EXPECT_EQ(all, ground::Grounder(*k.task).reachable().size());
  EXPECT_GT(all, 3u);  // more than the three feasible now
}

TEST(EvalScoreOutput, CsvColumnsPastTheGroundingLimitAreAFailureWithAHint) {
  Kitchen k;
  ground::set_max_work(1);
  const auto columns = score_csv_columns(0, false, {&*k.task});
  ground::set_max_work(0);
  ASSERT_FALSE(columns);
  EXPECT_EQ(columns.error().id, diag::DiagId::GroundingLimit);
  ASSERT_EQ(columns.error().notes.size(), 1u);
  EXPECT_EQ(columns.error().notes[0].message, "give --top N for a CSV of N ranked actions");
  EXPECT_TRUE(*score_csv_columns(4, false, {&*k.task}) == 4u);  // --top N grounds nothing
}

TEST(EvalScoreOutput, NdjsonRanksTheTopActionsOfEachSample) {
  Scoring s({ScoreFormat::kNdjson, false, 2}, "a.ndjson", true);
  s.sample(0);
  const auto line = nlohmann::json::parse(s.printed());
  EXPECT_EQ(line["trace"], "a.ndjson");
  EXPECT_EQ(line["t"], 0);
  ASSERT_EQ(line["ranking"].size(), 2u);
  EXPECT_EQ(line["ranking"][0]["action"], "pick sponge1 table1 jaco");
  EXPECT_GE(line["ranking"][0]["p"].get<double>(), line["ranking"][1]["p"].get<double>());
}

TEST(EvalScoreOutput, CsvRowsFillEveryColumnOfTheHeader) {
  Scoring s({ScoreFormat::kCsv, false, 5});
  s.sample(0);
  const std::string row = s.printed();
  // 5 fields, then 5 triples: three feasible actions and two empty triples.
  EXPECT_EQ(std::count(row.begin(), row.end(), ','), 4 + 15);
  EXPECT_EQ(row.rfind("sample,0,", 0), 0u);
  EXPECT_NE(row.find(",,,,,,\n"), std::string::npos);
}

TEST(EvalScoreOutput, TextHasOneHeaderAndALinePerSample) {
  Scoring s({ScoreFormat::kText, false, 3});
  for (int i = 0; i < 3; ++i) s.sample(i * 0.01);
  const std::string t = s.printed();
  EXPECT_EQ(std::count(t.begin(), t.end(), '\n'), 4);
  EXPECT_NE(t.find("runner-up"), std::string::npos);
  EXPECT_EQ(t.find("runner-up"), t.rfind("runner-up"));
}

TEST(EvalScoreOutput, SummaryIsOneSegmentPerStableIntention) {
  Scoring s({ScoreFormat::kNdjson, true, 3});
  for (int i = 0; i < 30; ++i) s.sample(i * 0.01);
  s.writer.on_end(s.engine);
  std::vector<nlohmann::json> segments;
  std::istringstream lines(s.printed());
  for (std::string line; std::getline(lines, line);)
    segments.push_back(nlohmann::json::parse(line));
  ASSERT_GE(segments.size(), 2u);  // uncertain first, then the sponge
  EXPECT_TRUE(segments.front()["intention"].is_null());
  EXPECT_EQ(segments.back()["intention"], "pick sponge1 table1 jaco");
  EXPECT_EQ(segments.back()["end"], 0.29);
  std::size_t samples = 0;
  for (const auto& seg : segments) samples += seg["samples"].get<std::size_t>();
  EXPECT_EQ(samples, 30u);
}

TEST(EvalScoreOutput, AnEventThatCommitsNothingIsUnresolved) {
  Kitchen k;
  auto engine = k.engine();
  fmt::memory_buffer ndjson, text_out;
  trace::TraceRecord r;
  r.t = 1.5;
  ScoreWriter({ScoreFormat::kNdjson, false, 3}, "a", false, 3, ndjson)
      .on_commit(engine, r, trace::EventKind::kGrasp, std::nullopt);
  EXPECT_EQ(text(ndjson), "{\"t\":1.5,\"event\":\"grasp\",\"unresolved\":true}\n");
  ScoreWriter({ScoreFormat::kText, false, 3}, "a", false, 3, text_out)
      .on_commit(engine, r, std::nullopt, std::nullopt);
  EXPECT_NE(text(text_out).find("unresolved"), std::string::npos);
}

}  // namespace
}  // namespace mdesc::eval
