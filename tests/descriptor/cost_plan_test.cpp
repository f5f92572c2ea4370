// CostPlan, the batch path of scoring: every number it gives must be the bits the one-call
// reference (call_cost / evaluate_prepared, i.e. evaluate_kernel) gives for the same call.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "../../src/descriptor/kernel.hpp"
#include "mdesc/descriptor/motion_table.hpp"
#include "support/alloc_counter.hpp"

namespace mdesc::descriptor {
namespace {

using D = DescriptorId;
using Eigen::Vector3d;
using Kernel = CostPlan::Kernel;

std::string object_name(std::size_t n) { return std::string(1, 'o').append(std::to_string(n)); }

// A store of seeded random points, lines, planes and frames, some tiny or huge, some lines
// and planes through the sample positions used below (distances below eps_d, points on axes).
struct RandomWorld {
  std::mt19937 rng{2024};
  std::uniform_real_distribution<double> u{-1.0, 1.0};
  GeometryStore geo;
  std::vector<GeometryId> ids;

  Vector3d rv(double scale = 1.0) { return scale * Vector3d(u(rng), u(rng), u(rng)); }

  RandomWorld() {
    for (std::size_t n = 0; n < 240; ++n) {
      const double scale = n % 17 == 0 ? 1e-4 : n % 23 == 0 ? 1e3 : 1.0;
      const Vector3d base = n % 11 == 0 ? Vector3d::Zero() : rv(scale);
      switch (n % 4) {
        case 0:
          ids.push_back(geo.add(object_name(n), "x", PointAttr{base}));
          break;
        case 1:
          ids.push_back(geo.add(object_name(n), "x", LineAttr{base, base + rv(scale)}));
          break;
        case 2:
          ids.push_back(
              geo.add(object_name(n), "x", PlaneAttr{base, base + rv(scale), base + rv(scale)}));
          break;
        default:
          ids.push_back(geo.add(
              object_name(n), "x",
              FrameAttr{base,
                        Eigen::Quaterniond(1.0 + u(rng), u(rng), u(rng), u(rng)).normalized()}));
      }
    }
  }

