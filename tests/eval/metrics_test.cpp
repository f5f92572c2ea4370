#include "mdesc/eval/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mdesc::eval {
namespace {

/// A sample whose top strictly leads on evidence (what counts for top-1).
ScoredSample s(double t, std::optional<std::string> label, std::optional<std::string> top,
               std::optional<std::string> intention, double p_truth, double brier = 0) {
  ScoredSample x{t, std::move(label), std::move(top), std::move(intention), p_truth, brier};
  x.top_strict = true;
  x.evidence_backed = true;
  return x;
}

/// A labelled sample for the calibration statistics: top `top` with probability `confidence`.
ScoredSample calibrated(double t, const std::string& label, const std::string& top,
                        double confidence) {
  ScoredSample x = s(t, label, top, top, label == top ? confidence : 0.0);
  x.confidence = confidence;
  return x;
}

// One trace, two segments:
//  A for t = 0..0.4 (5 samples): top B, B, A, A, A ; intention -, B, A, A, A
//  null for t = 0.5 (1 sample)
//  B for t = 0.6..0.9 (4 samples): top B, A, B, B ; intention B, A, B, -
void add_known(Metrics& m) {
  TraceAccumulator acc(m);
  acc.add(s(0.0, "A", "B", std::nullopt, 0.2, 0.5));
  acc.add(s(0.1, "A", "B", "B", 0.3, 0.5));
  acc.add(s(0.2, "A", "A", "A", 0.6, 0.5));
  acc.add(s(0.3, "A", "A", "A", 0.8, 0.5));
  acc.add(s(0.4, "A", "A", "A", 0.9, 0.5));
  acc.add(s(0.5, std::nullopt, "A", std::nullopt, 0.0));
  acc.add(s(0.6, "B", "B", "B", 0.7, 0.1));
  acc.add(s(0.7, "B", "A", "A", 0.0, 0.1));
  acc.add(s(0.8, "B", "B", "B", 0.9, 0.1));
  acc.add(s(0.9, "B", "B", std::nullopt, 0.6, 0.1));
  acc.finish();
}

Metrics known() {
  Metrics m;
  add_known(m);
  return m;
}

TEST(Metrics, KnownTraceGivesKnownNumbers) {
  Metrics m = known();
  EXPECT_EQ(m.samples, 9u);
  EXPECT_EQ(m.top1_correct, 6u);       // A: 3, B: 3
  EXPECT_EQ(m.intention_correct, 5u);  // A: 3, B: 2
  EXPECT_EQ(m.uncertain, 2u);
  EXPECT_EQ(m.null_samples, 1u);
  EXPECT_EQ(m.null_uncertain, 1u);
  EXPECT_EQ(m.segments, 2u);
  // A segment (0..0.4): checkpoints at 0.04, 0.12, 0.2, 0.28, 0.4 -> samples 0, 1, 2, 2, 4.
  // B segment (0.6..0.9): at 0.63, 0.69, 0.75, 0.81, 0.9 -> samples 6, 6, 7, 8, 9.
  EXPECT_EQ(m.checkpoint_correct[0], 1u);  // A wrong, B right
  EXPECT_EQ(m.checkpoint_correct[1], 1u);
  EXPECT_EQ(m.checkpoint_correct[2], 1u);  // A right, B wrong
  EXPECT_EQ(m.checkpoint_correct[3], 2u);  // A right (sample 2), B right (sample 8)
  EXPECT_EQ(m.checkpoint_correct[4], 2u);
  ASSERT_EQ(m.time_to_first.size(), 2u);
  EXPECT_NEAR(m.time_to_first[0], 0.2, 1e-12);
  EXPECT_NEAR(m.time_to_first[1], 0.0, 1e-12);
  EXPECT_NEAR(m.time_to_stable[0], 0.2, 1e-12);
  EXPECT_NEAR(m.time_to_stable[1], 0.2, 1e-12);
  EXPECT_EQ(m.confusion["A"]["uncertain"], 1u);
  EXPECT_EQ(m.confusion["A"]["B"], 1u);
  EXPECT_EQ(m.confusion["A"]["A"], 3u);
  EXPECT_EQ(m.confusion["B"]["A"], 1u);

  Summary sum = summarize(m);
  EXPECT_NEAR(sum.top1_accuracy, 6.0 / 9, 1e-12);
  EXPECT_NEAR(sum.mean_p_truth, (0.2 + 0.3 + 0.6 + 0.8 + 0.9 + 0.7 + 0 + 0.9 + 0.6) / 9, 1e-12);
  const double ll =
      -(std::log(0.2) + std::log(0.3) + std::log(0.6) + std::log(0.8) + std::log(0.9) +
        std::log(0.7) + std::log(kMinProbability) + std::log(0.9) + std::log(0.6)) /
      9;
  EXPECT_NEAR(sum.log_loss, ll, 1e-12);
  EXPECT_NEAR(sum.brier, (5 * 0.5 + 4 * 0.1) / 9, 1e-12);
  ASSERT_EQ(sum.per_action.size(), 2u);
  // A: predicted A 3 (from A) + 1 (from B) = 4, tp 3, support 5.
  EXPECT_EQ(sum.per_action[0].action, "A");
  EXPECT_NEAR(sum.per_action[0].precision, 3.0 / 4, 1e-12);
  EXPECT_NEAR(sum.per_action[0].recall, 3.0 / 5, 1e-12);
  // B: predicted B 1 (from A) + 2 (from B) = 3, tp 2, support 4.
  EXPECT_NEAR(sum.per_action[1].precision, 2.0 / 3, 1e-12);
  EXPECT_NEAR(sum.per_action[1].recall, 2.0 / 4, 1e-12);
  EXPECT_NEAR(*sum.median_time_to_first, 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(sum.reached_stable_rate, 1.0);
}

TEST(Metrics, NeverRankedFirstIsRecordedAsNever) {
  Metrics m;
  TraceAccumulator acc(m);
  acc.add(s(0, "A", "B", "B", 0.1));
  acc.add(s(1, "A", "A", "A", 0.9));
  acc.add(s(2, "A", "B", "B", 0.1));  // first at 1 s but not stable at the end
  acc.finish();
  EXPECT_NEAR(m.time_to_first[0], 1.0, 1e-12);
  EXPECT_EQ(m.time_to_stable[0], -1.0);
  Summary sum = summarize(m);
  EXPECT_FALSE(sum.median_time_to_stable.has_value());
  EXPECT_DOUBLE_EQ(sum.reached_stable_rate, 0.0);
}

TEST(Metrics, MergeEqualsOneRun) {
  // Two traces accumulated in one run vs. one trace per run, merged.
  Metrics both;
  add_known(both);
  add_known(both);
  Metrics a = known(), b = known();
  a.merge(b);
  EXPECT_EQ(a.samples, both.samples);
  EXPECT_EQ(a.confusion, both.confusion);
  EXPECT_EQ(a.time_to_first, both.time_to_first);
  EXPECT_DOUBLE_EQ(a.sum_log_loss, both.sum_log_loss);
  EXPECT_EQ(a.samples, 18u);
}

TEST(Metrics, ATieAtTheTopIsAMissWhateverTheTieBreaking) {
  // The engine's top() is the first of the tied actions; an alphabetical accident is not a
  // recognition. Every sample below would have counted before ties were misses.
  Metrics m;
  TraceAccumulator acc(m);
  for (int k = 0; k < 4; ++k) {
    ScoredSample x = s(k * 0.1, "A", "A", std::nullopt, 0.5);
    x.top_strict = false;  // A and B at 0.5 each
    x.confidence = 0.5;
    acc.add(x);
  }
  acc.finish();
  EXPECT_EQ(m.top1_correct, 0u);
  EXPECT_EQ(m.top_tied, 4u);
  for (auto c : m.checkpoint_correct) EXPECT_EQ(c, 0u);
  ASSERT_EQ(m.time_to_first.size(), 1u);
  EXPECT_EQ(m.time_to_first[0], -1.0);
  EXPECT_EQ(m.time_to_stable[0], -1.0);
  EXPECT_EQ(m.calibration[5].count, 4u);
  EXPECT_EQ(m.calibration[5].correct, 0u);
}

TEST(Metrics, ATopNoEvidenceHasMovedIsAMissAndAnUnmarkedSampleIsNotCredited) {
  Metrics m;
  TraceAccumulator acc(m);
  ScoredSample unbacked = s(0, "A", "A", std::nullopt, 0.6);
  unbacked.evidence_backed = false;
  acc.add(unbacked);
  ScoredSample plain;  // says nothing about ties or evidence: not credited
  plain.t = 0.1;
  plain.label = "A";
  plain.top = "A";
  acc.add(plain);
  acc.add(s(0.2, "A", "A", "A", 0.9));
  acc.finish();
  EXPECT_EQ(m.top1_correct, 1u);
  EXPECT_EQ(m.top_unbacked, 2u);
  EXPECT_NEAR(m.time_to_first[0], 0.2, 1e-12);
}

TEST(Metrics, CalibrationBinsAreEqualWidthWithOneInTheLast) {
  EXPECT_EQ(calibration_bin(0.0), 0u);
  EXPECT_EQ(calibration_bin(0.05), 0u);
  EXPECT_EQ(calibration_bin(0.1), 1u);
  EXPECT_EQ(calibration_bin(0.55), 5u);
  EXPECT_EQ(calibration_bin(0.99), 9u);
  EXPECT_EQ(calibration_bin(1.0), 9u);
  EXPECT_EQ(calibration_bin(-0.5), 0u);
  EXPECT_EQ(calibration_bin(std::nan("")), 0u);
}

TEST(Metrics, APerfectlyCalibratedAccumulationHasEceZero) {
  // Bin 7: four samples at 0.75, three right. Bin 5: two at 0.5, one right.
  Metrics m;
  TraceAccumulator acc(m);
  const char* tops[] = {"A", "A", "A", "B"};
  for (int k = 0; k < 4; ++k) acc.add(calibrated(k * 0.1, "A", tops[k], 0.75));
  acc.add(calibrated(0.4, "A", "A", 0.5));
  acc.add(calibrated(0.5, "A", "B", 0.5));
  acc.finish();
  EXPECT_EQ(m.calibration[7], (CalibrationBin{4, 3.0, 3}));
  EXPECT_EQ(m.calibration[5], (CalibrationBin{2, 1.0, 1}));
  EXPECT_EQ(summarize(m).ece, 0.0);
}

TEST(Metrics, AnOverConfidentAccumulationHasTheKnownEce) {
  // Ten samples at 0.9, half right: accuracy 0.5 against confidence 0.9, ECE 0.4.
  Metrics m;
  TraceAccumulator acc(m);
  for (int k = 0; k < 10; ++k) acc.add(calibrated(k * 0.1, "A", k % 2 ? "A" : "B", 0.9));
  acc.finish();
  EXPECT_NEAR(summarize(m).ece, 0.4, 1e-12);
  // Two bins: 4 at 0.95 with 2 right (gap 1.8) and 6 at 0.35 with 3 right (gap 0.9): 2.7 / 10.
  Metrics two;
  TraceAccumulator acc2(two);
  for (int k = 0; k < 4; ++k) acc2.add(calibrated(k, "A", k < 2 ? "A" : "B", 0.95));
  for (int k = 0; k < 6; ++k) acc2.add(calibrated(10 + k, "A", k < 3 ? "A" : "B", 0.35));
  acc2.finish();
  EXPECT_NEAR(summarize(two).ece, 0.27, 1e-12);
  // A sample with nothing feasible has no top probability and stays out of the bins.
  acc2.add(s(20, "A", std::nullopt, std::nullopt, 0.0));
  acc2.finish();
  EXPECT_NEAR(summarize(two).ece, 0.27, 1e-12);
  EXPECT_EQ(two.samples, 11u);
}

TEST(Metrics, CommitsCountTheRecognizedAndAnUnresolvedEventIsAMiss) {
  Metrics m;
  TraceAccumulator acc(m);
  acc.add(s(0.0, "A", "A", "A", 0.9));
  acc.add_commit("A", "A");  // recognized
  acc.add(s(0.1, "B", "A", "A", 0.1));
  acc.add_commit("B", "A");           // committed B, had recognized A
  acc.add_commit(std::nullopt, "B");  // grasp with an uncertain intention: nothing committed
  acc.add_commit("C", std::nullopt);  // nothing recognized on evidence before it
  acc.finish();
  EXPECT_EQ(m.commits, 4u);
  EXPECT_EQ(m.commits_recognized, 1u);
  EXPECT_EQ(m.segments, 2u);  // each commit closed the segment before it
  EXPECT_NEAR(summarize(m).recognized_at_commit, 0.25, 1e-12);
}

TEST(Metrics, MergeAddsCommitsAndCalibrationBinsExactly) {
  auto one = [](Metrics& m) {
    TraceAccumulator acc(m);
    acc.add(calibrated(0, "A", "A", 0.8));
    acc.add(calibrated(0.1, "A", "B", 0.3));
    acc.add_commit("A", "A");
    acc.finish();
  };
  Metrics both, a, b;
  one(both);
  one(both);
  one(a);
  one(b);
  a.merge(b);
  EXPECT_EQ(a.commits, both.commits);
  EXPECT_EQ(a.commits_recognized, both.commits_recognized);
  for (std::size_t k = 0; k < kCalibrationBins; ++k)
    EXPECT_EQ(a.calibration[k], both.calibration[k]) << k;
  EXPECT_EQ(summarize(a).ece, summarize(both).ece);
}

TEST(Metrics, EmptyInputGivesFiniteZeros) {
  Summary sum = summarize(Metrics{});
  EXPECT_EQ(sum.top1_accuracy, 0.0);
  EXPECT_EQ(sum.log_loss, 0.0);
  EXPECT_EQ(sum.ece, 0.0);
  EXPECT_EQ(sum.recognized_at_commit, 0.0);
  EXPECT_TRUE(sum.per_action.empty());
}

}  // namespace
}  // namespace mdesc::eval
