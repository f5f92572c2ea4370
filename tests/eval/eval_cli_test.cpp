// `mdesc eval` and `mdesc simulate` end to end: hand-made traces whose answers are known
// (the motion points certainly at one action), merge exactness, sweeps, plots, and the
// simulator's determinism and label/commit structure.

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "support/files.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace mdesc::testing {
namespace {

namespace fs = std::filesystem;

const std::string kDomain = "domains/kitchen.pddl";
const std::string kWorld = "examples/kitchen/kitchen.world.json";
const std::string kPickSponge = "pick sponge1 table1 jaco";
const std::string kPickCup = "pick cup1 table1 jaco";

ProcessResult mdesc(std::vector<std::string> args) {
  args.insert(args.begin(), mdesc_binary().string());
  ProcessOptions o;
  o.cwd = source_dir();
  o.env = {{"NO_COLOR", "1"}, {"TERM", "dumb"}};
  return run_process(args, o);
}

class EvalCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           fmt_name(::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  /// The process id keeps two test runs at once (two checkouts, ctest -j) out of each other's way.
  static std::string fmt_name(const std::string& test) {
    return "mdesc-eval-test-" + std::to_string(::getpid()) + "-" + test;
  }

  /// Straight down onto the sponge from 28 cm above it, at 5 cm/s, `n` samples at 100 Hz,
  /// labelled `label` (after `null_samples` samples labelled null). Nothing but pick sponge
  /// fits this motion: it is perpendicular to the sponge's (horizontal) axis and heads at it,
  /// while it runs along the cup's and the bottle's (vertical) axes, away from them.
  std::string down_onto_sponge(const std::string& name, const std::string& label, int n,
                               int null_samples = 0) {
    std::ostringstream s;
    s << "{\"mdesc_trace\": 1, \"period\": 0.01}\n";
    for (int k = 0; k < null_samples + n; ++k) {
      const double t = k / 100.0;
      s << "{\"t\": " << t << ", \"position\": [0.55, 0.25, " << 0.30 - 0.05 * t
        << "], \"linear\": [0, 0, -0.05]";
      if (k == 0 && null_samples) s << ", \"label\": null";
      if (k == null_samples) s << ", \"label\": \"" << label << "\"";
      s << "}\n";
    }
    const fs::path p = dir_ / name;
    write_text(p, s.str());
    return p.string();
  }

  /// `n` samples at 100 Hz from `t0` on, the hand still above the table (no motion
  /// evidence); the first labelled `label` when that is not empty.
  static std::string still(double t0, int n, const std::string& label = "") {
    std::ostringstream s;
    for (int k = 0; k < n; ++k) {
      s << "{\"t\": " << t0 + k / 100.0
        << ", \"position\": [0.55, 0.25, 0.28], \"linear\": [0, 0, 0]";
      if (k == 0 && !label.empty()) s << ", \"label\": \"" << label << "\"";
      s << "}\n";
    }
    return s.str();
  }

  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    write_text(p, text);
    return p.string();
  }

  fs::path dir_;
};

