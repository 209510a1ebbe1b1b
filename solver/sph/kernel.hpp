#pragma once
// Cubic spline kernel and its gradient factor (MODEL.md 28, 31): grad_a W_ab = x_ab f(q, h).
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

// f(q, h) of eq. (31); zero at q = 0 is not needed (a particle is not its own neighbour).
inline double kernel_f(double r, double h) {
  const double q = r / h;
  const double s = 3.0 / (4.0 * kPi * h * h * h * h * h);
  if (q <= 1) return s * (3 * q - 4);
  if (q <= 2) return -s * (2 - q) * (2 - q) / q;
  return 0.0;
}

}  // namespace annsph::sph
