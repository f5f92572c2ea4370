#include "mdesc/descriptor/geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace mdesc::descriptor {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

TEST(Angles, AngIsAtan2OfCrossAndDot) {
  EXPECT_DOUBLE_EQ(ang({1, 0, 0}, {1, 0, 0}), 0.0);
  EXPECT_DOUBLE_EQ(ang({1, 0, 0}, {-1, 0, 0}), kPi);
  EXPECT_DOUBLE_EQ(ang({1, 0, 0}, {0, 3, 0}), kPi / 2);
  EXPECT_NEAR(ang({1, 0, 0}, {1, 1, 0}), kPi / 4, 1e-15);
  EXPECT_NEAR(ang({1, 0, 0}, {-1, std::sqrt(3.0), 0}), 2 * kPi / 3, 1e-15);
}

TEST(Angles, AngIsAccurateNearZeroWhereAcosIsNot) {
  // acos(cos 1e-9) rounds to 0 or to ~1.5e-8; atan2 keeps 1e-9.
  EXPECT_NEAR(ang({1, 0, 0}, {1, 1e-9, 0}), 1e-9, 1e-20);
  EXPECT_NEAR(ang({1, 0, 0}, {-1, 1e-9, 0}), kPi - 1e-9, 1e-15);
}

TEST(Angles, AngIsScaleInvariantAndSafeForExtremes) {
  EXPECT_NEAR(ang({1e300, 0, 0}, {1e300, 1e300, 0}), kPi / 4, 1e-15);
  EXPECT_NEAR(ang({1e-310, 0, 0}, {0, 5e-320, 0}), kPi / 2, 1e-15);
  EXPECT_EQ(ang({0, 0, 0}, {1, 0, 0}), 0.0);
  EXPECT_EQ(ang({INFINITY, 0, 0}, {1, 0, 0}), 0.0);
  EXPECT_EQ(ang({NAN, 0, 0}, {1, 0, 0}), 0.0);
}

// ang runs on the kernel's table-reduced atan2: it must agree with std::atan2 to rounding
// over every octant, including exact axes and near-parallel pairs.
TEST(Angles, AngAgreesWithStdAtan2) {
  std::mt19937 rng(31337);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_int_distribution<int> zero(0, 5);
  double worst = 0.0;
  for (int trial = 0; trial < 200000; ++trial) {
    Vector3d a(n(rng), n(rng), n(rng)), b(n(rng), n(rng), n(rng));
    for (int k = 0; k < 3; ++k)
      if (zero(rng) == 0) b[k] = 0.0;
    if (trial % 7 == 0) b = a + 1e-7 * b;    // nearly parallel
    if (trial % 11 == 0) b = -a + 1e-7 * b;  // nearly opposite
    if (b.isZero(0)) continue;
    const Vector3d as = a.normalized(), bs = b.normalized();
    const double expected = std::atan2(as.cross(bs).norm(), as.dot(bs));
    worst = std::max(worst, std::abs(ang(a, b) - expected));
  }
  EXPECT_LT(worst, 2e-15);
  EXPECT_EQ(ang({1, 0, 0}, {0, 1, 0}), kPi / 2);
  EXPECT_EQ(ang({1, 0, 0}, {-1, 0, 0}), kPi);
}

TEST(Angles, UangFoldsOppositeDirections) {
  EXPECT_DOUBLE_EQ(uang({1, 0, 0}, {-1, 0, 0}), 0.0);
  EXPECT_NEAR(uang({1, 0, 0}, {-1, 1, 0}), kPi / 4, 1e-15);
  EXPECT_NEAR(uang({1, 0, 0}, {0, 1, 0}), kPi / 2, 1e-15);
  EXPECT_NEAR(uang({2, 0, 0}, {-1, std::sqrt(3.0), 0}), kPi / 3, 1e-15);
}

TEST(DerivedDirections, LineNormalAndFrameAxis) {
  EXPECT_EQ(line_direction_W(LineAttr{{1, 2, 3}, {1, 2, 5}}), Vector3d(0, 0, 2));
  // (a - b) x (c - b) with a = (1,0,0), b = 0, c = (0,1,0): +z.
  EXPECT_EQ(plane_normal_W(PlaneAttr{{1, 0, 0}, {0, 0, 0}, {0, 1, 0}}), Vector3d(0, 0, 1));
  FrameAttr f{{0, 0, 0}, Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Vector3d::UnitY()))};
  EXPECT_TRUE(frame_z_W(f).isApprox(Vector3d(1, 0, 0), 1e-15));
  auto axis = axis_of(AttributeValue{f});
  ASSERT_TRUE(axis.has_value());
  EXPECT_TRUE(axis->unit_W.isApprox(Vector3d(1, 0, 0), 1e-15));
  EXPECT_FALSE(axis_of(AttributeValue{PointAttr{{0, 0, 0}}}).has_value());
  EXPECT_FALSE(axis_of(AttributeValue{PlaneAttr{{1, 0, 0}, {0, 0, 0}, {0, 1, 0}}}).has_value());
  auto line_axis = axis_of(AttributeValue{LineAttr{{1, 1, 1}, {1, 1, 4}}});
  ASSERT_TRUE(line_axis.has_value());
  EXPECT_EQ(line_axis->origin_W, Vector3d(1, 1, 1));
  EXPECT_EQ(line_axis->unit_W, Vector3d(0, 0, 1));
}

