#pragma once
// The one implementation of every descriptor cost (man/mdesc-descriptors.7), shared by the
// single-call API (cost.cpp: explain, tests) and the batch path (motion_table.cpp: score), so the
// two can never disagree. Header-only so the batch loop can inline it.
//
// Notation: all vectors in the world frame W. î = v/|v| (unitless), ŵ = w/|w|, û the unit
// direction of the attribute (line u/|u|, frame z, plane normal n/|n|). For unit vectors
// a, b: s = |a x b| = sin ang(a,b) and c = a.b = cos ang(a,b), so
//   ang(a,b)        = atan2(s, c)          in [0, pi]
//   uang(a,b)       = atan2(s, |c|)        in [0, pi/2]   (min(ang, pi - ang))
//   |pi/2 - ang|    = atan2(|c|, s)        in [0, pi/2]
// which keeps every formula on atan2 (robust near 0 and pi) and needs no acos.

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "mdesc/descriptor/cost.hpp"

namespace mdesc::descriptor::detail {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kHalfPi = std::numbers::pi / 2.0;
inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;

/// atan(k/16), k = 0..16: the anchors of atan2_nonneg's table reduction.
inline const std::array<double, 17> kAtanSixteenths = [] {
  std::array<double, 17> a{};
  for (int k = 0; k <= 16; ++k) a[static_cast<std::size_t>(k)] = std::atan(k / 16.0);
  return a;
}();

/// atan2(y, x) (rad) in [0, pi] for y >= 0; a few ulp from std::atan2 and about twice as fast,
/// which matters because scoring evaluates it for every call of every action each sample.
/// Reduction: t = min(y,|x|)/max(y,|x|) in [0,1]; t_k = round(16 t)/16;
/// atan t = atan t_k + atan z with z = (t - t_k)/(1 + t t_k), |z| <= 1/32, where the odd
/// series to z^11 is exact to ~1e-21; then reflect into the octant of (x, y).
/// NaN or infinite inputs give a finite angle rather than NaN (callers check finiteness): 0 or
/// pi by the sign of x when max(y, |x|) is 0, infinite or NaN.
/// Branch-free, so the batch loops (batch_kernel.hpp) that call it per element vectorize:
/// every operation runs unconditionally and ?: only picks among results (a conditional
/// floating-point operation or table load keeps GCC from if-converting a loop).
inline double atan2_nonneg(double y, double x) {
  const double ax = std::abs(x);
  const double hi = y < ax ? ax : y, lo = ax < y ? ax : y;  // std::max/min, by value
  const double ratio = lo / hi;                             // in [0, 1], or NaN (0/0, inf/inf)
  const double t = ratio >= 0.0 && ratio <= 1.0 ? ratio : 0.0;
  const int k = static_cast<int>(t * 16.0 + 0.5);
  const double tk = k / 16.0;
  const double z = (t - tk) / (1.0 + t * tk);
  const double z2 = z * z;
  const double a_low =
      z * (1.0 + z2 * (-1.0 / 3 + z2 * (1.0 / 5 + z2 * (-1.0 / 7 + z2 * (1.0 / 9 - z2 / 11.0))))) +
      kAtanSixteenths[static_cast<std::size_t>(k)];
  // Above the diagonal reflect; not for y = inf, whose t is 0 and whose answer is 0 or pi.
  const double a_right = y > ax && y < INFINITY ? kHalfPi - a_low : a_low;
  return x < 0.0 ? kPi - a_right : a_right;
}

/// The point of segment a-b nearest to p (m).
inline Eigen::Vector3d closest_on_segment(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                                          const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d e = b_W - a_W;
  const double len2 = e.squaredNorm();  // m^2
  if (!(len2 > 0.0)) return a_W;
  // s = (p - a).e / |e|^2, clamped to the segment.
  const double s = std::clamp((p_W - a_W).dot(e) / len2, 0.0, 1.0);
  return a_W + s * e;
}

/// closest(X, p) from prepared geometry (m): see closest_W in geometry.hpp.
inline Eigen::Vector3d closest_prepared(const PreparedGeometry& g, const Eigen::Vector3d& p_W) {
  switch (g.kind) {
    case AttributeKind::kPoint:
    case AttributeKind::kFrame:
      return g.anchor_W;
    case AttributeKind::kLine: {
      const double s = std::clamp((p_W - g.anchor_W).dot(g.edge1_W) * g.inv11, 0.0, 1.0);
      return g.anchor_W + s * g.edge1_W;
    }
    case AttributeKind::kPlane: {
      // (s, t) = G^-1 [d.e1, d.e2] with d = p - b: the foot of p on the plane in oblique
      // coordinates. Inside the unit square it is the answer. Otherwise, the region being
      // convex, the answer lies on an edge whose line has the foot on its outer side: s < 0
      // edge b-c, s > 1 edge a-(a+e2), t < 0 edge b-a, t > 1 edge c-(c+e1); at most two.
      const Eigen::Vector3d d = p_W - g.anchor_W;
      const double r1 = d.dot(g.edge1_W), r2 = d.dot(g.edge2_W);
      const double s = g.inv11 * r1 + g.inv12 * r2;
      const double t = g.inv12 * r1 + g.inv22 * r2;
      if (s >= 0.0 && s <= 1.0 && t >= 0.0 && t <= 1.0)
        return g.anchor_W + s * g.edge1_W + t * g.edge2_W;
      Eigen::Vector3d best = g.anchor_W;
      double best_d2 = INFINITY;
      auto try_edge = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
        const Eigen::Vector3d q = closest_on_segment(from, to, p_W);
        const double d2 = (q - p_W).squaredNorm();  // m^2
        if (d2 < best_d2) {
          best_d2 = d2;
          best = q;
        }
      };
      const Eigen::Vector3d& b = g.anchor_W;
      if (!(s >= 0.0)) try_edge(b, b + g.edge2_W);
      if (!(s <= 1.0)) try_edge(b + g.edge1_W, b + g.edge1_W + g.edge2_W);
      if (!(t >= 0.0)) try_edge(b, b + g.edge1_W);
      if (!(t <= 1.0)) try_edge(b + g.edge2_W, b + g.edge2_W + g.edge1_W);
      return best;
    }
  }
  return g.anchor_W;
}

