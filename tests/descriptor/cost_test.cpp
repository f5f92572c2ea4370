// Each descriptor against hand-computed values (man/mdesc-descriptors.7), then symmetry, degenerate
// and idle cases, then seeded random checks that nothing ever leaves [0, 1] or becomes NaN.
#include "mdesc/descriptor/cost.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace mdesc::descriptor {
namespace {

using Eigen::Vector3d;
using D = DescriptorId;
constexpr double kTol = 1e-12;
const double kSqrt3 = std::sqrt(3.0);

// Attributes used throughout: the z axis through the origin, the unit square at z = 0.
const AttributeValue kZAxis = LineAttr{{0, 0, 0}, {0, 0, 1}};
const AttributeValue kTable = PlaneAttr{{1, 0, 0}, {0, 0, 0}, {0, 1, 0}};
const AttributeValue kCupTop = PointAttr{{1, 0, 0}};

MotionSample linear(Vector3d v, Vector3d p = Vector3d::Zero()) {
  MotionSample s;
  s.p_WE = p;
  s.v_WE = 0.1 * v;  // 0.1 m/s x a direction: above eps_v
  return s;
}
MotionSample angular(Vector3d w, Vector3d p = Vector3d(1, 0, 0)) {
  MotionSample s;
  s.p_WE = p;
  s.w_WE = 0.5 * w;
  return s;
}

double cost(D id, const AttributeValue& x, const MotionSample& s, double number = 0.0) {
  const CallEvaluation e = evaluate_call(id, x, number, s);
  EXPECT_TRUE(e.cost.has_value()) << "undefined: " << undefined_reason(e.why);
  return e.cost.value_or(-1.0);
}
Undefined why(D id, const AttributeValue& x, const MotionSample& s, double number = 0.0,
              const MotionThresholds& th = {}) {
  const CallEvaluation e = evaluate_call(id, x, number, s, th);
  EXPECT_EQ(e.cost.has_value(), e.why == Undefined::kNo);
  return e.why;
}

TEST(ParallelTo, LineIsUnsignedAngleOverHalfPi) {
  EXPECT_NEAR(cost(D::kParallelTo, kZAxis, linear({0, 0, 1})), 0.0, kTol);
  EXPECT_NEAR(cost(D::kParallelTo, kZAxis, linear({0, 0, -1})), 0.0, kTol);  // either way
  EXPECT_NEAR(cost(D::kParallelTo, kZAxis, linear({1, 0, 0})), 1.0, kTol);
  EXPECT_NEAR(cost(D::kParallelTo, kZAxis, linear({1, 0, 1})), 0.5, kTol);           // 45 deg
  EXPECT_NEAR(cost(D::kParallelTo, kZAxis, linear({1, 0, kSqrt3})), 1 / 3.0, kTol);  // 30 deg
  EXPECT_NEAR(cost(D::kParallelTo, kZAxis, linear({-1, 0, -kSqrt3})), 1 / 3.0, kTol);
}

TEST(ParallelTo, PlaneIsDistanceOfTheNormalAngleFromRightAngle) {
  EXPECT_NEAR(cost(D::kParallelTo, kTable, linear({1, 0, 0})), 0.0, kTol);
  EXPECT_NEAR(cost(D::kParallelTo, kTable, linear({1, 1, 0})), 0.0, kTol);
  EXPECT_NEAR(cost(D::kParallelTo, kTable, linear({0, 0, -1})), 1.0, kTol);
  EXPECT_NEAR(cost(D::kParallelTo, kTable, linear({0, 0, 1})), 1.0, kTol);
  // 30 deg above the table: ang(i, n) = 60 deg, |90 - 60| / 90 = 1/3.
  EXPECT_NEAR(cost(D::kParallelTo, kTable, linear({kSqrt3, 0, 1})), 1 / 3.0, kTol);
  EXPECT_NEAR(cost(D::kParallelTo, kTable, linear({kSqrt3, 0, -1})), 1 / 3.0, kTol);
}

TEST(PerpendicularTo, LineAndPlane) {
  EXPECT_NEAR(cost(D::kPerpendicularTo, kZAxis, linear({1, 0, 0})), 0.0, kTol);
  EXPECT_NEAR(cost(D::kPerpendicularTo, kZAxis, linear({0, -1, 0})), 0.0, kTol);
  EXPECT_NEAR(cost(D::kPerpendicularTo, kZAxis, linear({0, 0, 1})), 1.0, kTol);
  // 30 deg from the axis: |90 - 30| / 90 = 2/3.
  EXPECT_NEAR(cost(D::kPerpendicularTo, kZAxis, linear({1, 0, kSqrt3})), 2 / 3.0, kTol);
  EXPECT_NEAR(cost(D::kPerpendicularTo, kTable, linear({0, 0, -1})), 0.0, kTol);  // placing
  EXPECT_NEAR(cost(D::kPerpendicularTo, kTable, linear({0, 0, 1})), 0.0, kTol);
  EXPECT_NEAR(cost(D::kPerpendicularTo, kTable, linear({1, 0, 0})), 1.0, kTol);
  // 30 deg above the table: uang(i, n) = 60 deg -> 2/3.
  EXPECT_NEAR(cost(D::kPerpendicularTo, kTable, linear({kSqrt3, 0, 1})), 2 / 3.0, kTol);
}

TEST(DirectionOf, PointByHand) {
  // p at the origin, target (1, 0, 0).
  EXPECT_NEAR(cost(D::kDirectionOf, kCupTop, linear({1, 0, 0})), 0.0, kTol);
  EXPECT_NEAR(cost(D::kDirectionOf, kCupTop, linear({-1, 0, 0})), 1.0, kTol);
  EXPECT_NEAR(cost(D::kDirectionOf, kCupTop, linear({0, 1, 0})), 0.5, kTol);
  // 60 deg off: (1 - cos 60) / 2 = 0.25.
  EXPECT_NEAR(cost(D::kDirectionOf, kCupTop, linear({1, kSqrt3, 0})), 0.25, kTol);
  // 120 deg off: (1 + 1/2) / 2 = 0.75.
  EXPECT_NEAR(cost(D::kDirectionOf, kCupTop, linear({-1, kSqrt3, 0})), 0.75, kTol);
}

TEST(DirectionOf, UsesTheClosestPointOfLinesPlanesAndFrames) {
  // Segment x = 1, y in [-1, 1]: from (0, 5, 0) the nearest point is the end (1, 1, 0).
  const AttributeValue rail = LineAttr{{1, -1, 0}, {1, 1, 0}};
  EXPECT_NEAR(cost(D::kDirectionOf, rail, linear({1, -4, 0}, {0, 5, 0})), 0.0, kTol);
  EXPECT_NEAR(cost(D::kDirectionOf, rail, linear({1, 0, 0}, {0, 0.3, 0})), 0.0, kTol);
  // Above the table: straight down; beside it: toward the edge.
  EXPECT_NEAR(cost(D::kDirectionOf, kTable, linear({0, 0, -1}, {0.5, 0.5, 1})), 0.0, kTol);
  EXPECT_NEAR(cost(D::kDirectionOf, kTable, linear({-1, 0, -1}, {2, 0.5, 1})), 0.0, kTol);
  EXPECT_NEAR(cost(D::kDirectionOf, kTable, linear({0, 0, -1}, {2, 0.5, 1})),
              (1 - std::cos(std::numbers::pi / 4)) / 2, kTol);
  // A frame's closest point is its origin, not its axis.
  const AttributeValue frame = FrameAttr{{0, 0, 2}, Eigen::Quaterniond::Identity()};
  EXPECT_NEAR(cost(D::kDirectionOf, frame, linear({0, 0, 1}, {0, 0, 0})), 0.0, kTol);
  EXPECT_NEAR(cost(D::kDirectionOf, frame, linear({1, 0, 0}, {0, 0, 0})), 0.5, kTol);
}

TEST(DirectionOf, WithinEpsDIsAlreadyThere) {
  const MotionSample near = linear({-1, 0, 0}, {0.995, 0, 0});  // 5 mm from the target
  EXPECT_EQ(cost(D::kDirectionOf, kCupTop, near), 0.0);
  const CallEvaluation e = evaluate_call(D::kDirectionOf, kCupTop, 0, near);
  ASSERT_TRUE(e.target_W.has_value());
  EXPECT_NEAR(e.distance_m, 0.005, kTol);
  // Just outside eps_d the angle counts again.
  EXPECT_NEAR(cost(D::kDirectionOf, kCupTop, linear({-1, 0, 0}, {0.98, 0, 0})), 1.0, kTol);
  MotionThresholds tight;
  tight.eps_d = 0.001;
  EXPECT_NEAR(*evaluate_call(D::kDirectionOf, kCupTop, 0, near, tight).cost, 1.0, kTol);
}

TEST(OppositeTo, IsOneMinusDirectionOf) {
  EXPECT_NEAR(cost(D::kOppositeTo, kCupTop, linear({-1, 0, 0})), 0.0, kTol);
  EXPECT_NEAR(cost(D::kOppositeTo, kCupTop, linear({1, 0, 0})), 1.0, kTol);
  EXPECT_NEAR(cost(D::kOppositeTo, kCupTop, linear({1, kSqrt3, 0})), 0.75, kTol);
  // At the target direction-of is 0, so opposite-to is 1 (1 - direction-of, literally).
  EXPECT_EQ(cost(D::kOppositeTo, kCupTop, linear({-1, 0, 0}, {0.995, 0, 0})), 1.0);
}

TEST(AngleBetween, LineUsesTheDirectedAngle) {
  EXPECT_NEAR(cost(D::kAngleBetween, kZAxis, linear({1, 0, 1}), 45), 0.0, kTol);
  EXPECT_NEAR(cost(D::kAngleBetween, kZAxis, linear({0, 0, 1}), 45), 0.25, kTol);   // 45/180
  EXPECT_NEAR(cost(D::kAngleBetween, kZAxis, linear({0, 0, -1}), 45), 0.75, kTol);  // 135/180
  EXPECT_NEAR(cost(D::kAngleBetween, kZAxis, linear({1, 0, 0}), 90), 0.0, kTol);
  // Out-of-range degrees still give a cost in [0, 1].
  EXPECT_EQ(cost(D::kAngleBetween, kZAxis, linear({0, 0, 1}), 720), 1.0);
}

TEST(AngleBetween, PlaneUsesTheAngleToThePlane) {
  EXPECT_NEAR(cost(D::kAngleBetween, kTable, linear({kSqrt3, 0, 1}), 30), 0.0, kTol);
  EXPECT_NEAR(cost(D::kAngleBetween, kTable, linear({kSqrt3, 0, -1}), 30), 0.0, kTol);
  EXPECT_NEAR(cost(D::kAngleBetween, kTable, linear({1, 0, 0}), 30), 1 / 3.0, kTol);
  EXPECT_NEAR(cost(D::kAngleBetween, kTable, linear({0, 0, 1}), 30), 2 / 3.0, kTol);
  // 0 deg is parallel-to, 90 deg perpendicular-to.
  for (const Vector3d& v : {Vector3d(1, 2, 3), Vector3d(-1, 0.1, 0.5), Vector3d(0, 1, -4)}) {
    EXPECT_NEAR(cost(D::kAngleBetween, kTable, linear(v), 0),
                cost(D::kParallelTo, kTable, linear(v)), kTol);
    EXPECT_NEAR(cost(D::kAngleBetween, kTable, linear(v), 90),
                cost(D::kPerpendicularTo, kTable, linear(v)), kTol);
  }
}

TEST(RotateAround, AngularInputFirst) {
  EXPECT_NEAR(cost(D::kRotateAround, kZAxis, angular({0, 0, 1})), 0.0, kTol);
  EXPECT_NEAR(cost(D::kRotateAround, kZAxis, angular({0, 0, -1})), 0.0, kTol);
  EXPECT_NEAR(cost(D::kRotateAround, kZAxis, angular({1, 0, 0})), 1.0, kTol);
  EXPECT_NEAR(cost(D::kRotateAround, kZAxis, angular({1, 0, 1})), 0.5, kTol);
  // With both commands, the angular one decides.
  MotionSample both = angular({0, 0, 1});
  both.v_WE = {0.1, 0, 0};  // radial: would cost 1 in the linear form
  EXPECT_NEAR(cost(D::kRotateAround, kZAxis, both), 0.0, kTol);
  EXPECT_TRUE(evaluate_call(D::kRotateAround, kZAxis, 0, both).used_angular);
}

TEST(RotateAround, LinearInputTangentialToTheCircle) {
  const Vector3d p(1, 0, 0.5);  // 1 m from the z axis
  EXPECT_NEAR(cost(D::kRotateAround, kZAxis, linear({0, 1, 0}, p)), 0.0, kTol);
  EXPECT_NEAR(cost(D::kRotateAround, kZAxis, linear({0, -1, 0}, p)), 0.0, kTol);
  EXPECT_NEAR(cost(D::kRotateAround, kZAxis, linear({1, 0, 0}, p)), 1.0, kTol);  // radial
  EXPECT_NEAR(cost(D::kRotateAround, kZAxis, linear({0, 0, 1}, p)), 1.0, kTol);  // along
  EXPECT_NEAR(cost(D::kRotateAround, kZAxis, linear({1, 1, 0}, p)), 0.5, kTol);
  const CallEvaluation e = evaluate_call(D::kRotateAround, kZAxis, 0, linear({0, 1, 0}, p));
  EXPECT_FALSE(e.used_angular);
  ASSERT_TRUE(e.target_W.has_value());
  EXPECT_TRUE(e.target_W->isApprox(Vector3d(0, 0, 0.5)));  // foot on the axis
  EXPECT_NEAR(e.distance_m, 1.0, kTol);
  // The axis is the infinite line: beyond the segment's ends it still applies.
  EXPECT_NEAR(cost(D::kRotateAround, kZAxis, linear({0, 1, 0}, {1, 0, 7})), 0.0, kTol);
  // On the axis the circle has no tangent.
  EXPECT_EQ(why(D::kRotateAround, kZAxis, linear({0, 1, 0}, {0.005, 0, 3})), Undefined::kOnAxis);
  EXPECT_EQ(why(D::kRotateAround, kZAxis, MotionSample{}), Undefined::kIdle);
}

TEST(Tilt, AngularInputAcrossTheAxis) {
  EXPECT_NEAR(cost(D::kTilt, kZAxis, angular({1, 0, 0})), 0.0, kTol);
  EXPECT_NEAR(cost(D::kTilt, kZAxis, angular({0, -1, 0})), 0.0, kTol);
  EXPECT_NEAR(cost(D::kTilt, kZAxis, angular({0, 0, 1})), 1.0, kTol);
  EXPECT_NEAR(cost(D::kTilt, kZAxis, angular({1, 0, 1})), 0.5, kTol);
  // Linear motion alone is no tilting.
  EXPECT_EQ(why(D::kTilt, kZAxis, linear({1, 0, 0})), Undefined::kAngularIdle);
}

TEST(Frames, ActAsTheirZAxis) {
  // Rotated +90 deg about y: z axis along +x.
  const AttributeValue f = FrameAttr{
      {0, 0, 0}, Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Vector3d::UnitY()))};
  EXPECT_NEAR(cost(D::kParallelTo, f, linear({1, 0, 0})), 0.0, kTol);
  EXPECT_NEAR(cost(D::kPerpendicularTo, f, linear({0, 0, 1})), 0.0, kTol);
  EXPECT_NEAR(cost(D::kRotateAround, f, angular({-1, 0, 0})), 0.0, kTol);
  EXPECT_NEAR(cost(D::kTilt, f, angular({0, 0, 1})), 0.0, kTol);
  EXPECT_NEAR(cost(D::kAngleBetween, f, linear({1, 0, 0}), 0), 0.0, kTol);
}

