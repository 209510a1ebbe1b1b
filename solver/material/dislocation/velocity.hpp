#pragma once
// Quasi-stationary dislocation velocity (model.md eqs. (14)-(16)): the root of the drag balance
// B V / (1 - V^2/c_t^2)^(3/2) = F_eff, written as |zeta| = u / (1 - u^2)^(3/2), u = |V|/c_t.
// With t the real root of t^3 + t = |zeta|, u = t^(3/2) / sqrt(|zeta|). The article's closed
// form for t cancels catastrophically for small zeta, so t comes from Halley's iteration started
// above the root: cubic, so about half Newton's steps where the shots' drives lie (and the vector's
// slowest lane sets its count), and it can stop as soon as a correction is below 1e-6 of t.
#include <cmath>
#include <type_traits>

#include "simd/simd.hpp"

namespace annsph::material {

// the kernels' number types and branch helpers (solver/simd/simd.hpp)
using simd::any, simd::kLanes, simd::load, simd::Mask, simd::RealV, simd::select, simd::store;

// V / c_t for N dimensionless drives zeta = F_eff / (c_t B) side by side (the slip systems of a
// point); |result| < 1, NaN for a NaN drive. Each root is a chain of dependent steps around a
// division, so one at a time waits on the divider's latency; N at once fill its pipeline. Every
// element takes the same steps as it would alone: with Real = RealV (what the solver runs) it gets the
// same bits; with Real = double the compiler may fuse a multiply-add differently (an ulp, rarely).
// Real: double or RealV (solver/simd/simd.hpp).
template <int N, class Real>
  requires std::is_same_v<Real, double> || std::is_same_v<Real, RealV>
void dislocation_velocity_ratios(const Real* zeta, Real* out) {
  using std::cbrt, std::copysign, std::fabs, std::sqrt;
  using simd::cbrt, simd::copysign, simd::fabs, simd::sqrt;
  Real zs[N], t[N];
  Mask<Real> zero[N], active[N];
  bool left = false;
  for (int d = 0; d < N; ++d) {
    const Real z = fabs(zeta[d]);
    zero[d] = z == 0;
    active[d] = !zero[d];
    left = left || any(active[d]);
    zs[d] = select(zero[d], Real(1), z);  // zero drive: no velocity, and no 0/0 on the way
    // beyond 1e30 the velocity is c_t to the last bit (from 1e24 on), and f f' below would overflow near 1e193
    zs[d] = select(zs[d] > 1e30, Real(1e30), zs[d]);
  }
  if (!left) {  // below the threshold everywhere: the common, elastic case
    for (int d = 0; d < N; ++d) out[d] = Real(0);
    return;
  }
  for (int d = 0; d < N; ++d) {
    // Start above the root: t = z for z < 1, and (z + 2) / 3 >= z^(1/3) (AM-GM) for z >= 1, which costs
    // half a step more than z^(1/3) near z ~ 1-10, where the shots' drives lie, but no cbrt call,
    // which libm evaluates one lane at a time (bench/results/design_measurements.md)
    t[d] = select(zs[d] >= 1, (zs[d] + 2) / 3, zs[d]);
    if (any(zs[d] > 1e6)) t[d] = select(zs[d] > 1e6, cbrt(zs[d]), t[d]);  // far out, (z + 2) / 3 needs ~15 steps
  }
  for (int it = 0; it < 60 && left; ++it) {
    left = false;
    for (int d = 0; d < N; ++d) {
      const Real f = t[d] * t[d] * t[d] + t[d] - zs[d], df = 3 * t[d] * t[d] + 1;
      const Real dt = f * df / (df * df - 3 * t[d] * f);  // Halley; the denominator is > 0 for t > 0
      t[d] = select(active[d], t[d] - dt, t[d]);
      active[d] = active[d] && !(fabs(dt) <= 1e-6 * t[d]);  // cubic convergence: the next step would be below 1e-17 t
      left = left || any(active[d]);
    }
  }
  for (int d = 0; d < N; ++d) {
    // capped just below 1; select, not min: simd's min would turn a NaN into the cap where std::min keeps it
    const Real r = t[d] * sqrt(t[d] / zs[d]);
    const Real u = select(r > 1.0 - 1e-16, Real(1.0 - 1e-16), r);
    out[d] = select(zero[d], Real(0), copysign(u, zeta[d]));
  }
}

// one drive (the tests and the scalar tools)
inline double dislocation_velocity_ratio(double zeta) {
  double u;
  dislocation_velocity_ratios<1>(&zeta, &u);
  return u;
}

}  // namespace annsph::material