/// Evaluates one call; writes the cost (before the final clamp) and returns why it is
/// undefined, or Undefined::kNo. `distance_m`, when given, receives |closest(X,p) - p| (m) for
/// direction-of / opposite-to even when the sample is idle (the proximity term needs it).
/// With kDetail the explain fields of `*e` are filled as well.
template <bool kDetail>
[[gnu::always_inline]] inline Undefined evaluate_kernel(DescriptorId id, const PreparedGeometry& g,
                                                        double number, const PreparedSample& s,
                                                        const MotionThresholds& th, double& cost,
                                                        double* distance_m, CallEvaluation* e) {
  using K = AttributeKind;
  const bool line_like = g.kind == K::kLine || g.kind == K::kFrame;
  const bool plane = g.kind == K::kPlane;
  const Eigen::Vector3d& u = g.unit_W;
  auto note_angle = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    if constexpr (kDetail) {
      e->reference_W = b;
      e->angle_rad = atan2_nonneg(a.cross(b).norm(), a.dot(b));
    }
  };

  switch (id) {
    case DescriptorId::kParallelTo:
    case DescriptorId::kPerpendicularTo:
    case DescriptorId::kAngleBetween: {
      if (!line_like && !plane) return Undefined::kKindNotAccepted;
      if (s.linear_idle) return Undefined::kLinearIdle;
      const double sn = s.i_unit_W.cross(u).norm();  // sin ang(i, u|n)
      const double cs = s.i_unit_W.dot(u);           // cos ang(i, u|n)
      note_angle(s.i_unit_W, u);
      if (id == DescriptorId::kAngleBetween) {
        const double target_rad = number * kRadPerDeg;
        if (line_like) {
          // |ang(i, u) - DEG| / pi: the angle to the directed line a->b.
          cost = std::abs(atan2_nonneg(sn, cs) - target_rad) / kPi;
        } else {
          // The angle between i and the plane is |pi/2 - ang(i, n)| in [0, pi/2];
          // cost |that - DEG| / (pi/2), so 0 deg matches parallel-to, 90 perpendicular-to.
          cost = std::abs(atan2_nonneg(std::abs(cs), sn) - target_rad) / kHalfPi;
        }
      } else if ((id == DescriptorId::kParallelTo) == line_like) {
        // parallel-to line/frame, perpendicular-to plane: uang(i, u|n) / (pi/2).
        cost = atan2_nonneg(sn, std::abs(cs)) / kHalfPi;
      } else {
        // perpendicular-to line/frame, parallel-to plane: |pi/2 - ang(i, u|n)| / (pi/2).
        cost = atan2_nonneg(std::abs(cs), sn) / kHalfPi;
      }
      break;
    }

    case DescriptorId::kDirectionOf:
    case DescriptorId::kOppositeTo: {
      const Eigen::Vector3d target_W = closest_prepared(g, s.p_WE);
      const Eigen::Vector3d d_W = target_W - s.p_WE;  // m
      const double dist = d_W.norm();                 // m
      if (distance_m) *distance_m = dist;
      if constexpr (kDetail) {
        e->target_W = target_W;
        e->distance_m = dist;
      }
      if (s.linear_idle) return Undefined::kLinearIdle;
      if (!std::isfinite(dist)) return Undefined::kNumeric;
      double toward = 0.0;  // direction-of cost: 0 when already within eps_d of X
      if (dist >= th.eps_d) {
        // (1 - cos ang(i, d)) / 2 with cos ang = î.d / |d|.
        const double cos_angle = std::clamp(s.i_unit_W.dot(d_W) / dist, -1.0, 1.0);
        toward = 0.5 * (1.0 - cos_angle);
        note_angle(s.i_unit_W, Eigen::Vector3d(d_W / dist));
      }
      cost = id == DescriptorId::kOppositeTo ? 1.0 - toward : toward;
      break;
    }

    case DescriptorId::kRotateAround: {
      if (!line_like) return Undefined::kKindNotAccepted;
      if (!s.angular_idle) {
        // uang(w, u) / (pi/2): spinning about the axis itself.
        const double sn = s.w_unit_W.cross(u).norm(), cs = s.w_unit_W.dot(u);
        cost = atan2_nonneg(sn, std::abs(cs)) / kHalfPi;
        if constexpr (kDetail) e->used_angular = true;
        note_angle(s.w_unit_W, u);
        break;
      }
      if (s.linear_idle) return Undefined::kIdle;
      // r = radial vector (m) from the (infinite) axis to p; the circle about the axis through
      // p has tangent u x r / |r|. Cost uang(i, u x r) / (pi/2).
      const Eigen::Vector3d rel_W = s.p_WE - g.anchor_W;
      const double along = rel_W.dot(u);  // m
      const Eigen::Vector3d r_W = rel_W - along * u;
      const double r = r_W.norm();
      if constexpr (kDetail) {
        e->target_W = Eigen::Vector3d(g.anchor_W + along * u);
        e->distance_m = std::isfinite(r) ? r : 0.0;
      }
      if (!std::isfinite(r)) return Undefined::kNumeric;
      if (r < th.eps_d) return Undefined::kOnAxis;
      const Eigen::Vector3d t_W = u.cross(r_W) / r;  // unit tangent
      const double sn = s.i_unit_W.cross(t_W).norm(), cs = s.i_unit_W.dot(t_W);
      cost = atan2_nonneg(sn, std::abs(cs)) / kHalfPi;
      note_angle(s.i_unit_W, t_W);
      break;
    }

    case DescriptorId::kTilt: {
      if (!line_like) return Undefined::kKindNotAccepted;
      if (s.angular_idle) return Undefined::kAngularIdle;
      // |pi/2 - ang(w, u)| / (pi/2): rotation about an axis across X.
      const double sn = s.w_unit_W.cross(u).norm(), cs = s.w_unit_W.dot(u);
      cost = atan2_nonneg(std::abs(cs), sn) / kHalfPi;
      if constexpr (kDetail) e->used_angular = true;
      note_angle(s.w_unit_W, u);
      break;
    }

    case DescriptorId::kReachable:
      return Undefined::kGate;
  }
  if (std::isnan(cost)) return Undefined::kNumeric;
  cost = std::clamp(cost, 0.0, 1.0);
  return Undefined::kNo;
}

}  // namespace mdesc::descriptor::detail
