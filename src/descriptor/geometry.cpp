#include "mdesc/descriptor/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "kernel.hpp"

namespace mdesc::descriptor {
namespace {

template <class... F>
struct Overload : F... {
  using F::operator()...;
};
// Written out for clang 14 (the fuzz build), which lacks class template argument deduction
// for aggregates.
template <class... F>
Overload(F...) -> Overload<F...>;

// v / max|v_i|: same direction, components in [-1, 1], so squared norms cannot overflow or
// underflow to zero. False when v is zero or not finite.
bool rescale(const Eigen::Vector3d& v, Eigen::Vector3d& out) {
  const double m = v.cwiseAbs().maxCoeff();
  if (!(m > 0.0) || !std::isfinite(m)) return false;
  out = v / m;
  return true;
}

}  // namespace

AttributeKind kind_of(const AttributeValue& v) {
  return std::visit(Overload{[](const PointAttr&) { return AttributeKind::kPoint; },
                             [](const LineAttr&) { return AttributeKind::kLine; },
                             [](const PlaneAttr&) { return AttributeKind::kPlane; },
                             [](const FrameAttr&) { return AttributeKind::kFrame; }},
                    v);
}

double ang(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  Eigen::Vector3d as, bs;
  if (!rescale(a, as) || !rescale(b, bs)) return 0.0;
  // atan2(|a x b|, a.b) (rad): both arguments scale with |a||b|, so the rescaling is exact.
  return detail::atan2_nonneg(as.cross(bs).norm(), as.dot(bs));
}

double uang(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double t = ang(a, b);
  return std::min(t, std::numbers::pi - t);
}

Eigen::Vector3d closest_on_segment_W(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                                     const Eigen::Vector3d& p_W) {
  return detail::closest_on_segment(a_W, b_W, p_W);
}

Eigen::Vector3d closest_on_region_W(const PlaneAttr& s, const Eigen::Vector3d& p_W) {
  return closest_W(prepare(AttributeValue{s}), p_W);
}

Eigen::Vector3d closest_W(const AttributeValue& x, const Eigen::Vector3d& p_W) {
  return closest_W(prepare(x), p_W);
}

std::optional<Axis> axis_of(const AttributeValue& x) {
  const PreparedGeometry g = prepare(x);
  if (g.kind != AttributeKind::kLine && g.kind != AttributeKind::kFrame) return std::nullopt;
  return Axis{g.anchor_W, g.unit_W};
}

PreparedGeometry prepare(const AttributeValue& x) {
  PreparedGeometry g;
  g.kind = kind_of(x);
  auto unit = [](const Eigen::Vector3d& v) {
    Eigen::Vector3d s;
    return rescale(v, s) ? Eigen::Vector3d(s.normalized()) : Eigen::Vector3d::Zero();
  };
  std::visit(Overload{[&](const PointAttr& q) { g.anchor_W = q.p_W; },
                      [&](const LineAttr& l) {
                        g.anchor_W = l.a_W;
                        g.edge1_W = l.b_W - l.a_W;
                        g.unit_W = unit(g.edge1_W);
                        const double len2 = g.edge1_W.squaredNorm();
                        g.inv11 = len2 > 0.0 ? 1.0 / len2 : 0.0;
                      },
                      [&](const PlaneAttr& s) {
                        g.anchor_W = s.b_W;
                        g.edge1_W = s.a_W - s.b_W;
                        g.edge2_W = s.c_W - s.b_W;
                        g.unit_W = unit(g.edge1_W.cross(g.edge2_W));
                        // Inverse of the Gram matrix [e1.e1 e1.e2; e1.e2 e2.e2] (1/m^2), used to
                        // project p onto the plane in (s, t) coordinates.
                        const double g11 = g.edge1_W.squaredNorm();
                        const double g12 = g.edge1_W.dot(g.edge2_W);
                        const double g22 = g.edge2_W.squaredNorm();
                        const double det = g11 * g22 - g12 * g12;
                        if (det > 0.0 && std::isfinite(det)) {
                          g.inv11 = g22 / det;
                          g.inv12 = -g12 / det;
                          g.inv22 = g11 / det;
                        }
                      },
                      [&](const FrameAttr& f) {
                        g.anchor_W = f.o_W;
                        g.unit_W =
                            unit(f.q_W.coeffs().squaredNorm() > 0.0 ? Eigen::Vector3d(frame_z_W(f))
                                                                    : Eigen::Vector3d::UnitZ());
                      }},
             x);
  return g;
}

Eigen::Vector3d closest_W(const PreparedGeometry& g, const Eigen::Vector3d& p_W) {
  return detail::closest_prepared(g, p_W);
}

}  // namespace mdesc::descriptor
