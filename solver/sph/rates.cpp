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
// fused and the split calls share one copy of the pair arithmetic. The inner loop is written
// without branches (pairs beyond 2h get f = 0) and with scalar accumulators so that it
// vectorises (gathers over the neighbour records); the summation order per particle is fixed by
// its neighbour list, so the result does not depend on the thread count.
template <bool Force, bool Kin>
void pair_pass(const Particles& p, const NeighbourList& nl, bool correct_gradient, Rates& out) {
  const double m = p.mass, h = p.h, h2 = h * h, rmax2 = 4 * h2, inv_h = 1 / h;
  const double fs = 3.0 / (4.0 * kPi * h2 * h2 * h) * p.kernel_scale;  // (31) prefactor
  const PairData* pd = out.pair_data.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < p.n; ++i) {
    const PairData& a_ = pd[i];
    const double xi = a_.x, yi = a_.y, zi = a_.z, vxi = a_.vx, vyi = a_.vy, vzi = a_.vz;
    const double ri = a_.rho, Pi = a_.P, ci = a_.c, inv_ri = a_.inv_rho;
    const double s0 = a_.s[0], s1 = a_.s[1], s2 = a_.s[2], s3 = a_.s[3], s4 = a_.s[4], s5 = a_.s[5];
    double drho = 0, dE = 0, ax = 0, ay = 0, az = 0;
    double L0 = 0, L1 = 0, L2 = 0, L3 = 0, L4 = 0, L5 = 0, L6 = 0, L7 = 0, L8 = 0;
    double G0 = 0, G1 = 0, G2 = 0, G4 = 0, G5 = 0, G8 = 0;  // G is symmetric
    const std::uint32_t kb = nl.begin(i), ke = nl.end(i);
    const std::uint32_t* idx = nl.data();
    for (std::uint32_t k = kb; k < ke; ++k) {
      const PairData& b_ = pd[idx[k]];
      const double dx = xi - b_.x, dy = yi - b_.y, dz = zi - b_.z;
      const double r2 = dx * dx + dy * dy + dz * dz;
      const double q = std::sqrt(r2) * inv_h;
      const double w2 = 2 - q;
      // (31), branch-free: zero beyond 2h
      const double f = r2 >= rmax2 ? 0.0 : (q <= 1 ? fs * (3 * q - 4) : -fs * w2 * w2 / q);
      const double dvx = vxi - b_.vx, dvy = vyi - b_.vy, dvz = vzi - b_.vz;
      const double vx = dvx * dx + dvy * dy + dvz * dz;
      const double rj = b_.rho;
      // (34), (35): approaching pairs only
      const double theta = vx < 0 ? -h * vx / (r2 + 0.01 * h2) : 0.0;
      const double Theta = theta * (ci + b_.c + 4 * theta) / (ri + rj);
      const double inv = inv_ri * b_.inv_rho;
      const double mf = m * f;
      if constexpr (Force) {
        const double iso = -(Pi + b_.P) * inv - Theta;  // -P I part of (sigma_a + sigma_b)/(rho rho) - Theta I
        // deviator part of (sigma_a + sigma_b) x_ab / (rho_a rho_b)
        const double sxx = (s0 + b_.s[0]) * inv, syy = (s1 + b_.s[1]) * inv, szz = (s2 + b_.s[2]) * inv;
        const double sxy = (s3 + b_.s[3]) * inv, sxz = (s4 + b_.s[4]) * inv, syz = (s5 + b_.s[5]) * inv;
        ax += mf * (iso * dx + sxx * dx + sxy * dy + sxz * dz);  // (33)
        ay += mf * (iso * dy + sxy * dx + syy * dy + syz * dz);
        az += mf * (iso * dz + sxz * dx + syz * dy + szz * dz);
      }
      if constexpr (Kin) {
        drho += m * vx * f;                                  // (32)
        dE += 0.5 * mf * ((Pi + b_.P) * inv + Theta) * vx;   // (36), reversible + viscous part
        // (37): L_kl += (m_b / rho_b) x_ab,k (v_b - v_a)_l f
        const double wj = m * b_.inv_rho * f;
        const double wx = wj * dx, wy = wj * dy, wz = wj * dz;
        L0 -= wx * dvx, L1 -= wx * dvy, L2 -= wx * dvz;
        L3 -= wy * dvx, L4 -= wy * dvy, L5 -= wy * dvz;
        L6 -= wz * dvx, L7 -= wz * dvy, L8 -= wz * dvz;
        G0 += wx * dx, G1 += wx * dy, G2 += wx * dz, G4 += wy * dy, G5 += wy * dz, G8 += wz * dz;
      }
    }
    if constexpr (Force) {
      out.dv[0][i] = ax, out.dv[1][i] = ay, out.dv[2][i] = az;
    }
    if constexpr (Kin) {
      double L[9] = {L0, L1, L2, L3, L4, L5, L6, L7, L8};
      const double Gm[9] = {G0, G1, G2, G1, G4, G5, G2, G5, G8};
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
