#pragma once
// Quasi-stationary dislocation velocity (model.md eqs. (14)-(16)): the root of the drag balance
// B V / (1 - V^2/c_t^2)^(3/2) = F_eff, written as |zeta| = u / (1 - u^2)^(3/2), u = |V|/c_t.
// With t the real root of t^3 + t = |zeta|, u = t^(3/2) / sqrt(|zeta|). The article's closed
// form for t cancels catastrophically for small zeta, so t comes from Newton's method started
// above the root (monotone convergence, as f is convex and increasing for t > 0).
#include <cmath>
#include <type_traits>

#include "simd/simd.hpp"

namespace annsph::material {

// the kernels' number types and branch helpers (solver/simd/simd.hpp)
using simd::any, simd::kLanes, simd::load, simd::Mask, simd::RealV, simd::select, simd::store;

// Returns V / c_t for the dimensionless drive zeta = F_eff / (c_t B); |result| < 1. Real: double
// or RealV (solver/simd/simd.hpp).
template <class Real>
  requires std::is_same_v<Real, double> || std::is_same_v<Real, RealV>
Real dislocation_velocity_ratio(const Real& zeta) {
  using std::cbrt, std::copysign, std::fabs, std::min, std::sqrt;
  using simd::cbrt, simd::copysign, simd::fabs, simd::min, simd::sqrt;
  const Real z = fabs(zeta);
  const Mask<Real> zero = z == 0;
  Mask<Real> active = !zero;
  if (!any(active)) return Real(0);  // below the threshold in every lane: the common, elastic case
  const Real zs = select(zero, Real(1), z);  // zero drive: no velocity, and no 0/0 on the way
  // Start above the root: t = z for z < 1, and (z + 2) / 3 >= z^(1/3) (AM-GM) for z >= 1, which costs
  // two more Newton steps than z^(1/3) near z ~ 1-10, where the shots' drives lie, but no cbrt call,
  // which libm evaluates one lane at a time (bench/results/design_measurements.md)
  Real t = select(zs >= 1, (zs + 2) / 3, zs);
  if (any(zs > 1e6)) t = select(zs > 1e6, cbrt(zs), t);  // far out, (z + 2) / 3 would need > 30 steps
  for (int it = 0; it < 60 && any(active); ++it) {
    const Real dt = (t * t * t + t - zs) / (3 * t * t + 1);
    t = select(active, t - dt, t);
    active = active && !(dt <= 1e-16 * t);
  }
  const Real u = min(t * sqrt(t / zs), Real(1.0 - 1e-16));
  return select(zero, Real(0), copysign(u, zeta));
}

inline double dislocation_velocity_ratio(double zeta) { return dislocation_velocity_ratio<double>(zeta); }

}  // namespace annsph::material
