#include "mdesc/recognize/recognizer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

namespace mdesc::recognize {
namespace {

SampleEvidence sample(const std::vector<ActionEvidence>& a, double dt = 0.01) {
  SampleEvidence e;
  e.dt = dt;
  e.actions = a;
  e.linear_idle = false;
  return e;
}

double sum(std::span<const double> p) { return std::accumulate(p.begin(), p.end(), 0.0); }

TEST(NormalizeLog, SumsToOneAndSurvivesInfinities) {
  std::vector<double> x{0, -1e300, -INFINITY, 3}, p(4);
  normalize_log(x, p);
  EXPECT_NEAR(sum(p), 1.0, 1e-12);
  EXPECT_EQ(p[2], 0.0);
  std::vector<double> all_inf{-INFINITY, -INFINITY}, q(2);
  normalize_log(all_inf, q);
  EXPECT_DOUBLE_EQ(q[0], 0.5);
}

TEST(Bayes, OneSampleMatchesTheFormula) {
  RecognizerParams params;  // beta 8, tau 0.5
  auto r = make_recognizer(RecognizerKind::kBayes, params);
  r->reset(2);
  std::vector<ActionEvidence> a{{0.0, {}}, {1.0, {}}};
  r->update(sample(a));
  // L = g * (-ln 2) - 8 c; the common g*(-ln 2) cancels in normalisation.
  EXPECT_NEAR(r->probabilities()[0], 1.0 / (1.0 + std::exp(-8.0)), 1e-12);
  EXPECT_EQ(r->intention(), 0u);
}

TEST(Bayes, IdleSamplesDecayTowardUniform) {
  RecognizerParams params;
  auto r = make_recognizer(RecognizerKind::kBayes, params);
  r->reset(2);
  std::vector<ActionEvidence> a{{0.0, {}}, {0.5, {}}};
  r->update(sample(a));
  const double p0 = r->probabilities()[0];
  std::vector<ActionEvidence> none{{std::nullopt, {}}, {std::nullopt, {}}};
  r->update(sample(none, 0.5));  // one tau: log-odds shrink by e
  const double logodds0 = std::log(p0 / (1 - p0));
  const double p1 = r->probabilities()[0];
  EXPECT_NEAR(std::log(p1 / (1 - p1)), logodds0 * std::exp(-1.0), 1e-9);
  for (int k = 0; k < 200; ++k) r->update(sample(none, 0.1));
  EXPECT_NEAR(r->probabilities()[0], 0.5, 1e-6);
  // 0.5 each: the top action meets the 0.5 threshold only by ties; index 0 wins ties.
  EXPECT_EQ(r->intention(), 0u);
}

TEST(Bayes, MissingEvidenceIsNeutral) {
  auto r = make_recognizer(RecognizerKind::kBayes, {});
  r->reset(3);
  // Action 2 has no defined call: it must not win just because it has no cost.
  std::vector<ActionEvidence> a{{0.1, {}}, {0.9, {}}, {std::nullopt, {}}};
  for (int k = 0; k < 50; ++k) r->update(sample(a));
  EXPECT_EQ(r->intention(), 0u);
  EXPECT_GT(r->probabilities()[0], r->probabilities()[2]);
  EXPECT_GT(r->probabilities()[2], r->probabilities()[1]);
}

TEST(Argmax, LeastCostWinsWithoutMemory) {
  auto r = make_recognizer(RecognizerKind::kArgmax, {});
  r->reset(2);
  std::vector<ActionEvidence> a{{0.2, {}}, {0.3, {}}};
  for (int k = 0; k < 100; ++k) r->update(sample(a));
  EXPECT_EQ(r->intention(), 0u);
  std::vector<ActionEvidence> b{{0.3, {}}, {0.29, {}}};
  r->update(sample(b));
  EXPECT_EQ(r->intention(), 1u);  // one sample flips it: no memory
  std::vector<ActionEvidence> none{{std::nullopt, {}}, {std::nullopt, {}}};
  r->update(sample(none));
  EXPECT_FALSE(r->intention().has_value());
}

TEST(Maxent, MovingTowardAGoalRaisesIt) {
  RecognizerParams params;
  auto r = make_recognizer(RecognizerKind::kMaxent, params);
  r->reset(2);
  std::vector<ActionEvidence> a{{std::nullopt, Eigen::Vector3d(1, 0, 0)},
                                {std::nullopt, Eigen::Vector3d(0, 1, 0)}};
  SampleEvidence e = sample(a);
  e.p_WE = Eigen::Vector3d::Zero();
  e.i_W = Eigen::Vector3d(0.001, 0, 0);
  r->update(e);
  // Detour toward goal 0 is 0; toward goal 1 it is |i| + d(i, g1) - 1.
  const double detour1 = 0.001 + std::sqrt(0.001 * 0.001 + 1.0) - 1.0;
  const double expect = 1.0 / (1.0 + std::exp(-params.maxent_beta * detour1));
  EXPECT_NEAR(r->probabilities()[0], expect, 1e-9);
  for (int k = 0; k < 20000; ++k) r->update(e);
  EXPECT_NEAR(r->probabilities()[0], params.max_probability, 1e-12);  // capped
  EXPECT_NEAR(sum(r->probabilities()), 1.0, 1e-12);
}

TEST(Recognizers, SingleFeasibleActionIsRecognizedSymbolically) {
  for (auto k : {RecognizerKind::kArgmax, RecognizerKind::kBayes, RecognizerKind::kMaxent}) {
    auto r = make_recognizer(k, {});
    r->reset(1);
    std::vector<ActionEvidence> none{{std::nullopt, {}}};
    r->update(sample(none));
    EXPECT_EQ(r->intention(), 0u) << recognizer_name(k);
  }
}

TEST(Recognizers, RandomInputsKeepProbabilitiesFinite) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (auto k : {RecognizerKind::kArgmax, RecognizerKind::kBayes, RecognizerKind::kMaxent}) {
    auto r = make_recognizer(k, {});
    r->reset(5);
    std::vector<ActionEvidence> a(5);
    for (int s = 0; s < 5000; ++s) {
      for (auto& x : a) {
        x.cost = u(rng) < 0.2 ? std::nullopt : std::optional<double>(u(rng));
        x.goal_W = Eigen::Vector3d(u(rng), u(rng), u(rng));
      }
      SampleEvidence e = sample(a, u(rng) < 0.01 ? 1e6 : 0.01);
      e.i_W = Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5) * 0.01;
      r->update(e);
      for (double p : r->probabilities()) ASSERT_TRUE(std::isfinite(p) && p >= 0 && p <= 1);
      ASSERT_NEAR(sum(r->probabilities()), 1.0, 1e-9);
    }
  }
}

TEST(Recognizers, NamesRoundTrip) {
  for (auto k : {RecognizerKind::kArgmax, RecognizerKind::kBayes, RecognizerKind::kMaxent})
    EXPECT_EQ(parse_recognizer(recognizer_name(k)), k);
  EXPECT_FALSE(parse_recognizer("bayesian").has_value());
}

}  // namespace
}  // namespace mdesc::recognize
