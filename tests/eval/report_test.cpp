// The eval report in the library: parameter sweeps, the JSON file format both ways (a round
// trip repeats the bytes; hand edits are refused), merging, and the tables.

#include "mdesc/eval/report.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace mdesc::eval {
namespace {

/// The message of `result`'s failure, which must be of kind `id`; "" (and a test failure) when
/// it succeeded.
template <class Result>
std::string failure_of(const Result& result, diag::DiagId id) {
  if (result) {
    ADD_FAILURE() << "expected a failure of kind " << diag::code_string(id);
    return "";
  }
  EXPECT_EQ(result.error().id, id) << result.error().message;
  return result.error().message;
}

constexpr diag::DiagId kOption = diag::DiagId::BadOptionValue;
constexpr diag::DiagId kDataFile = diag::DiagId::BadDataFile;

// ---------------------------------------------------------------- sweeps

TEST(EvalSweep, AnAxisIsANameAndItsValues) {
  auto axis = parse_axis("beta=4,8,16");
  ASSERT_TRUE(axis) << axis.error().message;
  EXPECT_EQ(axis->def->name, "beta");
  EXPECT_EQ(axis->values, (std::vector<double>{4, 8, 16}));
  const std::string unknown = failure_of(parse_axis("betta=1"), kOption);
  EXPECT_NE(unknown.find("--param 'betta=1': expected NAME=V1,V2,... with NAME one of beta"),
            std::string::npos)
      << unknown;
  EXPECT_NE(failure_of(parse_axis("beta"), kOption), "");
  EXPECT_EQ(failure_of(parse_axis("tau=0,1"), kOption), "--param tau: '0' is not a valid value");
  EXPECT_EQ(failure_of(parse_axis("beta=4,,8"), kOption), "--param beta: '' is not a valid value");
  EXPECT_EQ(failure_of(parse_axis("beta="), kOption), "--param beta: no values");
  EXPECT_EQ(failure_of(parse_axes({"beta=4", "tau=1", "beta=8"}), kOption),
            "--param beta is given twice");
}

TEST(EvalSweep, RunsAreEveryCombinationTheFirstAxisSlowest) {
  auto axes = parse_axes({"beta=4,16", "tau=0.25,1"});
  ASSERT_TRUE(axes) << axes.error().message;
  recognize::EngineOptions base;
  const auto made = make_runs("all", base, *axes);
  ASSERT_TRUE(made) << made.error().message;
  const std::vector<RunConfig>& runs = *made;
  ASSERT_EQ(runs.size(), 16u);
  std::vector<std::string> labels;
  for (const auto& r : runs) labels.push_back(r.label());
  EXPECT_EQ(labels[0], "fused beta=4 tau=0.25");
  EXPECT_EQ(labels[1], "fused beta=4 tau=1");
  EXPECT_EQ(labels[2], "fused beta=16 tau=0.25");
  EXPECT_EQ(labels[4], "bayes beta=4 tau=0.25");
  EXPECT_EQ(labels[15], "maxent beta=16 tau=1");
  EXPECT_EQ(runs[4].options.recognizer, recognize::RecognizerKind::kBayes);
  recognize::EngineOptions copy = runs[2].options;
  EXPECT_EQ(recognize::find_param("beta")->ref(copy), 16);
  EXPECT_EQ(recognize::find_param("tau")->ref(copy), 0.25);
  // Every parameter, in param_specs() order, identifies the run.
  const auto params = runs[2].params();
  ASSERT_EQ(params.size(), recognize::param_specs().size());
  EXPECT_EQ(params.front().first, recognize::param_specs().front().name);

  const auto one = make_runs("bayes", base, {});
  ASSERT_TRUE(one);
  ASSERT_EQ(one->size(), 1u);
  EXPECT_EQ(one->front().label(), "bayes");
  EXPECT_TRUE(make_report(*one).swept.empty());
  EXPECT_EQ(make_report(runs).swept, (std::vector<std::string>{"beta", "tau"}));
}

/// "NAME=1,2,...,n".
std::string axis_of(const std::string& name, int n) {
  std::string s = name + "=1";
  for (int v = 2; v <= n; ++v) s.append(",").append(std::to_string(v));
  return s;
}

TEST(EvalSweep, ASweepPastTheBudgetIsRefusedBeforeAnyRunIsMade) {
  auto axes = parse_axes({axis_of("beta", 101), axis_of("tau", 100)});
  ASSERT_TRUE(axes) << axes.error().message;
  EXPECT_EQ(failure_of(make_runs("bayes", {}, *axes), kOption),
            "--param: the sweep has more than 10000 combinations (the product of the values of "
            "each --param); sweep fewer values");
  axes->pop_back();
  EXPECT_EQ(make_runs("bayes", {}, *axes)->size(), 101u);
  EXPECT_EQ(make_runs("all", {}, *axes)->size(), 404u);
}

// ---------------------------------------------------------------- reports

ScoredSample sample(double t, const std::string& label, const std::string& top, double p) {
  ScoredSample x;
  x.t = t;
  x.label = label;
  x.top = top;
  x.intention = top;
  x.top_strict = x.evidence_backed = true;
  x.confidence = p;
  x.p_truth = label == top ? p : 1 - p;
  x.brier = 2 * (1 - x.p_truth) * (1 - x.p_truth);
  return x;
}

/// Metrics of a trace of `n` samples labelled `label`: the first recognized as "pick b" with
/// probability 0.75, the others as `top` with probability 1 (so that many sums are whole).
Metrics trace_metrics(const std::string& label, const std::string& top, int n) {
  Metrics m;
  TraceAccumulator acc(m);
  for (int k = 0; k < n; ++k)
    acc.add(sample(k * 0.1, label, k == 0 ? "pick b" : top, k == 0 ? 0.75 : 1));
  acc.add_commit(top, top);
  acc.finish();
  return m;
}

Report report_of(const std::vector<TraceResult>& traces) {
  auto axes = parse_axes({"beta=4,8"});
  Report r = make_report(*make_runs("bayes", {}, *axes));
  r.traces = traces;
  const auto totals = r.recompute_totals();
  EXPECT_TRUE(totals) << totals.error().message;
  return r;
}

const TraceResult kA{"a.ndjson",
                     {trace_metrics("pick a", "pick a", 5), trace_metrics("pick a", "pick b", 4)}};
const TraceResult kB{"b.ndjson",
                     {trace_metrics("pick b", "pick b", 3), trace_metrics("pick b", "pick a", 6)}};
const TraceResult kC{"c \"quoted\", too.ndjson",
                     {trace_metrics("pick a", "pick a", 2), trace_metrics("pick b", "pick b", 2)}};

diag::Expected<Report> read(const std::string& text) {
  std::istringstream in(text);
  return read_report(in);
}

TEST(EvalReport, TheJsonReadsBackToTheSameBytes) {
  const std::string json = render_json(report_of({kA, kB, kC}));
  auto back = read(json);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(render_json(*back), json);
  EXPECT_EQ(render_text(*back), render_text(report_of({kA, kB, kC})));
  EXPECT_EQ(render_csv(*back), render_csv(report_of({kA, kB, kC})));
  // One line group per run and per trace, whole numbers without a fraction.
  EXPECT_EQ(
      json.rfind("{\"mdesc_eval\":1,\"swept\":[\"beta\"],\n\"runs\":[\n{\"recognizer\":\"bayes\","
                 "\"label\":\"bayes beta=4\",\"params\":{",
                 0),
      0u)
      << json;
  EXPECT_NE(json.find(",\n \"summary\":{\"top1_accuracy\":"), std::string::npos);
  EXPECT_NE(
      json.find("\n],\n\"traces\":[\n{\"trace\":\"a.ndjson\",\"metrics\":[\n  {\"samples\":5,"),
      std::string::npos);
  EXPECT_NE(json.find("\"sum_p_truth\":4.25,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"sum_brier\":1.125,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"time_to_first\":[0.1]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"beta\":4"), std::string::npos) << json;
  EXPECT_EQ(json.substr(json.size() - 6), "]}\n]}\n") << json;
}

TEST(EvalReport, NumbersReadTheSameWithOrWithoutAFraction) {
  const std::string json = render_json(report_of({kA, kB}));
  // Every whole number of a field that is not a count written as nlohmann writes a double:
  // "7.0" where this program writes "7".
  const std::set<std::string> counts{"mdesc_eval",
                                     "samples",
                                     "top1_correct",
                                     "intention_correct",
                                     "uncertain",
                                     "segments",
                                     "checkpoint_correct",
                                     "confusion",
                                     "null_samples",
                                     "null_uncertain",
                                     "top_tied",
                                     "top_unbacked",
                                     "commits",
                                     "commits_recognized",
                                     "count",
                                     "correct",
                                     "support"};
  std::size_t changed = 0;
  std::function<void(nlohmann::ordered_json&, bool)> walk = [&](auto& j, bool is_count) {
    if (j.is_object()) {
      for (auto& [key, v] : j.items()) walk(v, is_count || counts.count(key) > 0);
    } else if (j.is_array()) {
      for (auto& v : j) walk(v, is_count);
    } else if (j.is_number_integer() && !is_count) {
      j = j.template get<double>();
      ++changed;
    }
  };
  auto doc = nlohmann::ordered_json::parse(json);
  walk(doc, false);
  const std::string edited = doc.dump();
  ASSERT_GT(changed, 10u);
  ASSERT_NE(edited.find("\"sum_p_truth\":7.0,"), std::string::npos) << edited;
  auto back = read(edited);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(render_json(*back), json);
}

/// Why `json`, its first `from` replaced by `to`, is not read.
std::string refusal(std::string json, const std::string& from, const std::string& to) {
  const auto at = json.find(from);
  EXPECT_NE(at, std::string::npos) << from << " not in " << json;
  if (at != std::string::npos) json.replace(at, from.size(), to);
  return failure_of(read(json), kDataFile);
}

TEST(EvalReport, AHandEditedTotalADuplicateTraceAndAnImpossibleSumAreRefused) {
  const std::string json = render_json(report_of({kA, kB}));
  // The first run's total p(truth) is 4.25 + 2.75.
  EXPECT_EQ(refusal(json, "\"sum_p_truth\":7,", "\"sum_p_truth\":6.5,"),
            "/runs/0/metrics: not an eval --format json output (the totals are not the sum of the "
            "traces)");
  EXPECT_EQ(refusal(json, "\"trace\":\"b.ndjson\"", "\"trace\":\"a.ndjson\""),
            "/traces/1: not an eval --format json output (trace 'a.ndjson' is listed twice)");
  EXPECT_EQ(refusal(json, "\"sum_p_truth\":4.25,", "\"sum_p_truth\":9.25,"),
            "/traces/0/metrics/0: not an eval --format json output (a sum outside what that many "
            "samples can give)");
  EXPECT_NE(refusal(json, "\"samples\":5,", "\"samples\":-5,")
                .find("samples: a non-negative integer expected"),
            std::string::npos);
  const std::string not_json = failure_of(read("{\"mdesc_eval\":1,"), kDataFile);
  EXPECT_EQ(not_json.rfind("not JSON: ", 0), 0u) << not_json;
  EXPECT_EQ(failure_of(read("{\"mdesc_eval\":2}"), kDataFile),
            "/mdesc_eval: not an eval --format json output (unsupported version)");
}

TEST(EvalReport, AMergeOfTwoReportsIsTheReportOverBothTraces) {
  ReportMerge merge;
  EXPECT_TRUE(merge.add(report_of({kA}), "a.json"));
  EXPECT_TRUE(merge.add(report_of({kB, kC}), "bc.json"));
  auto merged = std::move(merge).finish();
  ASSERT_TRUE(merged) << merged.error().message;
  EXPECT_EQ(render_json(*merged), render_json(report_of({kA, kB, kC})));
  EXPECT_EQ(render_text(*merged), render_text(report_of({kA, kB, kC})));
  EXPECT_EQ(render_csv(*merged), render_csv(report_of({kA, kB, kC})));

  // Written and read back, the shards merge the same.
  ReportMerge files;
  for (const auto& r : {report_of({kA}), report_of({kB, kC})}) {
    auto back = read(render_json(r));
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_TRUE(files.add(std::move(*back), "shard"));
  }
  auto from_files = std::move(files).finish();
  ASSERT_TRUE(from_files) << from_files.error().message;
  EXPECT_EQ(render_json(*from_files), render_json(*merged));
}

TEST(EvalReport, AMergeRefusesOtherRunsAndATraceTwice) {
  ReportMerge merge;
  EXPECT_TRUE(merge.add(report_of({kA}), "a.json"));
  EXPECT_EQ(failure_of(merge.add(report_of({kB, kA}), "ba.json"), kDataFile),
            "trace 'a.ndjson' is in both 'a.json' and 'ba.json'; merging it twice would count its "
            "samples twice");
  Report other = make_report(*make_runs("argmax", {}, {}));
  other.traces = {{"b.ndjson", {kB.metrics[0]}}};
  EXPECT_EQ(failure_of(merge.add(other, "other.json"), kDataFile),
            "'other.json' has other runs (recognizers or parameters) than 'a.json'; only outputs "
            "of the same eval command line merge");
  auto merged = std::move(merge).finish();
  ASSERT_TRUE(merged) << merged.error().message;
  EXPECT_EQ(merged->traces.size(), 1u) << "nothing of a refused report is added";
}

TEST(EvalReport, TotalsPastTwoToTheFiftyThirdAreRefused) {
  TraceResult big{"big.ndjson", {Metrics{}, Metrics{}}};
  big.metrics[0].samples = big.metrics[1].samples = kMaxCount / 2 + 1;
  TraceResult big2 = big;
  big2.trace = "big2.ndjson";
  Report r = report_of({});
  r.traces = {big, big2};
  EXPECT_EQ(failure_of(r.recompute_totals(), kDataFile),
            "more than 9007199254740992 samples and commits in all");
}

TEST(EvalReport, TheTablesNameEveryRunAndTrace) {
  const Report r = report_of({kA, kB});
  const std::string text = render_text(r);
  EXPECT_EQ(text.rfind("2 traces, 8 labelled samples in 2 segments\n\nrecognizer", 0), 0u) << text;
  EXPECT_NE(text.find("\nbayes beta=4  "), std::string::npos) << text;
  EXPECT_NE(text.find("\nbayes beta=8  "), std::string::npos) << text;
  const std::string csv = render_csv(r);
  EXPECT_EQ(csv.rfind("recognizer,beta,trace,samples,segments,top1,", 0), 0u) << csv;
  EXPECT_NE(csv.find("\nbayes,4,*,8,2,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nbayes,8,b.ndjson,6,1,"), std::string::npos) << csv;
  Report quoted = report_of({kC});
  EXPECT_NE(render_csv(quoted).find("\nbayes,4,\"c \"\"quoted\"\", too.ndjson\",2,"),
            std::string::npos)
      << render_csv(quoted);
  EXPECT_EQ(table({{"a", "bb"}, {"ccc", "d"}}), "a    bb\nccc   d\n");
}

}  // namespace
}  // namespace mdesc::eval