nlohmann::json run_json(const std::vector<std::string>& extra) {
  std::vector<std::string> args{"eval", "--format", "json", kDomain, kWorld};
  args.insert(args.end(), extra.begin(), extra.end());
  ProcessResult r = mdesc(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(nlohmann::json::accept(r.out)) << r.out;
  return nlohmann::json::parse(r.out, nullptr, false);
}

TEST_F(EvalCli, AMotionThatFitsOnlyTheTruthIsRecognizedAtOnce) {
  const std::string right = down_onto_sponge("right.ndjson", kPickSponge, 50, 10);
  auto j = run_json({right});
  ASSERT_EQ(j["runs"].size(), 1u);
  const auto& m = j["runs"][0]["metrics"];
  EXPECT_EQ(m["samples"], 50);
  EXPECT_EQ(m["null_samples"], 10);
  EXPECT_EQ(m["segments"], 1);
  EXPECT_EQ(m["top1_correct"], 50);  // one sample of evidence already ranks the truth first
  EXPECT_EQ(m["time_to_first"][0], 0.0);
  EXPECT_EQ(m["time_to_stable"][0], 0.0);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(m["checkpoint_correct"][k], 1);
  const auto& s = j["runs"][0]["summary"];
  EXPECT_DOUBLE_EQ(s["top1_accuracy"].get<double>(), 1.0);
  EXPECT_GT(s["mean_p_truth"].get<double>(), 0.8);
  EXPECT_LT(s["brier"].get<double>(), 0.1);
  EXPECT_EQ(s["per_action"][0]["action"], kPickSponge);
  EXPECT_DOUBLE_EQ(s["per_action"][0]["precision"].get<double>(), 1.0);
}

TEST_F(EvalCli, AMislabelledTraceIsCertainlyWrongAndTheConfusionSaysWithWhat) {
  const std::string wrong = down_onto_sponge("wrong.ndjson", kPickCup, 50);
  // bayes: certain fast on this motion (fused keeps a floor for every action, by design).
  auto j = run_json({"--recognizer", "bayes", wrong});
  const auto& m = j["runs"][0]["metrics"];
  EXPECT_EQ(m["samples"], 50);
  EXPECT_EQ(m["top1_correct"], 0);
  EXPECT_EQ(m["intention_correct"], 0);
  EXPECT_EQ(m["time_to_first"][0], -1.0);  // never
  const auto& row = m["confusion"][kPickCup];
  const std::uint64_t as_sponge = row.value(kPickSponge, 0);
  const std::uint64_t uncertain = row.value("uncertain", 0);
  EXPECT_EQ(as_sponge + uncertain, 50u) << row.dump();
  EXPECT_GT(as_sponge, 40u) << row.dump();
  EXPECT_LT(j["runs"][0]["summary"]["mean_p_truth"].get<double>(), 0.1);
  EXPECT_GT(j["runs"][0]["summary"]["log_loss"].get<double>(), 2.0);
}

TEST_F(EvalCli, AnInfeasibleLabelGetsProbabilityZeroAndBrierAboveOne) {
  // Nothing is held, so place is not feasible: p(truth) = 0 and the Brier sum gets its
  // indicator term (0 - 1)^2 = 1 on top of sum p^2.
  const std::string t = down_onto_sponge("infeasible.ndjson", "place sponge1 table1 jaco", 20);
  auto j = run_json({t});
  const auto& m = j["runs"][0]["metrics"];
  EXPECT_EQ(m["sum_p_truth"], 0.0);
  EXPECT_GT(m["sum_brier"].get<double>() / 20.0, 1.0);
  EXPECT_NEAR(m["sum_log_loss"].get<double>() / 20.0, -std::log(1e-6), 1e-9);
}

TEST_F(EvalCli, ATraceWhereEveryActionTiesHasTopOneZero) {
  // A still hand: no motion evidence, the belief stays uniform over the three picks and top()
  // is the first of them, pick bottle1. Crediting that tie would give 100%.
  const std::string t = write("tie.ndjson", "{\"mdesc_trace\": 1, \"period\": 0.01}\n" +
                                                still(0, 40, "pick bottle1 table1 jaco"));
  for (const char* rec : {"bayes", "argmax", "maxent"}) {
    auto j = run_json({"--recognizer", rec, t});
    const auto& m = j["runs"][0]["metrics"];
    EXPECT_EQ(m["samples"], 40) << rec;
    EXPECT_EQ(m["top1_correct"], 0) << rec;
    EXPECT_EQ(m["top_tied"], 40) << rec;
    EXPECT_EQ(m["top_unbacked"], 40) << rec;
    EXPECT_EQ(m["time_to_first"][0], -1.0) << rec;
    for (int k = 0; k < 5; ++k) EXPECT_EQ(m["checkpoint_correct"][k], 0) << rec;
    EXPECT_EQ(m["confusion"]["pick bottle1 table1 jaco"]["uncertain"], 40) << rec;
    EXPECT_EQ(m["calibration"]["count"][3], 40) << rec;  // p = 1/3 each
    EXPECT_EQ(j["runs"][0]["summary"]["top1_accuracy"], 0.0) << rec;
  }
}

TEST_F(EvalCli, ACommitAfterAStillHandIsRecognizedWhenTheIntentionBeforeItWasRight) {
  // Down onto the sponge, then 3 s still: bayes forgets toward uniform (tau 0.5 s), so at the
  // commit the intention is uncertain; what was recognized on evidence is what counts.
  std::string head = "{\"mdesc_trace\": 1, \"period\": 0.01}\n";
  std::ostringstream move;
  for (int k = 0; k < 30; ++k)
    move << "{\"t\": " << k / 100.0 << ", \"position\": [0.55, 0.25, " << 0.30 - 0.0005 * k
         << "], \"linear\": [0, 0, -0.05]" << (k == 0 ? ", \"label\": \"" + kPickSponge + "\"" : "")
         << "}\n";
  const std::string rest = still(0.30, 300);
  const std::string right =
      write("right.ndjson",
            head + move.str() + rest + "{\"t\": 3.3, \"commit\": \"" + kPickSponge + "\"}\n");
  const std::string wrong =
      write("wrong.ndjson",
            head + move.str() + rest + "{\"t\": 3.3, \"commit\": \"" + kPickCup + "\"}\n");
  // A grasp while nothing was ever recognized commits nothing: counted, not recognized.
  const std::string unresolved =
      write("unresolved.ndjson",
            head + still(0, 20, kPickSponge) + "{\"t\": 0.2, \"event\": \"grasp\"}\n");
  // A grasp right after the motion commits the intention: recognized.
  const std::string grasp =
      write("grasp.ndjson", head + move.str() + "{\"t\": 0.3, \"event\": \"grasp\"}\n");
  auto j = run_json({right, wrong, unresolved, grasp});
  const auto& traces = j["traces"];
  ASSERT_EQ(traces.size(), 4u);
  EXPECT_EQ(traces[0]["metrics"][0]["commits"], 1);
  EXPECT_EQ(traces[0]["metrics"][0]["commits_recognized"], 1);
  EXPECT_EQ(traces[1]["metrics"][0]["commits_recognized"], 0);
  EXPECT_EQ(traces[2]["metrics"][0]["commits"], 1);
  EXPECT_EQ(traces[2]["metrics"][0]["commits_recognized"], 0);
  EXPECT_EQ(traces[3]["metrics"][0]["commits_recognized"], 1);
  EXPECT_EQ(j["runs"][0]["metrics"]["commits"], 4);
  EXPECT_EQ(j["runs"][0]["metrics"]["commits_recognized"], 2);
  EXPECT_DOUBLE_EQ(j["runs"][0]["summary"]["recognized_at_commit"].get<double>(), 0.5);
  // The still hand carries no evidence: the intention it leaves is the one the motion before
  // it had, three seconds earlier (no recognizer fades while the hand rests).
  ProcessResult score = mdesc({"score", "--format", "ndjson", kDomain, kWorld, right});
  ASSERT_EQ(score.exit_code, 0) << score.err;
  const std::string before_commit = score.out.substr(0, score.out.find("{\"t\":3.3,\"commit\""));
  const std::string last = before_commit.substr(before_commit.rfind("{\"t\":3.29,"));
  EXPECT_NE(last.find("\"intention\":\"pick sponge1 table1 jaco\""), std::string::npos) << last;
  ProcessResult text = mdesc({"eval", kDomain, kWorld, right, wrong, unresolved, grasp});
  EXPECT_NE(text.out.find("2 of 4"), std::string::npos) << text.out;
  ProcessResult csv = mdesc({"eval", "--format", "csv", kDomain, kWorld, right});
  EXPECT_NE(csv.out.find(",commits,commits_recognized\n"), std::string::npos) << csv.out;
  EXPECT_NE(csv.out.find(",1,1\n"), std::string::npos) << csv.out;
}

TEST_F(EvalCli, MinAccuracyFailsOnlyBelowTheBar) {
  const std::string right = down_onto_sponge("right.ndjson", kPickSponge, 30);
  const std::string wrong = down_onto_sponge("wrong.ndjson", kPickCup, 30);
  ProcessResult ok = mdesc({"eval", kDomain, kWorld, right, "--min-accuracy", "0.9"});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  ProcessResult bad = mdesc({"eval", kDomain, kWorld, wrong, "--min-accuracy", "0.5"});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("below --min-accuracy"), std::string::npos) << bad.err;
  // Half right, half wrong: 50% passes 0.5 and fails 0.51.
  EXPECT_EQ(mdesc({"eval", kDomain, kWorld, right, wrong, "--min-accuracy", "0.5"}).exit_code, 0);
  EXPECT_EQ(mdesc({"eval", kDomain, kWorld, right, wrong, "--min-accuracy", "0.51"}).exit_code, 1);
}