TEST(Kinds, RejectedKindsAreUndefinedNotCosts) {
  EXPECT_EQ(why(D::kParallelTo, kCupTop, linear({1, 0, 0})), Undefined::kKindNotAccepted);
  EXPECT_EQ(why(D::kPerpendicularTo, kCupTop, linear({1, 0, 0})), Undefined::kKindNotAccepted);
  EXPECT_EQ(why(D::kAngleBetween, kCupTop, linear({1, 0, 0}), 10), Undefined::kKindNotAccepted);
  EXPECT_EQ(why(D::kRotateAround, kTable, angular({1, 0, 0})), Undefined::kKindNotAccepted);
  EXPECT_EQ(why(D::kTilt, kCupTop, angular({1, 0, 0})), Undefined::kKindNotAccepted);
  EXPECT_EQ(why(D::kReachable, kCupTop, linear({1, 0, 0})), Undefined::kGate);
  // The registry and the kernel agree on what each descriptor accepts.
  for (const auto& d : all_descriptors()) {
    if (d.is_gate) continue;
    for (const AttributeValue& x :
         {kCupTop, kZAxis, kTable,
          AttributeValue{FrameAttr{{0, 0, 1}, Eigen::Quaterniond::Identity()}}}) {
      MotionSample s = linear({1, 0.2, 0.3}, {0.3, 0.4, 2});
      s.w_WE = {0.1, 0.3, 0.2};
      const bool accepted = accepts(d, kind_of(x));
      EXPECT_EQ(why(d.id, x, s, 30) != Undefined::kKindNotAccepted, accepted)
          << d.name << " on a " << kind_name(kind_of(x));
    }
  }
}

