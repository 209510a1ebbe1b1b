#pragma once
// 3x3 tensor helpers on plain arrays (row-major), for the per-particle kernels.
#include <cmath>

namespace annsph::material {

using T9 = double[9];

inline double trace(const double* a) { return a[0] + a[4] + a[8]; }
// Real: double, or RealV for kLanes particles at once (solver/simd/simd.hpp)
template <class Real>
inline Real ddot(const Real* a, const Real* b) {
  Real s = a[0] * b[0];
  for (int k = 1; k < 9; ++k) s += a[k] * b[k];
  return s;
}
template <class Real>
inline void matmul(const Real* a, const Real* b, Real* c) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
}
inline double determinant(const double* a) {
  return a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) + a[2] * (a[3] * a[7] - a[4] * a[6]);
}
// a^-1 by cofactors times `scale` (-1 gives -a^-1 in the same roundings); false, and inv untouched, where |det a| <= tiny
inline bool inverse(const double* a, double* inv, double tiny, double scale = 1) {
  const double det = determinant(a);
  if (!(std::fabs(det) > tiny)) return false;
  const double s = scale / det;
  inv[0] = s * (a[4] * a[8] - a[5] * a[7]), inv[1] = s * (a[2] * a[7] - a[1] * a[8]);
  inv[2] = s * (a[1] * a[5] - a[2] * a[4]), inv[3] = s * (a[5] * a[6] - a[3] * a[8]);
  inv[4] = s * (a[0] * a[8] - a[2] * a[6]), inv[5] = s * (a[2] * a[3] - a[0] * a[5]);
  inv[6] = s * (a[3] * a[7] - a[4] * a[6]), inv[7] = s * (a[1] * a[6] - a[0] * a[7]);
  inv[8] = s * (a[0] * a[4] - a[1] * a[3]);
  return true;
}
// von Mises equivalent stress of a deviator (model.md eq. (39))
inline double von_mises(const double* S) { return std::sqrt(1.5 * ddot(S, S)); }
// von Mises equivalent plastic strain (model.md eq. (40))
inline double von_mises_strain(const double* w) { return std::sqrt(2.0 / 3.0 * ddot(w, w)); }

// Rate of a co-rotated symmetric tensor: A Rdot + Rdot^T A, with Rdot = (L - L^T)/2 (model.md eqs. (5), (9)).
template <class Real>
inline void corotation_rate(const Real* A, const Real* L, Real* out) {
  Real R[9], RT[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      R[3 * i + j] = 0.5 * (L[3 * i + j] - L[3 * j + i]);
      RT[3 * j + i] = R[3 * i + j];
    }
  Real AR[9], RTA[9];
  matmul(A, R, AR);
  matmul(RT, A, RTA);
  for (int k = 0; k < 9; ++k) out[k] = AR[k] + RTA[k];
}

// u += dt [sym L + u R + R^T u] (5); w co-rotated (9).
template <class Real>
inline void corotate_strains(Real* u, Real* w, const Real* L, double dt) {
  Real ru[9], rw[9];
  corotation_rate(u, L, ru);
  corotation_rate(w, L, rw);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const int k = 3 * a + b;
      u[k] = u[k] + dt * (0.5 * (L[k] + L[3 * b + a]) + ru[k]);
      w[k] = w[k] + dt * rw[k];
    }
}

}  // namespace annsph::material