TEST_F(EvalCli, MergedShardsEqualOneRunOverAllTracesByteForByte) {
  const std::string a = down_onto_sponge("a.ndjson", kPickSponge, 40, 5);
  const std::string b = down_onto_sponge("b.ndjson", kPickCup, 30);
  const std::string c = down_onto_sponge("c.ndjson", kPickSponge, 25);
  for (const std::string format : {"json", "text", "csv"}) {
    ProcessResult whole =
        mdesc({"eval", "--recognizer", "all", "--format", format, kDomain, kWorld, a, b, c});
    ASSERT_EQ(whole.exit_code, 0) << whole.err;
    std::vector<std::string> shards;
    for (const auto& part : std::vector<std::vector<std::string>>{{a}, {b, c}}) {
      std::vector<std::string> args{"eval", "--recognizer", "all", "--format",
                                    "json", kDomain,        kWorld};
      args.insert(args.end(), part.begin(), part.end());
      ProcessResult r = mdesc(args);
      ASSERT_EQ(r.exit_code, 0) << r.err;
      shards.push_back((dir_ / fmt_name(std::to_string(shards.size()) + ".json")).string());
      write_text(shards.back(), r.out);
    }
    ProcessResult merged = mdesc({"eval", "--format", format, "--merge", shards[0], shards[1]});
    ASSERT_EQ(merged.exit_code, 0) << merged.err;
    EXPECT_EQ(merged.out, whole.out) << format;
  }
}