TEST(Idle, BelowThresholdsIsUndefined) {
  MotionSample slow = linear({1, 0, 0});
  slow.v_WE = {0.004, 0, 0};  // < eps_v = 0.005 m/s
  for (D id : {D::kParallelTo, D::kPerpendicularTo, D::kAngleBetween})
    EXPECT_EQ(why(id, kZAxis, slow, 10), Undefined::kLinearIdle);
  EXPECT_EQ(why(D::kDirectionOf, kCupTop, slow), Undefined::kLinearIdle);
  EXPECT_EQ(why(D::kOppositeTo, kCupTop, slow), Undefined::kLinearIdle);
  // Idle wins over "already at the target": no command, no evidence.
  slow.p_WE = {1, 0, 0};
  EXPECT_EQ(why(D::kDirectionOf, kCupTop, slow), Undefined::kLinearIdle);
  slow.v_WE = {0.006, 0, 0};
  EXPECT_EQ(why(D::kDirectionOf, kCupTop, slow), Undefined::kNo);

  MotionSample spin = angular({1, 0, 0});
  spin.w_WE = {0, 0.019, 0};  // < eps_w = 0.02 rad/s
  EXPECT_EQ(why(D::kTilt, kZAxis, spin), Undefined::kAngularIdle);
  EXPECT_EQ(why(D::kRotateAround, kZAxis, spin), Undefined::kIdle);
  spin.w_WE = {0, 0.021, 0};
  EXPECT_EQ(why(D::kTilt, kZAxis, spin), Undefined::kNo);

  // Thresholds are parameters.
  MotionThresholds loose;
  loose.eps_v = 1.0;
  loose.eps_w = 1.0;
  EXPECT_EQ(why(D::kParallelTo, kZAxis, linear({1, 0, 0}), 0, loose), Undefined::kLinearIdle);
  EXPECT_EQ(why(D::kTilt, kZAxis, angular({1, 0, 0}), 0, loose), Undefined::kAngularIdle);
}