  // Moving, idle, angular-only, and at the origin (on some lines and within eps_d of points).
  MotionSample sample(int k) {
    MotionSample s;
    s.p_WE = k % 5 == 0 ? Vector3d::Zero() : rv();
    s.v_WE = k % 7 == 3 ? rv(1e-4) : rv(0.3);
    s.w_WE = k % 3 == 0 ? rv(2.0) : Vector3d::Zero();
    return s;
  }
};

// One action per (descriptor, geometry, number) that check_call accepts; the action's cost is
// then its one call's cost exactly ((1 c) / 1 = c).
std::vector<GroundedCall> single_calls(RandomWorld& w) {
  std::vector<GroundedCall> calls;
  const double numbers[] = {0.0, 30.0, 90.0, 135.0, 180.0};
  for (const GeometryId g : w.ids)
    for (int d = 0; d <= static_cast<int>(D::kReachable); ++d) {
      GroundedCall c{static_cast<D>(d), 1.0, g, numbers[g % 5]};
      if (check_call(w.geo, c)) calls.push_back(c);
    }
  return calls;
}

// A table with one action per call, in order.
struct OneActionPerCall {
  MotionTable table;
  std::vector<ActionIndex> actions;
  OneActionPerCall(const std::vector<GroundedCall>& calls, const GeometryStore& geo) {
    for (const GroundedCall& c : calls) actions.push_back(table.add_action(std::span(&c, 1), geo));
  }
};

void expect_same_as_reference(const RandomWorld& w, const std::vector<GroundedCall>& calls,
                              const std::vector<ActionCost>& out, const MotionSample& ms,
                              const CostOptions& opt) {
  const PreparedSample s = prepare(ms, opt.thresholds);
  for (std::size_t a = 0; a < calls.size(); ++a) {
    const GroundedCall& c = calls[a];
    SCOPED_TRACE(std::string(info(c.id).name) + " " +
                 std::string(kind_name(w.geo.kind(c.geometry))) + " #" + std::to_string(a));
    if (c.id == D::kReachable) {
      EXPECT_EQ(out[a].evidence,
                w.geo.gate_open(c.geometry) ? Evidence::kNone : Evidence::kExcluded);
      continue;
    }
    const CallEvaluation e =
        evaluate_prepared(c.id, w.geo.prepared(c.geometry), c.number, s, opt.thresholds);
    const std::optional<double> ref =
        call_cost(c.id, w.geo.prepared(c.geometry), c.number, s, opt.thresholds);
    if (!ref) {
      EXPECT_EQ(out[a].evidence, Evidence::kNone);
      continue;
    }
    ASSERT_EQ(out[a].evidence, Evidence::kCost);
    double want = *ref;
    if (opt.lambda != 0.0 && c.id == D::kDirectionOf) {
      const double d = e.target_W ? e.distance_m : INFINITY;
      want += opt.lambda * (!std::isfinite(d) ? 1.0 : d + opt.d0 > 0.0 ? d / (d + opt.d0) : 0.0);
    }
    EXPECT_EQ(out[a].cost, want);  // the same bits, not merely close
  }
}

TEST(CostPlan, EveryKernelGivesTheReferenceBitsOnRandomGeometry) {
  RandomWorld w;
  ReachabilityModel reach;
  reach.sphere = ReachabilityModel::Sphere{{0, 0, 0}, 0.2, 0.9};
  w.geo.set_reachability(reach);
  const std::vector<GroundedCall> calls = single_calls(w);
  const OneActionPerCall t(calls, w.geo);
  const std::vector<ActionIndex>& actions = t.actions;
  CostPlan plan;
  t.table.plan(actions, plan);
  EXPECT_EQ(plan.action_count(), calls.size());
  EXPECT_EQ(plan.distinct_calls(), calls.size());
  std::vector<ActionCost> out(actions.size());
  CostOptions opt;
  for (int k = 0; k < 60; ++k) {
    opt.lambda = k % 2 ? 0.4 : 0.0;
    const MotionSample ms = w.sample(k);
    plan.cost(w.geo, prepare(ms, opt.thresholds), opt, out);
    expect_same_as_reference(w, calls, out, ms, opt);
    if (HasFatalFailure()) return;
  }
  // Every batch kernel (and the per-call one) was part of it.
  const auto sizes = plan.kernel_sizes();
  for (std::size_t k = 0; k < CostPlan::kKernelCount; ++k)
    EXPECT_GT(sizes[k], 0u) << "kernel " << k;
}

TEST(CostPlan, AgreesWithTheSpanEntryPointOnSharedWeightedCalls) {
  RandomWorld w;
  const std::vector<GroundedCall> singles = single_calls(w);
  std::uniform_int_distribution<std::size_t> pick(0, singles.size() - 1);
  std::uniform_int_distribution<int> count(0, 4);
  MotionTable table;
  std::vector<ActionIndex> actions;
  for (int a = 0; a < 400; ++a) {
    std::vector<GroundedCall> calls;
    for (int n = count(w.rng); n > 0; --n) {
      GroundedCall c = singles[pick(w.rng)];
      c.weight = 0.25 + w.u(w.rng) * 0.2;
      calls.push_back(c);
    }
    actions.push_back(table.add_action(calls, w.geo));
  }
  actions.push_back(actions[7]);  // repeats are allowed
  CostPlan plan;
  table.plan(actions, plan);
  EXPECT_LT(plan.distinct_calls(), 4 * actions.size());
  std::vector<ActionCost> by_plan(actions.size()), by_span(actions.size());
  CostScratch scratch;
  CostOptions opt;
  opt.lambda = 0.3;
  for (int k = 0; k < 20; ++k) {
    const MotionSample ms = w.sample(k);
    plan.cost(w.geo, prepare(ms, opt.thresholds), opt, by_plan);
    table.cost_actions(w.geo, ms, opt, actions, by_span, scratch);
    for (std::size_t a = 0; a < actions.size(); ++a) {
      EXPECT_EQ(by_plan[a].evidence, by_span[a].evidence);
      EXPECT_EQ(by_plan[a].cost, by_span[a].cost);
      // ... and the weighted mean of the reference costs, as man/mdesc-descriptors.7 defines it.
      double sum = 0, sum_w = 0;
      for (const GroundedCall& c : table.calls(actions[a]))
        if (auto e = evaluate_call(c.id, w.geo.value(c.geometry), c.number, ms).cost) {
          sum += c.weight * *e;
          sum_w += c.weight;
        }
      if (by_plan[a].evidence == Evidence::kCost && !table.first_direction_target(actions[a])) {
        EXPECT_NEAR(by_plan[a].cost, sum / sum_w, 1e-12);
      }
    }
    EXPECT_EQ(by_plan[actions.size() - 1].cost, by_plan[7].cost);
  }
}

TEST(CostPlan, FollowsStoreUpdatesIncludingAChangeOfKind) {
  GeometryStore geo;
  const GeometryId target = geo.add("cup1", "x", LineAttr{{1, 0, 0}, {1, 0, 1}});
  MotionTable table;
  const GroundedCall calls[] = {{D::kDirectionOf, 1.0, target}};
  const ActionIndex a = table.add_action(calls, geo);
  CostPlan plan;
  table.plan(std::span(&a, 1), plan);
  std::vector<ActionCost> out(1);
  MotionSample ms;
  ms.v_WE = {0.1, 0, 0};
  const PreparedSample s = prepare(ms);
  plan.cost(geo, s, CostOptions{}, out);
  EXPECT_EQ(out[0].cost, 0.0);  // straight at the line
  EXPECT_EQ(plan.kernel_sizes()[static_cast<std::size_t>(Kernel::kTowardLine)], 1u);
  ASSERT_TRUE(geo.update(target, LineAttr{{-1, 0, 0}, {-1, 0, 1}}));
  plan.cost(geo, s, CostOptions{}, out);
  EXPECT_EQ(out[0].cost, 1.0);  // it moved behind the hand
  // add() of an existing pair may change its kind: the call moves to the point kernel.
  geo.add("cup1", "x", PointAttr{{0, 1, 0}});
  plan.cost(geo, s, CostOptions{}, out);
  EXPECT_EQ(out[0].cost, *call_cost(D::kDirectionOf, geo.prepared(target), 0.0, s));
  EXPECT_EQ(plan.kernel_sizes()[static_cast<std::size_t>(Kernel::kTowardAnchor)], 1u);
  // A plane target has no batch form: costed one by one, same number.
  geo.add("cup1", "x", PlaneAttr{{0, 2, 0}, {1, 2, 0}, {1, 2, 1}});
  plan.cost(geo, s, CostOptions{}, out);
  EXPECT_EQ(out[0].cost, *call_cost(D::kDirectionOf, geo.prepared(target), 0.0, s));
  EXPECT_EQ(plan.kernel_sizes()[static_cast<std::size_t>(Kernel::kOneByOne)], 1u);
}

TEST(CostPlan, StaysValidWhenTheTableGrowsAndRejectsForeignActions) {
  GeometryStore geo;
  const GeometryId p = geo.add("cup1", "top", PointAttr{{1, 0, 0}});
  const GeometryId l = geo.add("cup1", "axis", LineAttr{{0, 0, 0}, {0, 0, 1}});
  MotionTable table;
  const GroundedCall first[] = {{D::kDirectionOf, 1.0, p}, {D::kPerpendicularTo, 2.0, l}};
  const ActionIndex a = table.add_action(first, geo);
  CostPlan plan;
  table.plan(std::span(&a, 1), plan);
  for (int n = 0; n < 50; ++n) {  // the table's storage moves
    const GroundedCall more[] = {{D::kParallelTo, 1.0 + n, l}};
    table.add_action(more, geo);
  }
  std::vector<ActionCost> out(1), again(1);
  MotionSample ms;
  ms.v_WE = {0.1, 0.05, 0.02};
  plan.cost(geo, prepare(ms), CostOptions{}, out);
  CostScratch scratch;
  table.cost_actions(geo, ms, CostOptions{}, std::span(&a, 1), again, scratch);
  EXPECT_EQ(out[0].cost, again[0].cost);
  const ActionIndex missing = 999;
  EXPECT_THROW(table.plan(std::span(&missing, 1), plan), std::invalid_argument);
  std::vector<ActionCost> too_short;
  table.plan(std::span(&a, 1), plan);
  EXPECT_THROW(plan.cost(geo, prepare(ms), CostOptions{}, too_short), std::invalid_argument);
}

TEST(CostPlan, CostingAllocatesNothingOnceLaidOut) {
  RandomWorld w;
  const std::vector<GroundedCall> calls = single_calls(w);
  const OneActionPerCall t(calls, w.geo);
  const std::vector<ActionIndex>& actions = t.actions;
  CostPlan plan;
  t.table.plan(actions, plan);
  std::vector<ActionCost> out(actions.size());
  const PreparedSample s = prepare(w.sample(1));
  plan.cost(w.geo, s, CostOptions{}, out);
  const auto before = test::allocation_count();
  for (int n = 0; n < 20; ++n) plan.cost(w.geo, s, CostOptions{}, out);
  // An object update lays the columns out again, in the memory it already has.
  ASSERT_TRUE(w.geo.update(w.ids[0], PointAttr{{0.5, 0.5, 0.5}}));
  plan.cost(w.geo, s, CostOptions{}, out);
  EXPECT_EQ(test::allocation_count(), before);
}

// The branch-free atan2 the kernels share: a few ulp from std::atan2 on [0, pi], and 0 or pi
// (by the sign of x) where max(y, |x|) is 0, infinite or NaN.
TEST(Atan2Nonneg, CloseToStdAtan2AndFiniteOnSpecialInputs) {
  using detail::atan2_nonneg;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0), e(-300.0, 300.0);
  for (int n = 0; n < 200000; ++n) {
    const double y = std::abs(u(rng)) * std::pow(10.0, n % 2 ? e(rng) : 0.0);
    const double x = u(rng) * std::pow(10.0, n % 3 ? e(rng) : 0.0);
    const double want = std::atan2(y, x);
    const double ulp = std::nextafter(std::max(want, 1e-300), INFINITY) - std::max(want, 1e-300);
    ASSERT_NEAR(atan2_nonneg(y, x), want, 8 * ulp) << y << " " << x;
  }
  constexpr double kPi = std::numbers::pi;
  EXPECT_EQ(atan2_nonneg(0.0, 0.0), 0.0);
  EXPECT_EQ(atan2_nonneg(0.0, -0.0), 0.0);
  EXPECT_EQ(atan2_nonneg(0.0, -1.0), kPi);
  EXPECT_EQ(atan2_nonneg(INFINITY, 1.0), 0.0);
  EXPECT_EQ(atan2_nonneg(INFINITY, -1.0), kPi);
  EXPECT_EQ(atan2_nonneg(1.0, INFINITY), 0.0);
  EXPECT_EQ(atan2_nonneg(1.0, -INFINITY), kPi);
  EXPECT_EQ(atan2_nonneg(NAN, -1.0), kPi);
  EXPECT_EQ(atan2_nonneg(NAN, 1.0), 0.0);
  EXPECT_TRUE(std::isfinite(atan2_nonneg(1.0, NAN)));
  EXPECT_EQ(atan2_nonneg(1.0, 1.0), std::atan(1.0));  // the table's anchor, exactly
  EXPECT_EQ(atan2_nonneg(1.0, 0.0), kPi / 2);
}

}  // namespace
}  // namespace mdesc::descriptor