TEST_F(EvalCli, MergeRefusesOutputsOfOtherRunsAndBrokenFiles) {
  const std::string a = down_onto_sponge("a.ndjson", kPickSponge, 20);
  ProcessResult bayes = mdesc({"eval", "--format", "json", kDomain, kWorld, a});
  ProcessResult all =
      mdesc({"eval", "--format", "json", "--recognizer", "all", kDomain, kWorld, a});
  write_text(dir_ / "bayes.json", bayes.out);
  write_text(dir_ / "all.json", all.out);
  write_text(dir_ / "broken.json", "{\"mdesc_eval\":1,\"swept\":[],\"runs\":[{}]}");
  ProcessResult r =
      mdesc({"eval", "--merge", (dir_ / "bayes.json").string(), (dir_ / "all.json").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("other runs"), std::string::npos) << r.err;
  r = mdesc({"eval", "--merge", (dir_ / "broken.json").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/runs/0"), std::string::npos) << r.err;
}

TEST_F(EvalCli, MergeRejectsShardsWithImpossibleOrMissingCounts) {
  const std::string a = down_onto_sponge("a.ndjson", kPickSponge, 20);
  ProcessResult good = mdesc({"eval", "--format", "json", kDomain, kWorld, a});
  ASSERT_EQ(good.exit_code, 0) << good.err;
  auto shard = nlohmann::ordered_json::parse(good.out);
  auto broken = [&](const std::string& name, auto change) {
    auto j = shard;
    change(j["traces"][0]["metrics"][0]);
    write_text(dir_ / name, j.dump());
    return mdesc({"eval", "--merge", (dir_ / name).string()});
  };
  ProcessResult r = broken(
      "top1.json", [](auto& m) { m["top1_correct"] = m["samples"].template get<int>() + 1; });
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/traces/0/metrics/0"), std::string::npos) << r.err;
  r = broken("commits.json",
             [](auto& m) { m["commits_recognized"] = m["commits"].template get<int>() + 1; });
  EXPECT_EQ(r.exit_code, 2) << r.err;
  r = broken("negative.json", [](auto& m) { m["commits"] = -1; });
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("commits: a non-negative integer expected"), std::string::npos) << r.err;
  r = broken("bins.json", [](auto& m) { m["calibration"]["correct"][9] = 1000; });
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("calibration bin 9"), std::string::npos) << r.err;
  // The fullest bin gets confidences of 0: they no longer lie in it.
  std::size_t full = 0;
  const auto& counts = shard["traces"][0]["metrics"][0]["calibration"]["count"];
  for (std::size_t b = 0; b < counts.size(); ++b)
    if (counts[b].get<double>() > counts[full].get<double>()) full = b;
  ASSERT_GT(counts[full].get<double>(), 0);
  ASSERT_GT(full, 0u);
  r = broken("binsum.json", [&](auto& m) { m["calibration"]["sum_confidence"][full] = 0.0; });
  EXPECT_EQ(r.exit_code, 2) << "a bin's confidences must lie in it";
  r = broken("bincount.json", [](auto& m) {
    m["calibration"]["count"] = nlohmann::json::array({1, 2});
  });
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("calibration.count: 10 numbers expected"), std::string::npos) << r.err;
  r = broken("old.json", [](auto& m) { m.erase("calibration"); });
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no \"calibration\"; written by an older mdesc eval?"), std::string::npos)
      << r.err;
  // Untouched, it merges.
  write_text(dir_ / "good.json", shard.dump());
  EXPECT_EQ(mdesc({"eval", "--merge", (dir_ / "good.json").string()}).exit_code, 0);
}

