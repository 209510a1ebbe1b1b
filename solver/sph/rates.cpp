#include "rates.hpp"

#include <cmath>

#include "kernel.hpp"

namespace annsph::sph {

void compute_rates(const Particles& p, const NeighbourList& nl, bool deviatoric, bool correct_gradient, Rates& out) {
  const double m = p.mass, h = p.h, h2 = h * h, rmax2 = 4 * h2;
  const std::size_t n = p.n;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = p.x[0][i], yi = p.x[1][i], zi = p.x[2][i];
    const double vxi = p.v[0][i], vyi = p.v[1][i], vzi = p.v[2][i];
    const double ri = p.rho[i], Pi = p.P[i], ci = p.c[i];
    double Si[9] = {0};
    if (deviatoric)
      for (int k = 0; k < 9; ++k) Si[k] = p.S[k][i];
    double drho = 0, dE = 0, a[3] = {0, 0, 0}, L[9] = {0}, Gm[9] = {0};
    for (std::uint32_t k = nl.begin(i); k < nl.end(i); ++k) {
      const std::uint32_t j = nl[k];
      const double dx = xi - p.x[0][j], dy = yi - p.x[1][j], dz = zi - p.x[2][j];
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= rmax2) continue;
      const double r = std::sqrt(r2);
      const double f = kernel_f(r, h) * p.kernel_scale;
      const double dvx = vxi - p.v[0][j], dvy = vyi - p.v[1][j], dvz = vzi - p.v[2][j];
      const double vx = dvx * dx + dvy * dy + dvz * dz;
      const double rj = p.rho[j];
      drho += m * vx * f;  // (32)
      double Theta = 0;
      if (vx < 0) {  // (35): approaching pairs only
        const double theta = -h * vx / (r2 + 0.01 * h2);
        Theta = theta * (ci + p.c[j] + 4 * theta) / (ri + rj);  // (34)
      }
      const double inv = 1.0 / (ri * rj);
      const double iso = -(Pi + p.P[j]) * inv - Theta;  // -P I part of (sigma_a + sigma_b)/(rho rho) - Theta I
      double s[3] = {iso * dx, iso * dy, iso * dz};
      if (deviatoric) {
        const double d[3] = {dx, dy, dz};
        for (int r_ = 0; r_ < 3; ++r_)
          for (int c_ = 0; c_ < 3; ++c_) s[r_] += (Si[3 * r_ + c_] + p.S[3 * r_ + c_][j]) * inv * d[c_];
      }
      a[0] += m * s[0] * f, a[1] += m * s[1] * f, a[2] += m * s[2] * f;  // (33)
      dE += 0.5 * m * ((Pi + p.P[j]) * inv + Theta) * vx * f;          // (36), reversible + viscous part
      // (37): L_kl += (m_b / rho_b) x_ab,k (v_b - v_a)_l f
      const double wj = m / rj * f;
      const double d[3] = {dx, dy, dz}, dv[3] = {-dvx, -dvy, -dvz};
      for (int r_ = 0; r_ < 3; ++r_)
        for (int c_ = 0; c_ < 3; ++c_) L[3 * r_ + c_] += wj * d[r_] * dv[c_], Gm[3 * r_ + c_] += wj * d[r_] * d[c_];
    }
    if (correct_gradient) {
      // L = -G^{-1} L_raw with G = sum_b V_b x_ab (x) x_ab f: exact for linear fields up to the
      // free surface, where the raw sum (37) turns a rigid rotation into spurious strain
      const double det = Gm[0] * (Gm[4] * Gm[8] - Gm[5] * Gm[7]) - Gm[1] * (Gm[3] * Gm[8] - Gm[5] * Gm[6]) +
                         Gm[2] * (Gm[3] * Gm[7] - Gm[4] * Gm[6]);
      if (std::fabs(det) > 1e-6) {  // G ~ -I inside; a particle with too few neighbours keeps (37)
        const double inv[9] = {(Gm[4] * Gm[8] - Gm[5] * Gm[7]) / det, (Gm[2] * Gm[7] - Gm[1] * Gm[8]) / det,
                               (Gm[1] * Gm[5] - Gm[2] * Gm[4]) / det, (Gm[5] * Gm[6] - Gm[3] * Gm[8]) / det,
                               (Gm[0] * Gm[8] - Gm[2] * Gm[6]) / det, (Gm[2] * Gm[3] - Gm[0] * Gm[5]) / det,
                               (Gm[3] * Gm[7] - Gm[4] * Gm[6]) / det, (Gm[1] * Gm[6] - Gm[0] * Gm[7]) / det,
                               (Gm[0] * Gm[4] - Gm[1] * Gm[3]) / det};
        double Lc[9];
        for (int r_ = 0; r_ < 3; ++r_)
          for (int c_ = 0; c_ < 3; ++c_)
            Lc[3 * r_ + c_] = -(inv[3 * r_] * L[c_] + inv[3 * r_ + 1] * L[3 + c_] + inv[3 * r_ + 2] * L[6 + c_]);
        for (int k = 0; k < 9; ++k) L[k] = Lc[k];
      }
    }
    out.drho[i] = drho;
    out.dE[i] = dE;
    for (int d = 0; d < 3; ++d) out.dv[d][i] = a[d];
    for (int k = 0; k < 9; ++k) out.L[k][i] = L[k];
  }
}

}  // namespace annsph::sph
