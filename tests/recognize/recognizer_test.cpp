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

TEST(Bayes, DecayCountsMovingTimeOnly) {
  RecognizerParams params;
  auto r = make_recognizer(RecognizerKind::kBayes, params);
  r->reset(2);
  std::vector<ActionEvidence> a{{0.0, {}}, {0.5, {}}};
  r->update(sample(a));
  const double p0 = r->probabilities()[0];
  // A sample whose actions all lack evidence is a no-op, whatever time it stands for.
  std::vector<ActionEvidence> none{{std::nullopt, {}}, {std::nullopt, {}}};
  r->update(sample(none, 100.0));
  EXPECT_DOUBLE_EQ(r->probabilities()[0], p0);
  // Evidence with equal costs over one tau of moving time: the log-odds shrink by e.
  std::vector<ActionEvidence> equal{{0.3, {}}, {0.3, {}}};
  r->update(sample(equal, 0.5));
  const double p1 = r->probabilities()[0];
  EXPECT_NEAR(std::log(p1 / (1 - p1)), std::log(p0 / (1 - p0)) * std::exp(-1.0), 1e-9);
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
  // No evidence: the belief of the last evidence-carrying sample stands.
  std::vector<ActionEvidence> none{{std::nullopt, {}}, {std::nullopt, {}}};
  r->update(sample(none));
  EXPECT_EQ(r->intention(), 1u);
}