TEST(Symmetry, SignScaleAndPointOrder) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  auto rv = [&] { return Vector3d(n(rng), n(rng), n(rng)); };
  for (int trial = 0; trial < 100; ++trial) {
    const Vector3d v = rv(), p = rv(), a = rv(), b = rv(), c = rv();
    const AttributeValue l = LineAttr{a, b}, l_rev = LineAttr{b, a};
    const AttributeValue s = PlaneAttr{a, b, c}, s_rev = PlaneAttr{c, b, a};
    const MotionSample fwd = linear(v, p), back = linear(-v, p), big = linear(37.0 * v, p);
    for (D id : {D::kParallelTo, D::kPerpendicularTo}) {
      for (const auto* x : {&l, &s}) {
        // Unsigned descriptors: reversing the command changes nothing; nor does its size.
        EXPECT_NEAR(cost(id, *x, fwd), cost(id, *x, back), 1e-12);
        EXPECT_NEAR(cost(id, *x, fwd), cost(id, *x, big), 1e-12);
      }
      // Reversing a line's points or a plane's normal changes nothing.
      EXPECT_NEAR(cost(id, l, fwd), cost(id, l_rev, fwd), 1e-12);
      EXPECT_NEAR(cost(id, s, fwd), cost(id, s_rev, fwd), 1e-12);
    }
    // parallel-to + perpendicular-to is not 1 in general, but for a line they mirror:
    // uang/(pi/2) + |pi/2 - ang|/(pi/2) = 1.
    EXPECT_NEAR(cost(D::kParallelTo, l, fwd) + cost(D::kPerpendicularTo, l, fwd), 1.0, 1e-12);
    // Reversing the command turns direction-of into opposite-to (away from the target).
    const AttributeValue q = PointAttr{a};
    EXPECT_NEAR(cost(D::kDirectionOf, q, back), cost(D::kOppositeTo, q, fwd), 1e-12);
    EXPECT_NEAR(cost(D::kDirectionOf, q, fwd) + cost(D::kOppositeTo, q, fwd), 1.0, 1e-12);
    // angle-between a directed line: DEG toward a->b equals 180 - DEG toward b->a.
    EXPECT_NEAR(cost(D::kAngleBetween, l, fwd, 50), cost(D::kAngleBetween, l_rev, fwd, 130), 1e-12);
    // The plane's angle-between is unsigned as well.
    EXPECT_NEAR(cost(D::kAngleBetween, s, fwd, 20), cost(D::kAngleBetween, s, back, 20), 1e-12);
  }
}

