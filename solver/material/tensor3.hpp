#pragma once
// 3x3 tensor helpers on plain arrays (row-major), for the per-particle kernels.
#include <cmath>

namespace annsph::material {

using T9 = double[9];

inline double trace(const double* a) { return a[0] + a[4] + a[8]; }
inline double ddot(const double* a, const double* b) {
  double s = 0;
  for (int k = 0; k < 9; ++k) s += a[k] * b[k];
  return s;
}
inline void matmul(const double* a, const double* b, double* c) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
}
// von Mises equivalent stress of a deviator (MODEL.md / article eq. 39)
inline double von_mises(const double* S) { return std::sqrt(1.5 * ddot(S, S)); }
// von Mises equivalent plastic strain (article eq. 40)
inline double von_mises_strain(const double* w) { return std::sqrt(2.0 / 3.0 * ddot(w, w)); }

// Rate of a co-rotated symmetric tensor: A Rdot + Rdot^T A, with Rdot = (L - L^T)/2 (MODEL.md 5, 9).
inline void corotation_rate(const double* A, const double* L, double* out) {
  double R[9], RT[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      R[3 * i + j] = 0.5 * (L[3 * i + j] - L[3 * j + i]);
      RT[3 * j + i] = R[3 * i + j];
    }
  double AR[9], RTA[9];
  matmul(A, R, AR);
  matmul(RT, A, RTA);
  for (int k = 0; k < 9; ++k) out[k] = AR[k] + RTA[k];
}

}  // namespace annsph::material