TEST(Maxent, MovingTowardAGoalRaisesIt) {
  RecognizerParams params;
  auto r = make_recognizer(RecognizerKind::kMaxent, params);
  r->reset(2);
  std::vector<ActionEvidence> a{{std::nullopt, Eigen::Vector3d(1, 0, 0)},
                                {std::nullopt, Eigen::Vector3d(0, 1, 0)}};
  SampleEvidence e = sample(a);
  e.p_WE = Eigen::Vector3d::Zero();
  e.v_WE = Eigen::Vector3d(0.1, 0, 0);  // a step of 0.1 m/s x 10 ms = 1 mm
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
  for (auto k : kAllRecognizers) {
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
  for (auto k : kAllRecognizers) {
    auto r = make_recognizer(k, {});
    r->reset(5);
    std::vector<ActionEvidence> a(5);
    for (int s = 0; s < 5000; ++s) {
      for (auto& x : a) {
        x.cost = u(rng) < 0.2 ? std::nullopt : std::optional<double>(u(rng));
        x.goal_W = Eigen::Vector3d(u(rng), u(rng), u(rng));
      }
      SampleEvidence e = sample(a, u(rng) < 0.01 ? 1e6 : 0.01);
      e.v_WE = Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
      r->update(e);
      for (double p : r->probabilities()) ASSERT_TRUE(std::isfinite(p) && p >= 0 && p <= 1);
      ASSERT_NEAR(sum(r->probabilities()), 1.0, 1e-9) << recognizer_name(k) << " sample " << s;
    }
  }
}

TEST(Maxent, HorizonProjectsTheStep) {
  // With a look-ahead the step is v H: a far goal straight ahead and a near one at an angle
  // are told apart by distance, not only by angle.
  RecognizerParams params;
  params.horizon = 2.0;
  auto r = make_recognizer(RecognizerKind::kMaxent, params);
  r->reset(2);
  std::vector<ActionEvidence> a{{std::nullopt, Eigen::Vector3d(0.2, 0, 0)},
                                {std::nullopt, Eigen::Vector3d(0, 0.2, 0)}};
  SampleEvidence e = sample(a);
  e.v_WE = Eigen::Vector3d(0.1, 0, 0);
  r->update(e);
  const Eigen::Vector3d i(0.2, 0, 0);  // 0.1 m/s x 2 s
  const double d0 = i.norm() + (i - Eigen::Vector3d(0.2, 0, 0)).norm() - 0.2;
  const double d1 = i.norm() + (i - Eigen::Vector3d(0, 0.2, 0)).norm() - 0.2;
  const double expect = 1.0 / (1.0 + std::exp(-params.maxent_beta * (d1 - d0)));
  EXPECT_NEAR(r->probabilities()[0], std::min(expect, params.max_probability), 1e-9);
}

TEST(Fused, OneSampleMatchesTheFormula) {
  RecognizerParams params;
  params.fused_beta = 2;
  params.fused_beta_g = 50;
  params.fused_horizon = 0.5;
  params.switch_time = 1.0;
  params.fused_floor = 0;  // the filter's own belief (the reported floor is tested below)
  auto r = make_recognizer(RecognizerKind::kFused, params);
  r->reset(2);
  // Warm the belief away from uniform so that the switching step shows.
  std::vector<ActionEvidence> a{{0.1, Eigen::Vector3d(0.3, 0, 0)},
                                {0.6, Eigen::Vector3d(0, 0.3, 0)}};
  SampleEvidence e = sample(a, 0.02);
  e.v_WE = Eigen::Vector3d(0.1, 0.02, 0);
  r->update(e);
  const double q0 = r->probabilities()[0];
  r->update(e);
  const double h = 1 - std::exp(-0.02 / 1.0);
  const double prior0 = (1 - h) * q0 + h / 2, prior1 = (1 - h) * (1 - q0) + h / 2;
  const Eigen::Vector3d i = e.v_WE * 0.5;
  auto detour = [&](const Eigen::Vector3d& g) { return i.norm() + (i - g).norm() - g.norm(); };
  const double w_path = 50 * 0.02 / 0.5, w_cost = 2 * 0.02 / 0.01;
  const double l0 = std::log(prior0) - w_cost * 0.1 - w_path * detour(Eigen::Vector3d(0.3, 0, 0));
  const double l1 = std::log(prior1) - w_cost * 0.6 - w_path * detour(Eigen::Vector3d(0, 0.3, 0));
  EXPECT_NEAR(r->probabilities()[0], 1 / (1 + std::exp(l1 - l0)), 1e-12);
}

TEST(Fused, SwitchingKeepsTheBeliefAbleToChange) {
  auto samples_to_switch = [](double switch_time) {
    RecognizerParams params;
    params.fused_beta = 8;
    params.switch_time = switch_time;
    params.fused_floor = 0;
    auto r = make_recognizer(RecognizerKind::kFused, params);
    r->reset(2);
    std::vector<ActionEvidence> a{{0.0, {}}, {1.0, {}}}, b{{1.0, {}}, {0.0, {}}};
    for (int k = 0; k < 3000; ++k) r->update(sample(a));  // 30 s of motion toward action 0
    EXPECT_EQ(r->intention(), 0u);
    int samples = 0;
    while (r->intention() != 1u && samples < 10000) {
      r->update(sample(b));
      ++samples;
    }
    return samples;
  };
  // The switch is evidence-driven and quick: the hazard keeps action 1 within reach; without
  // it 30 s of evidence take about as long to undo.
  EXPECT_LT(samples_to_switch(2.0), 30);
  EXPECT_GT(samples_to_switch(0.0), 1000);
}

TEST(Fused, TheReportedFloorBoundsTheConfidence) {
  RecognizerParams params;
  params.fused_floor = 0.1;
  auto r = make_recognizer(RecognizerKind::kFused, params);
  r->reset(4);
  std::vector<ActionEvidence> a{{0.0, {}}, {1.0, {}}, {1.0, {}}, {1.0, {}}};
  for (int k = 0; k < 5000; ++k) r->update(sample(a));
  for (std::size_t k = 1; k < 4; ++k) EXPECT_GE(r->probabilities()[k], 0.1 / 4 - 1e-12);
  EXPECT_LE(r->probabilities()[0], 0.9 + 0.1 / 4 + 1e-12);
  EXPECT_EQ(r->intention(), 0u);
}

TEST(Recognizers, EvidenceRateDoesNotDependOnTheSampleRate) {
  // One second of the same motion at 50 Hz and at 200 Hz: the fused belief agrees.
  for (int rate : {50, 200}) {
    auto r = make_recognizer(RecognizerKind::kFused, {});
    r->reset(2);
    std::vector<ActionEvidence> a{{0.2, Eigen::Vector3d(1, 0, 0)}, {0.3, Eigen::Vector3d(0, 1, 0)}};
    SampleEvidence e = sample(a, 1.0 / rate);
    e.v_WE = Eigen::Vector3d(0.1, 0.05, 0);
    for (int k = 0; k < rate / 5; ++k) r->update(e);  // 0.2 s
    static double first = -1;
    if (first < 0)
      first = r->probabilities()[0];
    else
      EXPECT_NEAR(r->probabilities()[0], first, 0.02);
  }
}

TEST(Recognizers, NamesRoundTrip) {
  for (auto k : kAllRecognizers) EXPECT_EQ(parse_recognizer(recognizer_name(k)), k);
  EXPECT_FALSE(parse_recognizer("bayesian").has_value());
}

}  // namespace
}  // namespace mdesc::recognize
