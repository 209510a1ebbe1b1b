#pragma once
// Quasi-stationary dislocation velocity (MODEL.md 14-15): the root of the drag balance
// B V / (1 - V^2/c_t^2)^(3/2) = F_eff, written as |zeta| = u / (1 - u^2)^(3/2), u = |V|/c_t.
// With t the real root of t^3 + t = |zeta|, u = t^(3/2) / sqrt(|zeta|). The article's closed
// form for t cancels catastrophically for small zeta, so t comes from Newton's method started
// above the root (monotone convergence, as f is convex and increasing for t > 0).
#include <cmath>

namespace annsph::material {

// Returns V / c_t for the dimensionless drive zeta = F_eff / (c_t B); |result| < 1.
inline double dislocation_velocity_ratio(double zeta) {
  const double z = std::fabs(zeta);
  if (z == 0) return 0.0;
  double t = z < 1 ? z : std::cbrt(z);
  for (int it = 0; it < 60; ++it) {
    const double dt = (t * t * t + t - z) / (3 * t * t + 1);
    t -= dt;
    if (dt <= 1e-16 * t) break;
  }
  const double u = t * std::sqrt(t / z);
  return std::copysign(std::min(u, 1.0 - 1e-16), zeta);
}

}  // namespace annsph::material