TEST(Explain, ReportsGeometryUsed) {
  const CallEvaluation e =
      evaluate_call(D::kPerpendicularTo, kTable, 0, linear({kSqrt3, 0, 1}, {0.5, 0.5, 1}));
  ASSERT_TRUE(e.cost.has_value());
  EXPECT_NEAR(e.angle_rad, std::numbers::pi / 3, kTol);  // ang(i, n) = 60 deg
  EXPECT_TRUE(e.reference_W.isApprox(Vector3d(0, 0, 1)));
  const CallEvaluation d =
      evaluate_call(D::kDirectionOf, kTable, 0, linear({0, 1, 0}, {0.5, 0.5, 1}));
  ASSERT_TRUE(d.target_W.has_value());
  EXPECT_TRUE(d.target_W->isApprox(Vector3d(0.5, 0.5, 0)));
  EXPECT_NEAR(d.distance_m, 1.0, kTol);
  EXPECT_NEAR(d.angle_rad, std::numbers::pi / 2, kTol);
  EXPECT_TRUE(d.reference_W.isApprox(Vector3d(0, 0, -1)));
  EXPECT_FALSE(undefined_reason(Undefined::kLinearIdle).empty());
}

TEST(Reachable, GateOnPointsAndFrames) {
  ReachabilityModel m;
  m.sphere = ReachabilityModel::Sphere{{0, 0, 0.27}, 0.15, 0.90};
  EXPECT_TRUE(gate_open(m, prepare(AttributeValue{PointAttr{{0.45, -0.1, 0.1}}})));
  EXPECT_FALSE(gate_open(m, prepare(AttributeValue{PointAttr{{0, 0, 0.3}}})));
  EXPECT_FALSE(gate_open(
      m, prepare(AttributeValue{FrameAttr{{2, 0, 0.27}, Eigen::Quaterniond::Identity()}})));
  EXPECT_TRUE(gate_open(
      m, prepare(AttributeValue{FrameAttr{{0.5, 0, 0.27}, Eigen::Quaterniond::Identity()}})));
  EXPECT_FALSE(gate_open(m, prepare(kZAxis)));  // not a kind reachable accepts
  EXPECT_TRUE(gate_open(ReachabilityModel{}, prepare(kCupTop)));
}

