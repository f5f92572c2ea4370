#pragma once
// Batch forms of the hottest kernels of kernel.hpp, for CostPlan::cost: one loop per
// descriptor form over the calls of one sample, reading the geometry from columns (one array
// per coordinate) so that no iteration branches on the descriptor or the attribute kind and
// the compiler can vectorize. Each computes, operation for operation, what evaluate_kernel
// computes for the same call (Eigen's dot and squaredNorm add left to right: (x + y) + z), so
// the results are the same bits; motion_table_test.cpp checks that on random geometry.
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

namespace mdesc::descriptor::detail {

/// Where a batch kernel writes, by position: the cost before use (in [0, 1] when defined),
/// |closest(X, p) - p| (m) for the toward forms, and whether the call is defined.
struct BatchOut {
  double* value;
  double* distance;
  std::uint8_t* defined;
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

/// The angle descriptors (parallel-to, perpendicular-to, angle-between) against the linear
/// command direction i, at positions [begin, end).
template <AngleForm kForm>
void angle_costs(const PreparedSample& s, const Columns& col, std::size_t begin, std::size_t end,
                 const BatchOut& out) {
  if (s.linear_idle) {
    for (std::size_t p = begin; p < end; ++p) out.defined[p] = 0;
    return;
  }
  const double ix = s.i_unit_W.x(), iy = s.i_unit_W.y(), iz = s.i_unit_W.z();
  const double* __restrict ux = col[0];
  const double* __restrict uy = col[1];
  const double* __restrict uz = col[2];
  const double* __restrict target_rad = col[3];
  for (std::size_t p = begin; p < end; ++p) {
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
  for (std::size_t p = begin; p < end; ++p) {
    double tx = ax[p], ty = ay[p], tz = az[p];  // closest(X, p) (m)
    if constexpr (kLine) {
      // s = (p - a).e / |e|^2 clamped to [0, 1]; target a + s e.
      const double along =
          (px - ax[p]) * ex[p] + (py - ay[p]) * ey[p] + (pz - az[p]) * ez[p];
      const double f = clamp_value(along * inv11[p], 0.0, 1.0);
      tx = ax[p] + f * ex[p];
      ty = ay[p] + f * ey[p];
      tz = az[p] + f * ez[p];
    }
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