TEST(Closest, EveryKindByHand) {
  const Vector3d p(0.5, 0.5, 1.0);
  EXPECT_EQ(closest_W(AttributeValue{PointAttr{{3, 4, 5}}}, p), Vector3d(3, 4, 5));
  EXPECT_EQ(closest_W(AttributeValue{FrameAttr{{3, 4, 5}, Eigen::Quaterniond::Identity()}}, p),
            Vector3d(3, 4, 5));
  // Segment along x from 0 to 1: interior foot, then both clamped ends.
  const LineAttr l{{0, 0, 0}, {1, 0, 0}};
  EXPECT_TRUE(closest_W(AttributeValue{l}, p).isApprox(Vector3d(0.5, 0, 0)));
  EXPECT_EQ(closest_W(AttributeValue{l}, Vector3d(-2, 1, 0)), Vector3d(0, 0, 0));
  EXPECT_EQ(closest_W(AttributeValue{l}, Vector3d(7, 1, 0)), Vector3d(1, 0, 0));
  // Unit square at z = 0 (b at the origin): above it, beside an edge, beyond a corner.
  const PlaneAttr s{{1, 0, 0}, {0, 0, 0}, {0, 1, 0}};
  EXPECT_TRUE(closest_W(AttributeValue{s}, p).isApprox(Vector3d(0.5, 0.5, 0)));
  EXPECT_TRUE(closest_W(AttributeValue{s}, Vector3d(2, 0.5, 1)).isApprox(Vector3d(1, 0.5, 0)));
  EXPECT_TRUE(closest_W(AttributeValue{s}, Vector3d(-1, -1, -1)).isApprox(Vector3d(0, 0, 0)));
  EXPECT_TRUE(closest_W(AttributeValue{s}, Vector3d(3, 3, 0)).isApprox(Vector3d(1, 1, 0)));
}

TEST(Closest, SkewParallelogramIsNotTreatedAsARectangle) {
  // b = 0, e1 = a - b = (1,0,0), e2 = c - b = (1,1,0): a sheared region. The point (0, 1, 0)
  // has s = -1, t = 1 in oblique coordinates; the nearest point is on edge b-c at (0.5,0.5,0).
  const PlaneAttr s{{1, 0, 0}, {0, 0, 0}, {1, 1, 0}};
  EXPECT_TRUE(closest_W(AttributeValue{s}, Vector3d(0, 1, 0)).isApprox(Vector3d(0.5, 0.5, 0)));
  EXPECT_TRUE(closest_on_region_W(s, Vector3d(0, 1, 0)).isApprox(Vector3d(0.5, 0.5, 0)));
}

// Brute force: the nearest of a dense sampling of the set can be no nearer than the analytic
// answer, and the analytic answer must itself lie in the set.
TEST(Closest, MatchesBruteForceSamplingOnRandomGeometry) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto rv = [&] { return Vector3d(u(rng), u(rng), u(rng)); };
  constexpr int kGrid = 120;
  for (int trial = 0; trial < 200; ++trial) {
    const PlaneAttr s{rv(), rv(), rv()};
    const LineAttr l{rv(), rv()};
    const Vector3d p = 2.0 * rv();
    const Vector3d cs = closest_W(AttributeValue{s}, p);
    const Vector3d cl = closest_W(AttributeValue{l}, p);
    double best_plane = INFINITY, best_line = INFINITY;
    for (int i = 0; i <= kGrid; ++i) {
      const double a = double(i) / kGrid;
      best_line = std::min(best_line, (l.a_W + a * (l.b_W - l.a_W) - p).norm());
      for (int j = 0; j <= kGrid; ++j) {
        const double b = double(j) / kGrid;
        const Vector3d q = s.b_W + a * (s.a_W - s.b_W) + b * (s.c_W - s.b_W);
        best_plane = std::min(best_plane, (q - p).norm());
      }
    }
    EXPECT_LE((cs - p).norm(), best_plane + 1e-12) << "trial " << trial;
    EXPECT_LE((cl - p).norm(), best_line + 1e-12) << "trial " << trial;
    // The sampled optimum is within one grid cell of the true one.
    const double cell = ((s.a_W - s.b_W).norm() + (s.c_W - s.b_W).norm()) / kGrid;
    EXPECT_GE((cs - p).norm(), best_plane - cell) << "trial " << trial;
    // In the region: solve cs = b + s e1 + t e2 and check s, t in [0,1].
    Eigen::Matrix<double, 3, 2> e;
    e << s.a_W - s.b_W, s.c_W - s.b_W;
    const Eigen::Vector2d st = e.colPivHouseholderQr().solve(cs - s.b_W);
    EXPECT_GE(st.minCoeff(), -1e-9);
    EXPECT_LE(st.maxCoeff(), 1 + 1e-9);
    EXPECT_LE((e * st + s.b_W - cs).norm(), 1e-9);
  }
}

TEST(Prepare, PrecomputesUnitDirections) {
  const auto line = prepare(AttributeValue{LineAttr{{0, 0, 1}, {0, 0, 3}}});
  EXPECT_EQ(line.kind, AttributeKind::kLine);
  EXPECT_EQ(line.unit_W, Vector3d(0, 0, 1));
  EXPECT_DOUBLE_EQ(line.inv11, 0.25);
  const auto plane = prepare(AttributeValue{PlaneAttr{{0, 2, 0}, {0, 0, 0}, {2, 0, 0}}});
  // (a-b) x (c-b) = (0,2,0) x (2,0,0) = (0,0,-4): unit -z.
  EXPECT_TRUE(plane.unit_W.isApprox(Vector3d(0, 0, -1)));
  const auto point = prepare(AttributeValue{PointAttr{{1, 2, 3}}});
  EXPECT_EQ(point.unit_W, Vector3d::Zero());
  EXPECT_EQ(point.anchor_W, Vector3d(1, 2, 3));
}

}  // namespace
}  // namespace mdesc::descriptor