// Issue 13, corrupted inputs: the same trace twice (one shard given twice, two shards that
// share a trace, a trace listed twice in a shard), sums no samples can give, edited totals, and
// counts whose sum would pass 2^53.
TEST_F(EvalCli, MergeRejectsDuplicateTracesImpossibleSumsEditedTotalsAndOverflow) {
  const std::string a = down_onto_sponge("a.ndjson", kPickSponge, 20);
  const std::string b = down_onto_sponge("b.ndjson", kPickSponge, 24);
  ProcessResult ra = mdesc({"eval", "--format", "json", kDomain, kWorld, a});
  ProcessResult rab = mdesc({"eval", "--format", "json", kDomain, kWorld, a, b});
  ASSERT_EQ(ra.exit_code, 0) << ra.err;
  ASSERT_EQ(rab.exit_code, 0) << rab.err;
  const std::string sa = (dir_ / "a.json").string(), sab = (dir_ / "ab.json").string();
  write_text(sa, ra.out);
  write_text(sab, rab.out);
  ProcessResult r = mdesc({"eval", "--merge", sa, sa});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("is in both"), std::string::npos) << r.err;
  r = mdesc({"eval", "--merge", sab, sa});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("trace '" + a + "' is in both"), std::string::npos) << r.err;
  // eval itself refuses a trace given twice, so its output can always be merged.
  r = mdesc({"eval", kDomain, kWorld, a, a});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("is given twice"), std::string::npos) << r.err;

  const auto shard = nlohmann::ordered_json::parse(rab.out);
  auto merge_of = [&](const std::string& name, auto change) {
    auto j = shard;
    change(j);
    write_text(dir_ / name, j.dump());
    return mdesc({"eval", "--merge", (dir_ / name).string()});
  };
  r = merge_of("twice.json", [](auto& j) { j["traces"][1]["trace"] = j["traces"][0]["trace"]; });
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("listed twice"), std::string::npos) << r.err;
  r = merge_of("ptruth.json", [](auto& j) {
    auto& m = j["traces"][0]["metrics"][0];
    m["sum_p_truth"] = m["samples"].template get<double>() + 5;
  });
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("a sum outside"), std::string::npos) << r.err;
  r = merge_of("time.json", [](auto& j) { j["traces"][0]["metrics"][0]["time_to_first"][0] = -3; });
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("neither -1 nor >= 0"), std::string::npos) << r.err;
  r = merge_of("confusion.json", [](auto& j) {
    auto& row = j["traces"][0]["metrics"][0]["confusion"].begin().value();
    row.begin().value() = row.begin().value().template get<std::uint64_t>() + 1;
  });
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("confusion matrix"), std::string::npos) << r.err;
  r = merge_of("totals.json", [](auto& j) {
    auto& m = j["runs"][0]["metrics"];
    m["sum_brier"] = m["sum_brier"].template get<double>() + 0.5;
  });
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(
      r.err.find("/runs/0/metrics: not an eval --format json output (the totals are not the sum"),
      std::string::npos)
      << r.err;
  r = merge_of("huge.json", [](auto& j) { j["traces"][0]["metrics"][0]["samples"] = 1e30; });
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("samples: a non-negative integer expected"), std::string::npos) << r.err;

  // Two shards each within the limit whose sum is not: the samples of a trace all uncertain,
  // 2^52 + 1 of them each, consistent in every other count.
  const std::uint64_t big = (std::uint64_t{1} << 52) + 1;
  auto synthetic = [&](const std::string& name, const std::string& trace) {
    auto j = nlohmann::ordered_json::parse(ra.out);
    auto& m = j["traces"][0]["metrics"][0];
    for (const char* key :
         {"top1_correct", "intention_correct", "segments", "null_samples", "null_uncertain",
          "top_tied", "top_unbacked", "commits", "commits_recognized"})
      m[key] = 0;
    m["samples"] = big;
    m["uncertain"] = big;
    m["sum_p_truth"] = 0.0;
    m["sum_log_loss"] = 0.0;
    m["sum_brier"] = 0.0;
    m["checkpoint_correct"] = nlohmann::json::array({0, 0, 0, 0, 0});
    m["time_to_first"] = nlohmann::json::array();
    m["time_to_stable"] = nlohmann::json::array();
    m["confusion"] = {{"pick x", {{"uncertain", big}}}};
    m["calibration"]["count"] = nlohmann::json::array({0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
    m["calibration"]["sum_confidence"] = nlohmann::json::array({0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
    m["calibration"]["correct"] = nlohmann::json::array({0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
    j["traces"][0]["trace"] = trace;
    j["runs"][0]["metrics"] = m;
    write_text(dir_ / name, j.dump());
    return (dir_ / name).string();
  };
  const std::string x = synthetic("x.json", "x.ndjson"), y = synthetic("y.json", "y.ndjson");
  r = mdesc({"eval", "--merge", x});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = mdesc({"eval", "--merge", x, y});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("more than 9007199254740992 samples"), std::string::npos) << r.err;
}

TEST_F(EvalCli, RecognizerAllComparesEveryOneOnTheSameSamples) {
  const std::string a = down_onto_sponge("a.ndjson", kPickSponge, 30);
  auto j = run_json({"--recognizer", "all", a});
  ASSERT_EQ(j["runs"].size(), 4u);
  EXPECT_EQ(j["runs"][0]["recognizer"], "fused");
  EXPECT_EQ(j["runs"][1]["recognizer"], "bayes");
  EXPECT_EQ(j["runs"][2]["recognizer"], "argmax");
  EXPECT_EQ(j["runs"][3]["recognizer"], "maxent");
  for (const auto& run : j["runs"]) EXPECT_EQ(run["metrics"]["samples"], 30);
}

TEST_F(EvalCli, ASweepHasOneRowPerCombinationInOrder) {
  const std::string a = down_onto_sponge("a.ndjson", kPickSponge, 30);
  const std::string b = down_onto_sponge("b.ndjson", kPickCup, 30);
  ProcessResult r = mdesc({"eval", "--format", "csv", "--recognizer", "bayes", "--param",
                           "beta=4,16", "--param", "tau=0.25,1", kDomain, kWorld, a, b});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("recognizer,beta,tau,trace,samples,", 0), 0u) << line;
  std::vector<std::string> totals;
  std::set<std::string> log_losses;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
    ASSERT_GE(f.size(), 18u) << line;
    if (f[3] != "*") continue;
    totals.push_back(f[0] + " " + f[1] + " " + f[2]);
    log_losses.insert(f[18]);
  }
  EXPECT_EQ(totals,
            (std::vector<std::string>{"bayes 4 0.25", "bayes 4 1", "bayes 16 0.25", "bayes 16 1"}));
  EXPECT_EQ(log_losses.size(), 4u) << "every combination should score differently";
  EXPECT_EQ(mdesc({"eval", "--param", "betta=1", kDomain, kWorld, a}).exit_code, 2);
  EXPECT_EQ(mdesc({"eval", "--param", "tau=0,1", kDomain, kWorld, a}).exit_code, 2);
}

TEST_F(EvalCli, JobsDoNotChangeTheResult) {
  const std::string a = down_onto_sponge("a.ndjson", kPickSponge, 40);
  const std::string b = down_onto_sponge("b.ndjson", kPickCup, 30);
  const std::string c = down_onto_sponge("c.ndjson", kPickSponge, 40);
  const std::string d = down_onto_sponge("d.ndjson", kPickCup, 30);
  ProcessResult one = mdesc({"eval", "--format", "json", kDomain, kWorld, a, b, c, d});
  ProcessResult two = mdesc({"eval", "--format", "json", "-j", "3", kDomain, kWorld, a, b, c, d});
  EXPECT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(one.out, two.out);
}

// The progress bar is for a person watching many files: on a terminal, redrawn in place per
// finished trace and wiped at the end; never in a pipe, never for a few files, never on stdout.
TEST_F(EvalCli, AProgressBarOnATerminalForManyFilesAndNowhereElse) {
  const std::string a = down_onto_sponge("a.ndjson", kPickSponge, 20);
  std::vector<std::string> args{
      mdesc_binary().string(), "eval", "--format", "json", kDomain, kWorld};
  for (int k = 0; k < 8; ++k)
    args.push_back(down_onto_sponge(fmt::format("a{}.ndjson", k), kPickSponge, 20));
  ProcessOptions tty;
  tty.cwd = source_dir();
  tty.env = {{"NO_COLOR", "1"}, {"TERM", "dumb"}};
  tty.stderr_is_tty = true;
  for (const char* jobs : {"1", "3"}) {
    std::vector<std::string> with_jobs = args;
    with_jobs.insert(with_jobs.begin() + 2, {"-j", jobs});
    ProcessResult r = run_process(with_jobs, tty);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(nlohmann::json::accept(r.out)) << "progress must not reach stdout: " << r.out;
    EXPECT_NE(r.err.find("\r[##############################] 8/8 traces"), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("\r\033[K"), std::string::npos)
        << "the bar is wiped at the end: " << r.err;
    if (std::string(jobs) == "1") {  // one redraw per finished trace, in order
      for (int done = 1; done <= 8; ++done) {
        std::string shown = "] ";  // built in steps: GCC 12 warns falsely on a chain of +
        shown += std::to_string(done);
        shown += "/8 traces";
        EXPECT_NE(r.err.find(shown), std::string::npos) << done;
      }
    }
  }
  // The same run with stderr in a file, and a few files on a terminal: no bar.
  ProcessResult piped = mdesc(std::vector<std::string>(args.begin() + 1, args.end()));
  ASSERT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_EQ(piped.err.find("traces"), std::string::npos) << piped.err;
  ProcessResult few = run_process({args[0], "eval", kDomain, kWorld, a, args.back()}, tty);
  ASSERT_EQ(few.exit_code, 0) << few.err;
  EXPECT_EQ(few.err.find("traces"), std::string::npos) << few.err;
}

TEST_F(EvalCli, PlotWritesTheConfusionAndForOneTraceTheTimeline) {
  const std::string a = down_onto_sponge("a.ndjson", kPickSponge, 40);
  const fs::path svg = dir_ / "plot.svg";
  ProcessResult r = mdesc({"eval", kDomain, kWorld, a, "--plot", svg.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto confusion = read_text(svg);
  auto timeline = read_text(dir_ / "plot-timeline.svg");
  auto reliability = read_text(dir_ / "plot-reliability.svg");
  ASSERT_TRUE(confusion && timeline && reliability);
  EXPECT_EQ(confusion->rfind("<svg", 0), 0u);
  EXPECT_NE(confusion->find(kPickSponge), std::string::npos);
  EXPECT_NE(timeline->find(kPickSponge), std::string::npos);
  EXPECT_NE(reliability->find("Reliability: fused (ECE "), std::string::npos);
  // Two traces: no timeline, the reliability diagram all the same; the same bytes each run.
  fs::remove(dir_ / "plot-timeline.svg");
  const std::string a2 = down_onto_sponge("a2.ndjson", kPickSponge, 40);
  ProcessResult two = mdesc({"eval", kDomain, kWorld, a, a2, "--plot", svg.string()});
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_FALSE(fs::exists(dir_ / "plot-timeline.svg"));
  auto again = read_text(dir_ / "plot-reliability.svg");
  ASSERT_TRUE(again);
  ProcessResult three = mdesc({"eval", kDomain, kWorld, a, a2, "--plot", svg.string()});
  EXPECT_EQ(read_text(dir_ / "plot-reliability.svg"), again);
}

TEST_F(EvalCli, ScorePlotDrawsOneTraceWithItsCommitsAndLabels) {
  std::ostringstream t;
  t << "{\"mdesc_trace\": 1, \"period\": 0.01}\n";
  for (int k = 0; k < 30; ++k)
    t << "{\"t\": " << k / 100.0 << ", \"position\": [0.55, 0.25, " << 0.30 - 0.0005 * k
      << "], \"linear\": [0, 0, -0.05]"
      << (k == 0 ? ", \"label\": \"(PICK sponge1 table1 jaco)\"" : "") << "}\n";
  t << "{\"t\": 0.3, \"event\": \"grasp\"}\n";
  t << still(0.31, 10, "place sponge1 table1 jaco");
  const std::string trace = write("one.ndjson", t.str());
  const fs::path svg = dir_ / "score.svg";
  ProcessResult r = mdesc({"score", "--summary", kDomain, kWorld, trace, "--plot", svg.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("grasp: commit pick sponge1 table1 jaco"), std::string::npos)
      << "the output is unchanged";
  auto text = read_text(svg);
  ASSERT_TRUE(text);
  EXPECT_EQ(text->rfind("<svg ", 0), 0u);
  EXPECT_NE(text->find("<title>commit pick sponge1 table1 jaco</title>"), std::string::npos);
  EXPECT_NE(text->find(">pick sponge1 table1 jaco</text>"), std::string::npos)
      << "the label, as the engine spells it";
  EXPECT_NE(text->find(">place sponge1 table1 jaco</text>"), std::string::npos);
  EXPECT_NE(text->find("one.ndjson (fused)"), std::string::npos);
  // The same drawing as eval's timeline of the trace (the title aside).
  ASSERT_EQ(
      mdesc({"eval", kDomain, kWorld, trace, "--plot", (dir_ / "eval.svg").string()}).exit_code, 0);
  auto timeline = read_text(dir_ / "eval-timeline.svg");
  ASSERT_TRUE(timeline);
  EXPECT_EQ(text->substr(text->find("</text>")), timeline->substr(timeline->find("</text>")));
  // More than one trace: a usage error, and nothing written.
  fs::remove(svg);
  r = mdesc({"score", kDomain, kWorld, trace, trace, "--plot", svg.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--plot draws one trace; 2 were given"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(svg));
  // An unwritable place: an error, exit 2.
  r = mdesc(
      {"score", kDomain, kWorld, trace, "--plot", (dir_ / "no" / "such" / "dir.svg").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("mdesc: error: "), std::string::npos) << r.err;
}

TEST_F(EvalCli, BadInputsAreUsageErrorsNamingThePlace) {
  const std::string a = down_onto_sponge("a.ndjson", kPickSponge, 5);
  write_text(dir_ / "typo.ndjson",
             "{\"t\": 0, \"position\": [0.3,0,0.4], \"linear\": [0,0,0], \"label\": \"pick spong1 "
             "table1 jaco\"}\n");
  ProcessResult r = mdesc({"eval", kDomain, kWorld, (dir_ / "typo.ndjson").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("typo.ndjson:1:1: error: label:"), std::string::npos) << r.err;
  EXPECT_EQ(mdesc({"eval", kDomain}).exit_code, 2);
  EXPECT_EQ(mdesc({"eval", kDomain, kWorld, a, "--merge", a}).exit_code, 2);
}

// ---- simulate

std::vector<std::string> simulate_args(const std::string& seed) {
  return {"simulate",
          kDomain,
          kWorld,
          "--action",
          kPickSponge,
          "--action",
          "place sponge1 table1 jaco",
          "--action",
          kPickCup,
          "--style",
          "auto",
          "--style",
          "auto",
          "--style",
          "above",
          "--seed",
          seed};
}

TEST(SimulateCli, TheSameSeedGivesTheSameBytesAndAnotherSeedOthers) {
  ProcessResult a = mdesc(simulate_args("7"));
  ProcessResult b = mdesc(simulate_args("7"));
  ProcessResult c = mdesc(simulate_args("8"));
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out, c.out);
}

TEST(SimulateCli, LabelsPrecedeEachActionAndACommitFollowsIt) {
  ProcessResult r = mdesc(simulate_args("3"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  std::getline(in, line);
  auto header = nlohmann::json::parse(line);
  EXPECT_EQ(header["mdesc_trace"], 1);
  EXPECT_EQ(header["period"], 0.01);
  std::vector<std::string> events;  // "label X", "commit X", "objects"
  double last_t = -1;
  std::size_t samples = 0;
  while (std::getline(in, line)) {
    auto j = nlohmann::json::parse(line);
    ASSERT_GE(j["t"].get<double>(), last_t) << line;
    last_t = j["t"].get<double>();
    if (j.contains("position")) {
      ++samples;
      for (double v : j["linear"])
        EXPECT_LE(std::abs(v), 0.2 + 1e-12) << "beyond full scale: " << line;
    }
    if (j.contains("label"))
      events.push_back(j["label"].is_null() ? "label null"
                                            : "label " + j["label"].get<std::string>());
    if (j.contains("commit")) events.push_back("commit " + j["commit"].get<std::string>());
    if (j.contains("objects")) events.push_back("objects");
  }
  EXPECT_GT(samples, 200u);
  EXPECT_EQ(events, (std::vector<std::string>{
                        "label null", "label " + kPickSponge, "commit " + kPickSponge, "label null",
                        "label place sponge1 table1 jaco", "commit place sponge1 table1 jaco",
                        "objects", "label null", "label " + kPickCup, "commit " + kPickCup}));
}

TEST(SimulateCli, TheTraceReplaysAndIsMostlyRecognized) {
  // A steady operator (--noise 0) picking the sponge: the recognizer should get most of it.
  ProcessResult sim =
      mdesc({"simulate", kDomain, kWorld, "--action", kPickSponge, "--noise", "0", "-o",
             (fs::temp_directory_path() / "mdesc-sim-steady.ndjson").string()});
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  ProcessResult r = mdesc({"eval", kDomain, kWorld,
                           (fs::temp_directory_path() / "mdesc-sim-steady.ndjson").string(),
                           "--min-accuracy", "0.6"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  fs::remove(fs::temp_directory_path() / "mdesc-sim-steady.ndjson");
}

TEST(SimulateCli, AnInapplicableActionOrBadStyleIsAnInputError) {
  ProcessResult r = mdesc({"simulate", kDomain, kWorld, "--action", "place sponge1 table1 jaco"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not applicable in the initial state"), std::string::npos) << r.err;
  EXPECT_EQ(
      mdesc({"simulate", kDomain, kWorld, "--action", kPickCup, "--style", "below"}).exit_code, 2);
  EXPECT_EQ(mdesc({"simulate", kDomain, kWorld, "--action", "pick mug1 table1 jaco"}).exit_code, 2);
}

TEST(StudyScripts, TheStudyIsReproducibleAndItsEvalScriptRuns) {
  const fs::path out = fs::temp_directory_path() / "mdesc-study-test";
  fs::remove_all(out);
  ProcessOptions o;
  o.cwd = source_dir();
  o.env = {{"MDESC", mdesc_binary().string()}, {"NO_COLOR", "1"}, {"TERM", "dumb"}};
  o.timeout = std::chrono::milliseconds(120000);
  ProcessResult make = run_process(
      {"/bin/sh", "examples/kitchen/make-study.sh", out.string(), (out / "demo.ndjson").string()},
      o);
  ASSERT_EQ(make.exit_code, 0) << make.err;
  EXPECT_EQ(without_header(read_text(out / "demo.ndjson")),
            without_header(read_text(source_dir() / "examples/kitchen/pick-sponge.trace.ndjson")))
      << "examples/kitchen/pick-sponge.trace.ndjson differs from what make-study.sh generates";
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(source_dir() / "examples/kitchen/study")) {
    ++files;
    EXPECT_EQ(without_header(read_text(out / e.path().filename())),
              without_header(read_text(e.path())))
        << e.path() << " differs from what make-study.sh writes";
    EXPECT_TRUE(header_world_exists(e.path()))
        << e.path() << ": its header's world does not resolve";
  }
  EXPECT_GE(files, 10u);
  fs::remove_all(out);
  ProcessResult eval = run_process({"/bin/sh", "examples/kitchen/eval-study.sh"}, o);
  EXPECT_EQ(eval.exit_code, 0) << eval.err;
  for (const char* r : {"bayes", "argmax", "maxent", "Confusion"})
    EXPECT_NE(eval.out.find(r), std::string::npos) << r << "\n" << eval.out;
}

}  // namespace
}  // namespace mdesc::testing
