#pragma once
// Cubic spline kernel and its gradient factor (model.md eqs. (28), (31)): grad_a W_ab = x_ab f(q, h).
#include <cmath>

namespace annsph::sph {

inline constexpr double kPi = 3.14159265358979323846;

inline double kernel_W(double r, double h) {
  const double q = r / h;
  const double s = 1.0 / (4.0 * kPi * h * h * h);
  if (q <= 1) return s * ((2 - q) * (2 - q) * (2 - q) - 4 * (1 - q) * (1 - q) * (1 - q));
  if (q <= 2) return s * (2 - q) * (2 - q) * (2 - q);
  return 0.0;
}

// f(q, h) of model.md eq. (31) = kernel_f_prefactor(h) * kernel_f_shape(q); q = 0 is not needed (a particle
// is not its own neighbour). The shape is branch-free so that the pair sums vectorise.
inline double kernel_f_prefactor(double h) { return 3.0 / (4.0 * kPi * h * h * h * h * h); }
inline double kernel_f_shape(double q) {
  const double w = 2 - q;
  return q <= 1 ? 3 * q - 4 : (q < 2 ? -w * w / q : 0.0);
}
inline double kernel_f(double r, double h) { return kernel_f_prefactor(h) * kernel_f_shape(r / h); }

}  // namespace annsph::sph
