#include "rates.hpp"

#include <cmath>
#include <vector>

#include "kernel.hpp"

namespace annsph::sph {
namespace {

// Packs what a neighbour contributes into one record per particle; positions at x + shift v.
// row-major component k of T in a record of NT values
template <int NT>
constexpr int slot(int k) {
  constexpr int sym[9] = {0, 1, 2, 1, 3, 4, 2, 4, 5};
  return NT == 9 ? k : sym[k];
}

template <int NT>
void pack(const Particles& p, const Tensor* A, bool deviatoric, double shift, std::vector<PairRecord<NT>>& pd) {
  pd.resize(p.n);
  const std::size_t own = p.last - p.first, nh = p.halo.size();
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < own + nh; ++k) {  // the particles this rank owns, then its halo
    const std::size_t i = k < own ? p.first + k : p.halo[k - own];
    PairRecord<NT>& d = pd[i];
    d.x = p.x[0][i] + shift * p.v[0][i], d.y = p.x[1][i] + shift * p.v[1][i], d.z = p.x[2][i] + shift * p.v[2][i];
    d.vx = p.v[0][i], d.vy = p.v[1][i], d.vz = p.v[2][i];
    d.rho = p.rho[i], d.P = p.P[i], d.c = p.c[i], d.inv_rho = 1.0 / p.rho[i];
    double sig[9];
    for (int k = 0; k < 9; ++k) sig[k] = (deviatoric ? p.S[k][i] : 0.0) - (k % 4 == 0 ? p.P[i] : 0.0);
    if constexpr (NT == 6) {
      for (int k = 0; k < 9; ++k) d.T[slot<6>(k)] = sig[k];
    } else {
    const Tensor& a = *A;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        d.T[3 * r + c] = sig[3 * r] * a[c][i] + sig[3 * r + 1] * a[3 + c][i] + sig[3 * r + 2] * a[6 + c][i];
    }
  }
}

// A = -G^{-1}; false (and A untouched) when G is near singular: a particle with too few
// neighbours keeps the raw sums.
bool inverse_moment(const double Gm[9], double A[9]) {
  const double det = Gm[0] * (Gm[4] * Gm[8] - Gm[5] * Gm[7]) - Gm[1] * (Gm[3] * Gm[8] - Gm[5] * Gm[6]) +
                     Gm[2] * (Gm[3] * Gm[7] - Gm[4] * Gm[6]);
  if (std::fabs(det) <= 1e-6) return false;  // G ~ -I inside
  const double s = -1 / det;
  A[0] = s * (Gm[4] * Gm[8] - Gm[5] * Gm[7]), A[1] = s * (Gm[2] * Gm[7] - Gm[1] * Gm[8]);
  A[2] = s * (Gm[1] * Gm[5] - Gm[2] * Gm[4]), A[3] = s * (Gm[5] * Gm[6] - Gm[3] * Gm[8]);
  A[4] = s * (Gm[0] * Gm[8] - Gm[2] * Gm[6]), A[5] = s * (Gm[2] * Gm[3] - Gm[0] * Gm[5]);
  A[6] = s * (Gm[3] * Gm[7] - Gm[4] * Gm[6]), A[7] = s * (Gm[1] * Gm[6] - Gm[0] * Gm[7]);
  A[8] = s * (Gm[0] * Gm[4] - Gm[1] * Gm[3]);
  return true;
}

// One pass over every particle's neighbours; Force and Kin select which sums it forms, so the
// fused and the split calls share one copy of the pair arithmetic. The inner loop is written
// without branches (pairs beyond 2h get f = 0) and with scalar accumulators so that it
// vectorises (gathers over the neighbour records); the summation order per particle is fixed by
// its neighbour list, so the result does not depend on the thread count.
template <bool Force, bool Kin, int NT>
void pair_pass(const Particles& p, const NeighbourList& nl, Correction correction, const std::vector<PairRecord<NT>>& records,
               Rates& out) {
  const double m = p.mass, h = p.h, h2 = h * h, rmax2 = 4 * h2, inv_h = 1 / h;
  const double fs = kernel_f_prefactor(h) * p.kernel_scale;
  const PairRecord<NT>* pd = records.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = p.first; i < p.last; ++i) {
    const PairRecord<NT>& a_ = pd[i];
    const double xi = a_.x, yi = a_.y, zi = a_.z, vxi = a_.vx, vyi = a_.vy, vzi = a_.vz;
    const double ri = a_.rho, Pi = a_.P, ci = a_.c, inv_ri = a_.inv_rho;
    const double T0 = a_.T[slot<NT>(0)], T1 = a_.T[slot<NT>(1)], T2 = a_.T[slot<NT>(2)], T3 = a_.T[slot<NT>(3)],
                 T4 = a_.T[slot<NT>(4)], T5 = a_.T[slot<NT>(5)], T6 = a_.T[slot<NT>(6)], T7 = a_.T[slot<NT>(7)],
                 T8 = a_.T[slot<NT>(8)];
    double drho = 0, dE = 0, dEv = 0, ax = 0, ay = 0, az = 0;
    double L0 = 0, L1 = 0, L2 = 0, L3 = 0, L4 = 0, L5 = 0, L6 = 0, L7 = 0, L8 = 0;
    double G0 = 0, G1 = 0, G2 = 0, G4 = 0, G5 = 0, G8 = 0;  // G is symmetric
    const std::uint32_t kb = nl.begin(i), ke = nl.end(i);
    const std::uint32_t* idx = nl.data();
    for (std::uint32_t k = kb; k < ke; ++k) {
      const PairRecord<NT>& b_ = pd[idx[k]];
      const double dx = xi - b_.x, dy = yi - b_.y, dz = zi - b_.z;
      const double r2 = dx * dx + dy * dy + dz * dz;
      const double f = r2 >= rmax2 ? 0.0 : fs * kernel_f_shape(std::sqrt(r2) * inv_h);  // (31)
      const double dvx = vxi - b_.vx, dvy = vyi - b_.vy, dvz = vzi - b_.vz;
      const double vx = dvx * dx + dvy * dy + dvz * dz;
      const double rj = b_.rho;
      // (34), (35): approaching pairs only
      const double theta = vx < 0 ? -h * vx / (r2 + 0.01 * h2) : 0.0;
      const double Theta = theta * (ci + b_.c + 4 * theta) / (ri + rj);
      const double inv = inv_ri * b_.inv_rho;
      const double mf = m * f;
      if constexpr (Force) {
        // (33) with the correction: (T_a + T_b) x_ab / (rho_a rho_b) - Theta x_ab, T = sigma A
        const double* Tb = b_.T;
        const double t0 = (T0 + Tb[slot<NT>(0)]) * inv - Theta, t1 = (T1 + Tb[slot<NT>(1)]) * inv,
                     t2 = (T2 + Tb[slot<NT>(2)]) * inv;
        const double t3 = (T3 + Tb[slot<NT>(3)]) * inv, t4 = (T4 + Tb[slot<NT>(4)]) * inv - Theta,
                     t5 = (T5 + Tb[slot<NT>(5)]) * inv;
        const double t6 = (T6 + Tb[slot<NT>(6)]) * inv, t7 = (T7 + Tb[slot<NT>(7)]) * inv,
                     t8 = (T8 + Tb[slot<NT>(8)]) * inv - Theta;
        ax += mf * (t0 * dx + t1 * dy + t2 * dz);
        ay += mf * (t3 * dx + t4 * dy + t5 * dz);
        az += mf * (t6 * dx + t7 * dy + t8 * dz);
      }
      if constexpr (Kin) {
        drho += m * vx * f;                        // (32)
        dE += 0.5 * mf * (Pi + b_.P) * inv * vx;   // (36), reversible part
        dEv += 0.5 * mf * Theta * vx;              // (36), viscous heating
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
      double A[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
      if (correction != Correction::none && inverse_moment(Gm, A)) {
        double Lc[9];
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) Lc[3 * r + c] = A[3 * r] * L[c] + A[3 * r + 1] * L[3 + c] + A[3 * r + 2] * L[6 + c];
        for (int k = 0; k < 9; ++k) L[k] = Lc[k];
        if (correction == Correction::consistent) {  // rates that match the corrected force (header)
          const double divv = L[0] + L[4] + L[8];
          drho = -ri * divv;
          dE = -Pi / ri * divv;
        }
      }
      out.drho[i] = drho;
      out.dE[i] = dE + dEv;
      for (int k = 0; k < 9; ++k) out.L[k][i] = L[k], out.A[k][i] = A[k];
    }
  }
}


// The forces (and, with Kin, the kinematic sums in the same pass), on the record the correction needs.
template <bool Kin>
void force_pass(const Particles& p, const NeighbourList& nl, bool deviatoric, Correction correction, Rates& out) {
  if (correction == Correction::consistent) {
    pack(p, &out.A, deviatoric, 0.0, out.pair_data_full);
    pair_pass<true, Kin>(p, nl, correction, out.pair_data_full, out);
  } else {
    pack(p, nullptr, deviatoric, 0.0, out.pair_data);
    pair_pass<true, Kin>(p, nl, correction, out.pair_data, out);
  }
}

}  // namespace

void compute_rates(const Particles& p, const NeighbourList& nl, bool deviatoric, Correction correction, Rates& out) {
  force_pass<true>(p, nl, deviatoric, correction, out);
}

void compute_forces(const Particles& p, const NeighbourList& nl, bool deviatoric, Correction correction, Rates& out) {
  force_pass<false>(p, nl, deviatoric, correction, out);
}

void compute_kinematics(const Particles& p, const NeighbourList& nl, Correction correction, double shift,
                        Rates& out) {
  pack(p, nullptr, false, shift, out.pair_data);
  pair_pass<false, true>(p, nl, correction, out.pair_data, out);
}

}  // namespace annsph::sph
