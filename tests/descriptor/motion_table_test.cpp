#include "mdesc/descriptor/motion_table.hpp"

#include <gtest/gtest.h>

#include <random>

#include "support/alloc_counter.hpp"

namespace mdesc::descriptor {
namespace {

using D = DescriptorId;
using Eigen::Vector3d;

MotionSample moving(Vector3d v, Vector3d p = Vector3d::Zero(), Vector3d w = Vector3d::Zero()) {
  MotionSample s;
  s.p_WE = p;
  s.v_WE = v;
  s.w_WE = w;
  return s;
}

// "o<n>" (built with append: GCC 12 warns falsely on "o" + std::to_string(n), -Wrestrict).
std::string fmt_object(int n) { return std::string(1, 'o').append(std::to_string(n)); }

struct Kitchen {
  GeometryStore geo;
  GeometryId sponge_axis, table_roi, cup_top, cup_frame;
  Kitchen() {
    sponge_axis = geo.add("sponge1", "axis", LineAttr{{0.5, 0.2, 0.0}, {0.5, 0.2, 0.04}});
    table_roi =
        geo.add("table1", "roi", PlaneAttr{{0.3, -0.3, 0.0}, {0.3, 0.3, 0.0}, {0.8, 0.3, 0.0}});
    cup_top = geo.add("cup1", "top", PointAttr{{0.45, -0.10, 0.10}});
    cup_frame = geo.add("cup1", "pouring-frame",
                        FrameAttr{{0.45, -0.10, 0.15}, Eigen::Quaterniond::Identity()});
  }
};

TEST(GeometryStore, FindsEntriesByObjectAndAttribute) {
  Kitchen k;
  EXPECT_EQ(k.geo.size(), 4u);
  EXPECT_EQ(k.geo.find("cup1", "top"), k.cup_top);
  EXPECT_EQ(k.geo.find("cup1", "axis"), std::nullopt);
  EXPECT_EQ(k.geo.find("cup", "1top"), std::nullopt);  // the pair, not the concatenation
  EXPECT_EQ(k.geo.object_name(k.table_roi), "table1");
  EXPECT_EQ(k.geo.attribute_name(k.table_roi), "roi");
  EXPECT_EQ(k.geo.kind(k.cup_frame), AttributeKind::kFrame);
  // add() of an existing pair replaces it under the same id.
  EXPECT_EQ(k.geo.add("cup1", "top", PointAttr{{0, 0, 0}}), k.cup_top);
  EXPECT_EQ(k.geo.size(), 4u);
}

TEST(GeometryStore, UpdateReplacesOneEntryAndKeepsItsKind) {
  Kitchen k;
  const auto v0 = k.geo.version();
  const PreparedGeometry before_table = k.geo.prepared(k.table_roi);
  EXPECT_TRUE(k.geo.update(k.sponge_axis, LineAttr{{1, 1, 0}, {1, 1, 2}}));
  EXPECT_GT(k.geo.version(), v0);
  EXPECT_EQ(k.geo.prepared(k.sponge_axis).anchor_W, Vector3d(1, 1, 0));
  EXPECT_EQ(k.geo.prepared(k.sponge_axis).unit_W, Vector3d(0, 0, 1));
  EXPECT_EQ(k.geo.prepared(k.table_roi).anchor_W, before_table.anchor_W);
  // A line cannot become a point: compiled calls were checked against its kind.
  EXPECT_FALSE(k.geo.update(k.sponge_axis, PointAttr{{0, 0, 0}}));
  EXPECT_EQ(k.geo.kind(k.sponge_axis), AttributeKind::kLine);
  EXPECT_FALSE(k.geo.update(99, PointAttr{{0, 0, 0}}));
}

TEST(GeometryStore, ReachabilityGates) {
  Kitchen k;
  EXPECT_TRUE(k.geo.gate_open(k.cup_top));  // no model yet
  ReachabilityModel m;
  m.sphere = ReachabilityModel::Sphere{{0, 0, 0.27}, 0.15, 0.90};
  k.geo.set_reachability(m);
  EXPECT_TRUE(k.geo.gate_open(k.cup_top));
  EXPECT_TRUE(k.geo.update(k.cup_top, PointAttr{{2, 0, 0}}));
  EXPECT_FALSE(k.geo.gate_open(k.cup_top));  // the update recomputed the gate
}

TEST(CheckCall, RejectsWhatCannotBeCosted) {
  Kitchen k;
  EXPECT_TRUE(check_call(k.geo, {D::kParallelTo, 1.0, k.sponge_axis}));
  auto refused = [&](const GroundedCall& call, diag::DiagId id) {
    const diag::Status checked = check_call(k.geo, call);
    EXPECT_FALSE(checked);
    if (checked) return std::string();
    EXPECT_EQ(checked.error().id, id) << checked.error().message;
    return checked.error().message;
  };
  EXPECT_EQ(refused({D::kParallelTo, 1.0, k.cup_top}, diag::DiagId::AttributeKindNotAccepted),
            "parallel-to does not accept a point (cup1 top)");
  EXPECT_EQ(refused({D::kDirectionOf, -1.0, k.cup_top}, diag::DiagId::BadWeight),
            "weight must be a finite number >= 0");
  EXPECT_EQ(refused({D::kDirectionOf, 1.0, 42}, diag::DiagId::WorldMissingAttribute),
            "geometry entry 42 does not exist");
  EXPECT_EQ(refused({D::kAngleBetween, 1.0, k.table_roi, NAN}, diag::DiagId::BadNumberArgument),
            "the number argument must be finite");
  MotionTable t;
  const GroundedCall bad[] = {{D::kTilt, 1.0, k.table_roi}};
  EXPECT_THROW(t.add_action(bad, k.geo), std::invalid_argument);
}

TEST(MotionTable, WeightedMeanOverDefinedCalls) {
  Kitchen k;
  MotionTable t;
  // pick: (direction-of ?s axis) (perpendicular-to ?s axis); place with weights 3 and 1.
  const GroundedCall pick[] = {{D::kDirectionOf, 1.0, k.sponge_axis},
                               {D::kPerpendicularTo, 1.0, k.sponge_axis}};
  const GroundedCall place[] = {{D::kPerpendicularTo, 3.0, k.table_roi},
                                {D::kDirectionOf, 1.0, k.table_roi}};
  const GroundedCall stir[] = {{D::kRotateAround, 1.0, k.cup_frame}};
  const ActionIndex a_pick = t.add_action(pick, k.geo);
  const ActionIndex a_place = t.add_action(place, k.geo);
  const ActionIndex a_stir = t.add_action(stir, k.geo);
  EXPECT_EQ(t.action_count(), 3u);
  EXPECT_EQ(t.calls(a_place).size(), 2u);
  EXPECT_EQ(t.first_direction_target(a_pick), k.sponge_axis);
  EXPECT_EQ(t.first_direction_target(a_place), k.table_roi);
  EXPECT_EQ(t.first_direction_target(a_stir), std::nullopt);
  // The goal is the nearest point of the target: the sponge axis' top end from above.
  const auto goal = t.goal_W(k.geo, a_pick, Vector3d(0.5, 0.2, 0.5));
  ASSERT_TRUE(goal.has_value());
  EXPECT_TRUE(goal->isApprox(Vector3d(0.5, 0.2, 0.04)));
  EXPECT_EQ(t.goal_W(k.geo, a_stir, Vector3d::Zero()), std::nullopt);

  const MotionSample s = moving({0.03, 0.02, -0.08}, {0.2, 0.0, 0.4});
  const ActionIndex all[] = {a_pick, a_place, a_stir};
  std::vector<ActionCost> out(3);
  CostScratch scratch;
  t.cost_actions(k.geo, s, CostOptions{}, all, out, scratch);

  auto c = [&](D id, GeometryId g) { return *evaluate_call(id, k.geo.value(g), 0, s).cost; };
  EXPECT_EQ(out[0].evidence, Evidence::kCost);
  EXPECT_NEAR(out[0].cost,
              (c(D::kDirectionOf, k.sponge_axis) + c(D::kPerpendicularTo, k.sponge_axis)) / 2,
              1e-15);
  EXPECT_NEAR(out[1].cost,
              (3 * c(D::kPerpendicularTo, k.table_roi) + c(D::kDirectionOf, k.table_roi)) / 4,
              1e-15);
  // stir: no angular command, linear command -> tangential form, defined away from the axis.
  EXPECT_EQ(out[2].evidence, Evidence::kCost);
  EXPECT_NEAR(out[2].cost, c(D::kRotateAround, k.cup_frame), 1e-15);

  // Only a subset, in another order: out follows the given list.
  const ActionIndex some[] = {a_stir, a_pick};
  std::vector<ActionCost> out2(2);
  t.cost_actions(k.geo, s, CostOptions{}, some, out2, scratch);
  EXPECT_EQ(out2[0].cost, out[2].cost);
  EXPECT_EQ(out2[1].cost, out[0].cost);
}

TEST(MotionTable, UndefinedCallsDropOutOfTheMean) {
  Kitchen k;
  MotionTable t;
  // tilt is undefined without an angular command; the mean is over direction-of alone.
  const GroundedCall pour[] = {{D::kDirectionOf, 1.0, k.cup_frame}, {D::kTilt, 5.0, k.cup_frame}};
  const GroundedCall spin[] = {{D::kTilt, 1.0, k.cup_frame}};
  const ActionIndex a[] = {t.add_action(pour, k.geo), t.add_action(spin, k.geo)};
  std::vector<ActionCost> out(2);
  CostScratch scratch;
  const MotionSample s = moving({0.1, -0.05, -0.1}, {0.2, 0, 0.4});
  t.cost_actions(k.geo, s, CostOptions{}, a, out, scratch);
  EXPECT_EQ(out[0].evidence, Evidence::kCost);
  EXPECT_NEAR(out[0].cost, *evaluate_call(D::kDirectionOf, k.geo.value(k.cup_frame), 0, s).cost,
              1e-15);
  EXPECT_EQ(out[1].evidence, Evidence::kNone);  // no defined call: no motion evidence
  // An idle sample gives no evidence to anybody.
  t.cost_actions(k.geo, moving({0.001, 0, 0}), CostOptions{}, a, out, scratch);
  EXPECT_EQ(out[0].evidence, Evidence::kNone);
  EXPECT_EQ(out[1].evidence, Evidence::kNone);
  // An action without :motion never has evidence.
  const ActionIndex none = t.add_action({}, k.geo);
  t.cost_actions(k.geo, s, CostOptions{}, std::span(&none, 1), out, scratch);
  EXPECT_EQ(out[0].evidence, Evidence::kNone);
}

TEST(MotionTable, ClosedGateExcludes) {
  Kitchen k;
  ReachabilityModel m;
  m.sphere = ReachabilityModel::Sphere{{0, 0, 0.27}, 0.15, 0.90};
  k.geo.set_reachability(m);
  MotionTable t;
  const GroundedCall pour[] = {{D::kReachable, 1.0, k.cup_top},
                               {D::kDirectionOf, 1.0, k.cup_frame}};
  const ActionIndex a = t.add_action(pour, k.geo);
  std::vector<ActionCost> out(1);
  CostScratch scratch;
  const MotionSample s = moving({0.1, -0.05, -0.1}, {0.2, 0, 0.4});
  t.cost_actions(k.geo, s, CostOptions{}, std::span(&a, 1), out, scratch);
  EXPECT_EQ(out[0].evidence, Evidence::kCost);  // the cup top is reachable: gate open
  ASSERT_TRUE(k.geo.update(k.cup_top, PointAttr{{1.5, 0, 0.27}}));
  t.cost_actions(k.geo, s, CostOptions{}, std::span(&a, 1), out, scratch);
  EXPECT_EQ(out[0].evidence, Evidence::kExcluded);
  EXPECT_EQ(out[0].cost, 1.0);
  // Excluded even when idle.
  t.cost_actions(k.geo, moving({0, 0, 0}), CostOptions{}, std::span(&a, 1), out, scratch);
  EXPECT_EQ(out[0].evidence, Evidence::kExcluded);
}

TEST(MotionTable, ProximityTermUsesFirstDirectionOfTarget) {
  Kitchen k;
  MotionTable t;
  const GroundedCall calls[] = {{D::kPerpendicularTo, 1.0, k.table_roi},
                                {D::kDirectionOf, 1.0, k.cup_top},
                                {D::kDirectionOf, 1.0, k.sponge_axis}};
  const ActionIndex a = t.add_action(calls, k.geo);
  EXPECT_EQ(t.first_direction_target(a), k.cup_top);
  const Vector3d p(0.45, -0.10, 0.40);  // 0.30 m above the cup top
  const MotionSample s = moving({0, 0, -0.1}, p);
  CostOptions opt;
  std::vector<ActionCost> base(1), prox(1);
  CostScratch scratch;
  t.cost_actions(k.geo, s, opt, std::span(&a, 1), base, scratch);
  opt.lambda = 0.5;
  opt.d0 = 0.1;
  t.cost_actions(k.geo, s, opt, std::span(&a, 1), prox, scratch);
  // lambda d / (d + d0) = 0.5 * 0.3 / 0.4 = 0.375.
  EXPECT_NEAR(prox[0].cost - base[0].cost, 0.375, 1e-12);
  // Applied even when the direction-of call itself is undefined, as long as another is:
  // here only rotate-around (angular) is defined.
  MotionTable t2;
  const GroundedCall c2[] = {{D::kDirectionOf, 1.0, k.cup_top},
                             {D::kRotateAround, 1.0, k.cup_frame}};
  const ActionIndex b = t2.add_action(c2, k.geo);
  MotionSample spin = moving({0, 0, 0}, p, {0, 0, 1});
  t2.cost_actions(k.geo, spin, opt, std::span(&b, 1), prox, scratch);
  EXPECT_EQ(prox[0].evidence, Evidence::kCost);
  EXPECT_NEAR(prox[0].cost, 0.0 + 0.375, 1e-12);
}

TEST(MotionTable, SharedCallsAreCostedOnce) {
  Kitchen k;
  MotionTable t;
  for (int n = 0; n < 10; ++n) {
    const GroundedCall calls[] = {{D::kDirectionOf, 1.0 + n, k.cup_top},
                                  {D::kAngleBetween, 1.0, k.table_roi, double(n % 2) * 30.0}};
    t.add_action(calls, k.geo);
  }
  // direction-of cup top (shared), angle-between table 0 and 30.
  EXPECT_EQ(t.distinct_calls(), 3u);
}

TEST(MotionTable, FollowsObjectUpdates) {
  Kitchen k;
  MotionTable t;
  const GroundedCall calls[] = {{D::kDirectionOf, 1.0, k.cup_top}};
  const ActionIndex a = t.add_action(calls, k.geo);
  std::vector<ActionCost> out(1);
  CostScratch scratch;
  const MotionSample s = moving({0.1, 0, 0}, {0, 0, 0});
  ASSERT_TRUE(k.geo.update(k.cup_top, PointAttr{{1, 0, 0}}));
  t.cost_actions(k.geo, s, CostOptions{}, std::span(&a, 1), out, scratch);
  EXPECT_NEAR(out[0].cost, 0.0, 1e-15);  // straight at it
  ASSERT_TRUE(k.geo.update(k.cup_top, PointAttr{{-1, 0, 0}}));
  t.cost_actions(k.geo, s, CostOptions{}, std::span(&a, 1), out, scratch);
  EXPECT_NEAR(out[0].cost, 1.0, 1e-15);  // the cup moved behind the hand
}

TEST(MotionTable, BatchMatchesSingleCallsOnRandomActions) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto rv = [&] { return Vector3d(u(rng), u(rng), u(rng)); };
  GeometryStore geo;
  std::vector<GeometryId> ids;
  for (int n = 0; n < 40; ++n) {
    const std::string obj = fmt_object(n);
    switch (n % 4) {
      case 0:
        ids.push_back(geo.add(obj, "x", PointAttr{rv()}));
        break;
      case 1:
        ids.push_back(geo.add(obj, "x", LineAttr{rv(), rv()}));
        break;
      case 2:
        ids.push_back(geo.add(obj, "x", PlaneAttr{rv(), rv(), rv()}));
        break;
      default:
        ids.push_back(geo.add(
            obj, "x",
            FrameAttr{rv(),
                      Eigen::Quaterniond(1.0 + u(rng), u(rng), u(rng), u(rng)).normalized()}));
    }
  }
  MotionTable t;
  std::vector<std::vector<GroundedCall>> defs;
  std::uniform_int_distribution<std::size_t> pick_geo(0, ids.size() - 1);
  std::uniform_int_distribution<int> pick_desc(0, 6), pick_n(0, 4);
  while (defs.size() < 300) {
    std::vector<GroundedCall> calls;
    for (int n = pick_n(rng); n > 0; --n) {
      GroundedCall c{static_cast<D>(pick_desc(rng)), 0.5 + u(rng) * 0.4, ids[pick_geo(rng)],
                     90 + 90 * u(rng)};
      if (check_call(geo, c)) calls.push_back(c);
    }
    t.add_action(calls, geo);
    defs.push_back(calls);
  }
  std::vector<ActionIndex> all(defs.size());
  for (std::size_t n = 0; n < all.size(); ++n) all[n] = static_cast<ActionIndex>(n);
  std::vector<ActionCost> out(all.size());
  CostScratch scratch;
  for (int sample = 0; sample < 50; ++sample) {
    MotionSample s = moving(0.2 * rv(), rv(), sample % 3 == 0 ? rv() : Vector3d::Zero());
    t.cost_actions(geo, s, CostOptions{}, all, out, scratch);
    for (std::size_t a = 0; a < defs.size(); ++a) {
      double sum = 0, sum_w = 0;
      for (const auto& c : defs[a]) {
        if (auto e = evaluate_call(c.id, geo.value(c.geometry), c.number, s).cost) {
          sum += c.weight * *e;
          sum_w += c.weight;
        }
      }
      if (sum_w > 0) {
        ASSERT_EQ(out[a].evidence, Evidence::kCost);
        EXPECT_NEAR(out[a].cost, sum / sum_w, 1e-12);
      } else {
        EXPECT_EQ(out[a].evidence, Evidence::kNone);
      }
    }
  }
}

TEST(MotionTable, CostingAllocatesNothing) {
  Kitchen k;
  MotionTable t;
  std::vector<ActionIndex> all;
  for (int n = 0; n < 100; ++n) {
    const GroundedCall calls[] = {{D::kDirectionOf, 1.0, n % 2 ? k.cup_top : k.sponge_axis},
                                  {D::kPerpendicularTo, 1.0, k.table_roi}};
    all.push_back(t.add_action(calls, k.geo));
  }
  std::vector<ActionCost> out(all.size());
  CostScratch scratch;
  const MotionSample s = moving({0.1, 0.0, -0.1}, {0.2, 0, 0.4});
  t.cost_actions(k.geo, s, CostOptions{}, all, out, scratch);  // sizes the scratch once
  const auto before = test::allocation_count();
  for (int n = 0; n < 100; ++n) t.cost_actions(k.geo, s, CostOptions{}, all, out, scratch);
  EXPECT_EQ(test::allocation_count(), before);
}

}  // namespace
}  // namespace mdesc::descriptor
