#pragma once
// Batch forms of the hottest kernels of kernel.hpp, for CostPlan::cost: one loop per
// descriptor form over the calls of one sample, reading the geometry from columns (one array
// per coordinate) so that no iteration branches on the descriptor or the attribute kind and
// the compiler can vectorize. Each computes, operation for operation, what evaluate_kernel
// computes for the same call (Eigen's dot and squaredNorm add left to right: (x + y) + z), so
// the results are the same bits; motion_table_test.cpp checks that on random geometry.
//
// Where SSE2 is there (every x86-64), two positions go per step in 128-bit registers
// (namespace x2): the same IEEE operations in the same order, lane by lane, so again the same
// bits; GCC does not vectorize these loops itself (the table lookup of atan2_nonneg is a
// gather, and the selects it cannot if-convert).
//
// Columns at position p (CostPlan::lay_out):
//   angle forms:  0-2 the unit direction u (line/frame u, plane normal n), 3 the target (rad)
//   toward forms: 0-2 the anchor (point q, frame o, line a) (m), 3-5 the line's edge b - a (m),
//                 6 the line's 1/|b - a|^2 (1/m^2)

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "kernel.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#define MDESC_BATCH_X2 1
#endif

namespace mdesc::descriptor::detail {

/// Where a batch kernel writes, by position: the cost before use (in [0, 1] when defined),
/// |closest(X, p) - p| (m) and closest(X, p) itself (m, one array per coordinate) for the
/// toward forms, and whether the call is defined.
struct BatchOut {
  double* value;
  double* distance;
  std::uint8_t* defined;
  std::array<double*, 3> target;
};

using Columns = std::array<const double*, 7>;

// std::clamp by value: the same result, and a select GCC can if-convert (std::clamp picks
// among references).
inline double clamp_value(double v, double lo, double hi) { return v < lo ? lo : hi < v ? hi : v; }

// evaluate_kernel's tail: undefined when NaN, else clamped to [0, 1].
inline void finish(double cost, bool defined, std::size_t p, const BatchOut& out) {
  out.value[p] = clamp_value(cost, 0.0, 1.0);
  out.defined[p] = static_cast<std::uint8_t>(defined & !std::isnan(cost));
}

enum class AngleForm : std::uint8_t { kUnsigned, kFromNormal, kToLine, kToPlane };

#if MDESC_BATCH_X2
/// Two lanes of the scalar helpers above.
namespace x2 {

using V = __m128d;
inline V set1(double v) { return _mm_set1_pd(v); }
inline V add(V a, V b) { return _mm_add_pd(a, b); }
inline V sub(V a, V b) { return _mm_sub_pd(a, b); }
inline V mul(V a, V b) { return _mm_mul_pd(a, b); }
inline V div(V a, V b) { return _mm_div_pd(a, b); }
/// mask ? a : b, lane by lane (a mask lane is all ones or all zeros).
inline V select(V mask, V a, V b) { return _mm_or_pd(_mm_and_pd(mask, a), _mm_andnot_pd(mask, b)); }
inline V abs(V a) { return _mm_andnot_pd(_mm_set1_pd(-0.0), a); }
inline V clamp_value(V v, double lo, double hi) {
  const V l = set1(lo), h = set1(hi);
  return select(_mm_cmplt_pd(v, l), l, select(_mm_cmplt_pd(h, v), h, v));
}
/// x . y + z, as (x0 y0 + x1 y1) + x2 y2 (the scalar order).
inline V dot3(V ax, V ay, V az, V bx, V by, V bz) {
  return add(add(mul(ax, bx), mul(ay, by)), mul(az, bz));
}

/// atan2_nonneg in two lanes, operation for operation.
inline V atan2_nonneg(V y, V x) {
  const V ax = abs(x);
  const V hi = select(_mm_cmplt_pd(y, ax), ax, y);
  const V lo = select(_mm_cmplt_pd(ax, y), ax, y);
  const V ratio = div(lo, hi);
  const V in_range = _mm_and_pd(_mm_cmpge_pd(ratio, set1(0.0)), _mm_cmple_pd(ratio, set1(1.0)));
  const V t = _mm_and_pd(in_range, ratio);  // ratio, or 0.0
  const __m128i k = _mm_cvttpd_epi32(add(mul(t, set1(16.0)), set1(0.5)));
  const V tk = mul(_mm_cvtepi32_pd(k), set1(0.0625));  // k / 16, exactly (a power of two)
  const V z = div(sub(t, tk), add(set1(1.0), mul(t, tk)));
  const V z2 = mul(z, z);
  V poly = sub(set1(1.0 / 9), div(z2, set1(11.0)));
  poly = add(set1(-1.0 / 7), mul(z2, poly));
  poly = add(set1(1.0 / 5), mul(z2, poly));
  poly = add(set1(-1.0 / 3), mul(z2, poly));
  poly = add(set1(1.0), mul(z2, poly));
  const auto k0 = static_cast<std::size_t>(_mm_cvtsi128_si32(k));
  const auto k1 = static_cast<std::size_t>(_mm_cvtsi128_si32(_mm_shuffle_epi32(k, 1)));
  const V a_low = add(mul(z, poly), _mm_set_pd(kAtanSixteenths[k1], kAtanSixteenths[k0]));
  const V above = _mm_and_pd(_mm_cmpgt_pd(y, ax), _mm_cmplt_pd(y, set1(INFINITY)));
  const V a_right = select(above, sub(set1(kHalfPi), a_low), a_low);
  return select(_mm_cmplt_pd(x, set1(0.0)), sub(set1(kPi), a_right), a_right);
}

/// finish() for positions p and p + 1; `defined` is a mask.
inline void finish(V cost, V defined, std::size_t p, const BatchOut& out) {
  _mm_storeu_pd(out.value + p, clamp_value(cost, 0.0, 1.0));
  const int ok = _mm_movemask_pd(_mm_andnot_pd(_mm_cmpunord_pd(cost, cost), defined));
  out.defined[p] = static_cast<std::uint8_t>(ok & 1);
  out.defined[p + 1] = static_cast<std::uint8_t>((ok >> 1) & 1);
}

inline V all_ones() { return _mm_castsi128_pd(_mm_set1_epi32(-1)); }

/// angle_costs at positions [p, end) two at a time; returns where the pairs stop (the scalar
/// loop does the last position of an odd count).
template <AngleForm kForm>
std::size_t angle_pairs(const PreparedSample& s, const Columns& col, std::size_t p, std::size_t end,
                        const BatchOut& out) {
  const V vix = set1(s.i_unit_W.x()), viy = set1(s.i_unit_W.y()), viz = set1(s.i_unit_W.z());
  for (; p + 2 <= end; p += 2) {
    const V vux = _mm_loadu_pd(col[0] + p), vuy = _mm_loadu_pd(col[1] + p),
            vuz = _mm_loadu_pd(col[2] + p);
    const V cx = sub(mul(viy, vuz), mul(viz, vuy));
    const V cy = sub(mul(viz, vux), mul(vix, vuz));
    const V cz = sub(mul(vix, vuy), mul(viy, vux));
    const V sn = _mm_sqrt_pd(dot3(cx, cy, cz, cx, cy, cz));
    const V cs = dot3(vix, viy, viz, vux, vuy, vuz);
    V cost;
    if constexpr (kForm == AngleForm::kUnsigned) {
      cost = div(x2::atan2_nonneg(sn, x2::abs(cs)), set1(kHalfPi));
    } else if constexpr (kForm == AngleForm::kFromNormal) {
      cost = div(x2::atan2_nonneg(x2::abs(cs), sn), set1(kHalfPi));
    } else if constexpr (kForm == AngleForm::kToLine) {
      cost = div(x2::abs(sub(x2::atan2_nonneg(sn, cs), _mm_loadu_pd(col[3] + p))), set1(kPi));
    } else {
      cost = div(x2::abs(sub(x2::atan2_nonneg(x2::abs(cs), sn), _mm_loadu_pd(col[3] + p))),
                 set1(kHalfPi));
    }
    x2::finish(cost, all_ones(), p, out);
  }
  return p;
}

/// toward_costs at positions [p, end) two at a time; returns where the pairs stop.
template <bool kLine, bool kAway>
std::size_t toward_pairs(const PreparedSample& s, double eps_d, const Columns& col, std::size_t p,
                         std::size_t end, const BatchOut& out) {
  const V vpx = set1(s.p_WE.x()), vpy = set1(s.p_WE.y()), vpz = set1(s.p_WE.z());
  const V vix = set1(s.i_unit_W.x()), viy = set1(s.i_unit_W.y()), viz = set1(s.i_unit_W.z());
  const V vmoving = !s.linear_idle ? all_ones() : set1(0.0);
  for (; p + 2 <= end; p += 2) {
    V tx = _mm_loadu_pd(col[0] + p), ty = _mm_loadu_pd(col[1] + p), tz = _mm_loadu_pd(col[2] + p);
    if constexpr (kLine) {
      const V vex = _mm_loadu_pd(col[3] + p), vey = _mm_loadu_pd(col[4] + p),
              vez = _mm_loadu_pd(col[5] + p);
      const V along = dot3(sub(vpx, tx), sub(vpy, ty), sub(vpz, tz), vex, vey, vez);
      const V f = x2::clamp_value(mul(along, _mm_loadu_pd(col[6] + p)), 0.0, 1.0);
      tx = add(tx, mul(f, vex));
      ty = add(ty, mul(f, vey));
      tz = add(tz, mul(f, vez));
    }
    _mm_storeu_pd(out.target[0] + p, tx);
    _mm_storeu_pd(out.target[1] + p, ty);
    _mm_storeu_pd(out.target[2] + p, tz);
    const V dx = sub(tx, vpx), dy = sub(ty, vpy), dz = sub(tz, vpz);
    const V dist = _mm_sqrt_pd(dot3(dx, dy, dz, dx, dy, dz));
    _mm_storeu_pd(out.distance + p, dist);
    const V cos_angle = x2::clamp_value(div(dot3(vix, viy, viz, dx, dy, dz), dist), -1.0, 1.0);
    const V toward_far = mul(set1(0.5), sub(set1(1.0), cos_angle));
    const V toward = _mm_and_pd(_mm_cmpge_pd(dist, set1(eps_d)), toward_far);  // or 0.0
    const V cost = kAway ? sub(set1(1.0), toward) : toward;
    const V finite = _mm_cmplt_pd(x2::abs(dist), set1(INFINITY));
    x2::finish(cost, _mm_and_pd(vmoving, finite), p, out);
  }
  return p;
}

}  // namespace x2
#endif

/// The angle descriptors (parallel-to, perpendicular-to, angle-between) against the linear
/// command direction i, at positions [begin, end).
template <AngleForm kForm>
void angle_costs(const PreparedSample& s, const Columns& col, std::size_t begin, std::size_t end,
                 const BatchOut& out) {
  if (s.linear_idle) {
    for (std::size_t p = begin; p < end; ++p) out.defined[p] = 0;
    return;
  }
  std::size_t p = begin;
#if MDESC_BATCH_X2
  p = x2::angle_pairs<kForm>(s, col, p, end, out);
#endif
  const double ix = s.i_unit_W.x(), iy = s.i_unit_W.y(), iz = s.i_unit_W.z();
  const double* __restrict ux = col[0];
  const double* __restrict uy = col[1];
  const double* __restrict uz = col[2];
  const double* __restrict target_rad = col[3];
  for (; p < end; ++p) {
    // i x u and i . u: sin and cos of ang(i, u) (unit vectors).
    const double cx = iy * uz[p] - iz * uy[p];
    const double cy = iz * ux[p] - ix * uz[p];
    const double cz = ix * uy[p] - iy * ux[p];
    const double sn = std::sqrt(cx * cx + cy * cy + cz * cz);
    const double cs = ix * ux[p] + iy * uy[p] + iz * uz[p];
    double cost;
    if constexpr (kForm == AngleForm::kUnsigned) {
      cost = atan2_nonneg(sn, std::abs(cs)) / kHalfPi;
    } else if constexpr (kForm == AngleForm::kFromNormal) {
      cost = atan2_nonneg(std::abs(cs), sn) / kHalfPi;
    } else if constexpr (kForm == AngleForm::kToLine) {
      cost = std::abs(atan2_nonneg(sn, cs) - target_rad[p]) / kPi;
    } else {
      cost = std::abs(atan2_nonneg(std::abs(cs), sn) - target_rad[p]) / kHalfPi;
    }
    finish(cost, true, p, out);
  }
}

/// direction-of (kAway false) and opposite-to (kAway true) a point or frame (kLine false:
/// the target is the anchor) or a line (kLine true: the closest point of segment a-b), at
/// positions [begin, end). The distance is written even when the sample is idle.
template <bool kLine, bool kAway>
void toward_costs(const PreparedSample& s, double eps_d, const Columns& col, std::size_t begin,
                  std::size_t end, const BatchOut& out) {
  std::size_t p = begin;
#if MDESC_BATCH_X2
  p = x2::toward_pairs<kLine, kAway>(s, eps_d, col, p, end, out);
#endif
  const double px = s.p_WE.x(), py = s.p_WE.y(), pz = s.p_WE.z();
  const double ix = s.i_unit_W.x(), iy = s.i_unit_W.y(), iz = s.i_unit_W.z();
  const bool moving = !s.linear_idle;
  const double* __restrict ax = col[0];
  const double* __restrict ay = col[1];
  const double* __restrict az = col[2];
  const double* __restrict ex = col[3];
  const double* __restrict ey = col[4];
  const double* __restrict ez = col[5];
  const double* __restrict inv11 = col[6];
  for (; p < end; ++p) {
    double tx = ax[p], ty = ay[p], tz = az[p];  // closest(X, p) (m)
    if constexpr (kLine) {
      // s = (p - a).e / |e|^2 clamped to [0, 1]; target a + s e.
      const double along = (px - ax[p]) * ex[p] + (py - ay[p]) * ey[p] + (pz - az[p]) * ez[p];
      const double f = clamp_value(along * inv11[p], 0.0, 1.0);
      tx = ax[p] + f * ex[p];
      ty = ay[p] + f * ey[p];
      tz = az[p] + f * ez[p];
    }
    out.target[0][p] = tx;
    out.target[1][p] = ty;
    out.target[2][p] = tz;
    const double dx = tx - px, dy = ty - py, dz = tz - pz;  // m
    const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
    out.distance[p] = dist;
    // (1 - cos ang(i, d)) / 2, 0 within eps_d of the target.
    const double cos_angle = clamp_value((ix * dx + iy * dy + iz * dz) / dist, -1.0, 1.0);
    const double toward_far = 0.5 * (1.0 - cos_angle);  // computed always, used from eps_d on
    const double toward = dist >= eps_d ? toward_far : 0.0;
    const double away = 1.0 - toward;
    finish(kAway ? away : toward, moving & std::isfinite(dist), p, out);
  }
}

}  // namespace mdesc::descriptor::detail