// Seeded random inputs over 600 orders of magnitude, including denormals, zeros and signed
// zeros: every descriptor's cost is either undefined or a finite number in [0, 1], and the
// explain fields stay finite.
TEST(Random, CostsStayInUnitIntervalAndNeverNaN) {
  std::mt19937 rng(12345);
  const double scales[] = {0.0, 4.9e-324, 1e-310, 1e-200, 1e-12, 1e-3,
                           1.0, 1e3,      1e12,   1e150,  1e300, 1.7e308};
  std::uniform_int_distribution<int> pick(0, std::size(scales) - 1);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto rv = [&] {
    Vector3d v;
    for (int k = 0; k < 3; ++k) v[k] = scales[pick(rng)] * unit(rng);
    return v;
  };
  auto rattr = [&](int kind) -> AttributeValue {
    switch (kind) {
      case 0:
        return PointAttr{rv()};
      case 1:
        return LineAttr{rv(), rv()};
      case 2:
        return PlaneAttr{rv(), rv(), rv()};
      default: {
        Eigen::Quaterniond q(unit(rng), unit(rng), unit(rng), unit(rng));
        if (q.norm() < 1e-3) q = Eigen::Quaterniond::Identity();
        return FrameAttr{rv(), q.normalized()};
      }
    }
  };
  int defined = 0, total = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const AttributeValue x = rattr(trial % 4);
    MotionSample s;
    s.p_WE = rv();
    s.v_WE = rv();
    s.w_WE = rv();
    const double deg = 360.0 * unit(rng);
    for (const auto& d : all_descriptors()) {
      const CallEvaluation e = evaluate_call(d.id, x, deg, s);
      ++total;
      if (e.cost) {
        ++defined;
        ASSERT_TRUE(std::isfinite(*e.cost)) << d.name << " trial " << trial;
        ASSERT_GE(*e.cost, 0.0) << d.name << " trial " << trial;
        ASSERT_LE(*e.cost, 1.0) << d.name << " trial " << trial;
      }
      ASSERT_TRUE(std::isfinite(e.angle_rad)) << d.name << " trial " << trial;
      ASSERT_TRUE(e.reference_W.allFinite()) << d.name << " trial " << trial;
      ASSERT_TRUE(std::isfinite(e.distance_m)) << d.name << " trial " << trial;
      if (e.target_W) {
        ASSERT_TRUE(e.target_W->allFinite()) << d.name << " trial " << trial;
      }
    }
  }
  // The check must have exercised real costs, not only undefined ones.
  EXPECT_GT(defined, total / 4);
}

}  // namespace
}  // namespace mdesc::descriptor
