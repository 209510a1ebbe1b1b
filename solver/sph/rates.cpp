#include "rates.hpp"

#include <cmath>
#include <vector>

#include "kernel.hpp"

namespace annsph::sph {
namespace {

// Packs what a neighbour contributes into one record per particle; positions at x + shift v.
void pack(const Particles& p, bool deviatoric, double shift, std::vector<PairData>& pd) {
  const std::size_t n = p.n;
  pd.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    PairData& d = pd[i];
    d.x = p.x[0][i] + shift * p.v[0][i], d.y = p.x[1][i] + shift * p.v[1][i], d.z = p.x[2][i] + shift * p.v[2][i];
    d.vx = p.v[0][i], d.vy = p.v[1][i], d.vz = p.v[2][i];
    d.rho = p.rho[i], d.P = p.P[i], d.c = p.c[i], d.inv_rho = 1.0 / p.rho[i];
    if (deviatoric) {
      d.s[0] = p.S[0][i], d.s[1] = p.S[4][i], d.s[2] = p.S[8][i];
      d.s[3] = p.S[1][i], d.s[4] = p.S[2][i], d.s[5] = p.S[5][i];
    } else {
      for (double& v : d.s) v = 0;
    }
  }
}

// L = -G^{-1} L_raw with G = sum_b V_b x_ab (x) x_ab f: exact for linear fields up to the free
// surface, where the raw sum (37) turns a rigid rotation into spurious strain.
void correct(const double Gm[9], double L[9]) {
  const double det = Gm[0] * (Gm[4] * Gm[8] - Gm[5] * Gm[7]) - Gm[1] * (Gm[3] * Gm[8] - Gm[5] * Gm[6]) +
                     Gm[2] * (Gm[3] * Gm[7] - Gm[4] * Gm[6]);
  if (std::fabs(det) <= 1e-6) return;  // G ~ -I inside; a particle with too few neighbours keeps (37)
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

// One pass over every particle's neighbours; Force and Kin select which sums it forms, so the
// fused and the split calls share one copy of the pair arithmetic.
template <bool Force, bool Kin>
void pair_pass(const Particles& p, const NeighbourList& nl, bool correct_gradient, Rates& out) {
  const double m = p.mass, h = p.h, h2 = h * h, rmax2 = 4 * h2;
  const std::vector<PairData>& pd = out.pair_data;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < p.n; ++i) {
    const PairData& a_ = pd[i];
    const double ri = a_.rho, Pi = a_.P, ci = a_.c;
    double drho = 0, dE = 0, a[3] = {0, 0, 0}, L[9] = {0}, Gm[9] = {0};
    for (std::uint32_t k = nl.begin(i); k < nl.end(i); ++k) {
      const PairData& b_ = pd[nl[k]];
      const double dx = a_.x - b_.x, dy = a_.y - b_.y, dz = a_.z - b_.z;
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= rmax2) continue;
      const double f = kernel_f(std::sqrt(r2), h) * p.kernel_scale;
      const double dvx = a_.vx - b_.vx, dvy = a_.vy - b_.vy, dvz = a_.vz - b_.vz;
      const double vx = dvx * dx + dvy * dy + dvz * dz;
      const double rj = b_.rho;
      double Theta = 0;
      if (vx < 0) {  // (35): approaching pairs only
        const double theta = -h * vx / (r2 + 0.01 * h2);
        Theta = theta * (ci + b_.c + 4 * theta) / (ri + rj);  // (34)
      }
      const double inv = a_.inv_rho * b_.inv_rho;
      const double mf = m * f;
      if constexpr (Force) {
        const double iso = -(Pi + b_.P) * inv - Theta;  // -P I part of (sigma_a + sigma_b)/(rho rho) - Theta I
        // deviator part of (sigma_a + sigma_b) x_ab / (rho_a rho_b)
        const double sxx = (a_.s[0] + b_.s[0]) * inv, syy = (a_.s[1] + b_.s[1]) * inv,
                     szz = (a_.s[2] + b_.s[2]) * inv;
        const double sxy = (a_.s[3] + b_.s[3]) * inv, sxz = (a_.s[4] + b_.s[4]) * inv,
                     syz = (a_.s[5] + b_.s[5]) * inv;
        a[0] += mf * (iso * dx + sxx * dx + sxy * dy + sxz * dz);  // (33)
        a[1] += mf * (iso * dy + sxy * dx + syy * dy + syz * dz);
        a[2] += mf * (iso * dz + sxz * dx + syz * dy + szz * dz);
      }
      if constexpr (Kin) {
        drho += m * vx * f;                                     // (32)
        dE += 0.5 * mf * ((Pi + b_.P) * inv + Theta) * vx;      // (36), reversible + viscous part
        // (37): L_kl += (m_b / rho_b) x_ab,k (v_b - v_a)_l f
        const double wj = m * b_.inv_rho * f;
        const double d[3] = {dx, dy, dz}, dv[3] = {-dvx, -dvy, -dvz};
        for (int r_ = 0; r_ < 3; ++r_)
          for (int c_ = 0; c_ < 3; ++c_) L[3 * r_ + c_] += wj * d[r_] * dv[c_], Gm[3 * r_ + c_] += wj * d[r_] * d[c_];
      }
    }
    if constexpr (Force) {
      for (int d = 0; d < 3; ++d) out.dv[d][i] = a[d];
    }
    if constexpr (Kin) {
      if (correct_gradient) correct(Gm, L);
      out.drho[i] = drho;
      out.dE[i] = dE;
      for (int k = 0; k < 9; ++k) out.L[k][i] = L[k];
    }
  }
}

}  // namespace

void compute_rates(const Particles& p, const NeighbourList& nl, bool deviatoric, bool correct_gradient, Rates& out) {
  pack(p, deviatoric, 0.0, out.pair_data);
  pair_pass<true, true>(p, nl, correct_gradient, out);
}

void compute_forces(const Particles& p, const NeighbourList& nl, bool deviatoric, Rates& out) {
  pack(p, deviatoric, 0.0, out.pair_data);
  pair_pass<true, false>(p, nl, false, out);
}

void compute_kinematics(const Particles& p, const NeighbourList& nl, bool correct_gradient, double shift,
                        Rates& out) {
  pack(p, false, shift, out.pair_data);
  pair_pass<false, true>(p, nl, correct_gradient, out);
}

}  // namespace annsph::sph
