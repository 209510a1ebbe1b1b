#include "rates.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "kernel.hpp"
#include "pair_lanes.hpp"
#include "simd/simd.hpp"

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
void pack(const Particles& p, const Tensor* A, bool deviatoric, double shift, PairFields<NT>& pd) {
  using F = PairFields<NT>;
  pd.resize(p.n);
  double* const xs = pd[F::x];
  double* const ys = pd[F::y];
  double* const zs = pd[F::z];
  double* const vxs = pd[F::vx];
  double* const vys = pd[F::vy];
  double* const vzs = pd[F::vz];
  double* const rhos = pd[F::rho];
  double* const Ps = pd[F::P];
  double* const cs = pd[F::c];
  double* const irs = pd[F::inv_rho];
  double* const Ts = pd[F::T0];
  const std::size_t stride = pd.stride;
  const std::size_t own = p.last - p.first, nh = p.halo.size();
  const double* const bulk_q = p.q.empty() ? nullptr : p.q.data();  // (34b): the sums see P + q
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < own + nh; ++k) {  // the particles this rank owns, then its halo
    const std::size_t i = k < own ? p.first + k : p.halo[k - own];
    xs[i] = p.x[0][i] + shift * p.v[0][i], ys[i] = p.x[1][i] + shift * p.v[1][i], zs[i] = p.x[2][i] + shift * p.v[2][i];
    vxs[i] = p.v[0][i], vys[i] = p.v[1][i], vzs[i] = p.v[2][i];
    const double P = bulk_q ? p.P[i] + bulk_q[i] : p.P[i];
    rhos[i] = p.rho[i], Ps[i] = P, cs[i] = p.c[i], irs[i] = 1.0 / p.rho[i];
    double sig[9];
    for (int q = 0; q < 9; ++q) sig[q] = (deviatoric ? p.S[q][i] : 0.0) - (q % 4 == 0 ? P : 0.0);
    if constexpr (NT == 6) {
      for (int q = 0; q < 9; ++q) Ts[slot<6>(q) * stride + i] = sig[q];
    } else {
      const Tensor& a = *A;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          Ts[(3 * r + c) * stride + i] = sig[3 * r] * a[c][i] + sig[3 * r + 1] * a[3 + c][i] + sig[3 * r + 2] * a[6 + c][i];
    }
  }
}

// The strain rates (34c) reconstructs with, of the owned particles and the halo, into the padded pack.
void pack_strain_rate(const Particles& p, StrainRatePack& sp) {
  for (const Field& d : p.strain_rate)
    if (d.size() != p.n) throw std::logic_error("pair sums: the reconstructed viscosity needs p.strain_rate");
  sp.resize(p.n);
  const std::size_t own = p.last - p.first, nh = p.halo.size();
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < own + nh; ++k) {
    const std::size_t i = k < own ? p.first + k : p.halo[k - own];
    for (int c = 0; c < 6; ++c) sp[c][i] = p.strain_rate[c][i];
  }
}

// x . D x, D symmetric (xx xy xz yy yz zz): the slope of the velocity along x, times |x|^2
template <class V, class S>
inline V slope(const S& xx, const S& xy, const S& xz, const S& yy, const S& yz, const S& zz, const V& dx,
               const V& dy, const V& dz) {
  return xx * dx * dx + yy * dy * dy + zz * dz * dz + 2 * (xy * dx * dy + xz * dx * dz + yz * dy * dz);
}

// (34c): x_ab . v_ab at the pair's midpoint. The harmonic mean of the two sides' slopes (zero where their signs
// differ) is removed, and the result is kept between x_ab . v_ab and 0: the reconstruction only takes viscosity away.
template <class V>
inline V midpoint_approach(const V& vx, const V& sa, const V& sb) {
  const V prod = sa * sb;
  const auto agree = prod > 0;
  const V mean = simd::select(agree, 2 * prod / simd::select(agree, sa + sb, V(1)), V(0));
  const V rec = vx - mean;
  const V kept = simd::select(rec > vx, rec, vx);
  return simd::select(kept > 0, V(0), kept);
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

// One pass over every block of owned particles and its windows; Force and Kin select which sums it forms, so the
// fused and the split calls share one copy of the pair arithmetic. A vector holds a block of consecutive particles
// and a window their partners at one offset (neighbour_list.hpp, sph/pair_lanes.hpp): the lanes a window does not
// list get f = 0, and every contribution carries f. Each lane accumulates its own particle's sums, pair by pair in
// ascending partner index, so the result does not depend on the thread or rank count, nor on the block a particle
// falls in. Moment adds the sums of G that a gradient correction needs (6 accumulators the default does without);
// the mass multiplies the sums of (32) and (37) once, after the loop.
// flatten: without it GCC 12 leaves fixed_size's per-element operations (the levels whose vectors hold fewer than
// simd::kLanes doubles) as calls in a loop body this long, which costs those levels a factor of 10.
template <bool Force, bool Kin, bool Moment, bool CustomAV, bool Mirror, bool Rec, int NT>
[[gnu::flatten]] void pair_pass(const Particles& p, const NeighbourList& nl, Correction correction, const PairFields<NT>& pd,
               Rates& out) {
  using F = PairFields<NT>;
  using Lanes = BlockLanes;
  using V = Lanes::V;
  constexpr int W = Lanes::kWidth;
  if (nl.lanes() != W) throw std::logic_error("pair sums: the neighbour list was built for another vector width");
  if (!nl.covers(p)) throw std::logic_error("pair sums: the neighbour list was built for another owned range");
  const double m = p.mass, h = p.h, h2 = h * h, rmax2 = 4 * h2, inv_h = 1 / h, eps2 = 0.01 * h2;
  const double fs = kernel_f_prefactor(h) * p.kernel_scale;
  // (34) with alpha, beta (CustomAV): theta (alpha (c_a + c_b) + 2 beta theta) / (rho_a + rho_b); the defaults
  // (1, 2) run (34)'s own expression in their own instance
  const double av_a = p.av_alpha, av_2b = 2 * p.av_beta;
  const double *const X = pd[F::x], *const Y = pd[F::y], *const Z = pd[F::z];
  const double *const VX = pd[F::vx], *const VY = pd[F::vy], *const VZ = pd[F::vz];
  const double *const RHO = pd[F::rho], *const PP = pd[F::P], *const CC = pd[F::c], *const IR = pd[F::inv_rho];
  const double* TT[NT];
  for (int q = 0; q < NT; ++q) TT[q] = pd[F::T0 + q];
  const double* SD[6];  // (34c) only
  for (int k = 0; k < 6; ++k) SD[k] = Rec ? out.strain_pack[k] : nullptr;
  const Lanes::Masks masks;
  const std::size_t nb = nl.blocks();
#pragma omp parallel for schedule(static)
  for (std::size_t b = 0; b < nb; ++b) {
    const std::size_t i0 = nl.block_first(b);
    const int count = static_cast<int>(std::min<std::size_t>(W, p.last - i0));
    const auto own = [i0](const double* f) { return Lanes::load(f, static_cast<std::ptrdiff_t>(i0)); };
    const V xi = own(X), yi = own(Y), zi = own(Z), vxi = own(VX), vyi = own(VY), vzi = own(VZ);
    const V ri = own(RHO), Pi = own(PP), ci = own(CC), inv_ri = own(IR);
    V Ti[9];
    for (int q = 0; q < 9; ++q) Ti[q] = own(TT[slot<NT>(q)]);
    V Di[6] = {0, 0, 0, 0, 0, 0};
    if constexpr (Rec)
      for (int k = 0; k < 6; ++k) Di[k] = own(SD[k]);
    V drho = 0, dE = 0, dEv = 0, ax = 0, ay = 0, az = 0;
    V L0 = 0, L1 = 0, L2 = 0, L3 = 0, L4 = 0, L5 = 0, L6 = 0, L7 = 0, L8 = 0;
    V G0 = 0, G1 = 0, G2 = 0, G4 = 0, G5 = 0, G8 = 0;  // G is symmetric
    // The pairs of the block's lanes with the partners from j on (lane l: j + l), in the lanes of `listed`. Image:
    // the partners' images in the anvil plane z = 0 (model.md §6.7), with -z, -v_z and R T R (R = diag(1, 1, -1):
    // T's xz, yz, zx, zy and D's xz, yz change sign).
    const auto pairs_at = [&]<bool Image>(std::ptrdiff_t j, unsigned listed) {
      const auto load = [j](const double* f) { return Lanes::load(f, j); };
      const auto load_T = [&](int k) {
        const V t = load(TT[slot<NT>(k)]);
        if constexpr (Image) return k == 2 || k == 5 || k == 6 || k == 7 ? V(-t) : t;
        else return t;
      };
      const V zj = load(Z), vzj = load(VZ);
      const V dx = xi - load(X), dy = yi - load(Y), dz = Image ? zi + zj : zi - zj;
      // lanes that are not listed get f = 0
      const V r2 = Lanes::listed(masks, dx * dx + dy * dy + dz * dz, V(4 * rmax2), listed);
      const V dvx = vxi - load(VX), dvy = vyi - load(VY), dvz = Image ? vzi + vzj : vzi - vzj;
      const V vx = dvx * dx + dvy * dy + dvz * dz;
      const V rj = load(RHO), inv_rj = load(IR);
      // (31), the cubic spline's f
      const V q = simd::sqrt(r2) * inv_h, w2 = 2 - q;
      const V shape = simd::select(r2 >= rmax2, V(0), simd::select(q > 1, -w2 * w2 / q, 3 * q - 4));
      const V f = fs * shape;
      // (34), (35): approaching pairs only; (34c) at the pair's midpoint
      V va = vx;
      if constexpr (Rec) {
        const V s2 = load(SD[2]), s4 = load(SD[4]);
        va = midpoint_approach(vx, slope(Di[0], Di[1], Di[2], Di[3], Di[4], Di[5], dx, dy, dz),
                               slope(load(SD[0]), load(SD[1]), Image ? V(-s2) : s2, load(SD[3]), Image ? V(-s4) : s4,
                                     load(SD[5]), dx, dy, dz));
      }
      const V theta = simd::select(va >= 0, V(0), -h * va / (r2 + eps2));
      const V Theta = [&] {
        if constexpr (CustomAV) return theta * (av_a * (ci + load(CC)) + av_2b * theta) / (ri + rj);
        else return theta * (ci + load(CC) + 4 * theta) / (ri + rj);
      }();
      const V inv = inv_ri * inv_rj;
      const V mf = m * f;
      if constexpr (Force) {
        // (33) with the correction: (T_a + T_b) x_ab / (rho_a rho_b) - Theta x_ab, T = sigma A
        const V t0 = (Ti[0] + load_T(0)) * inv - Theta, t1 = (Ti[1] + load_T(1)) * inv, t2 = (Ti[2] + load_T(2)) * inv;
        const V t3 = (Ti[3] + load_T(3)) * inv, t4 = (Ti[4] + load_T(4)) * inv - Theta, t5 = (Ti[5] + load_T(5)) * inv;
        const V t6 = (Ti[6] + load_T(6)) * inv, t7 = (Ti[7] + load_T(7)) * inv, t8 = (Ti[8] + load_T(8)) * inv - Theta;
        ax += mf * (t0 * dx + t1 * dy + t2 * dz);
        ay += mf * (t3 * dx + t4 * dy + t5 * dz);
        az += mf * (t6 * dx + t7 * dy + t8 * dz);
      }
      if constexpr (Kin) {
        drho += vx * f;                               // (32), times m below
        dE += 0.5 * mf * (Pi + load(PP)) * inv * vx;  // (36), reversible part
        dEv += 0.5 * mf * Theta * vx;                 // (36), viscous heating
        // (37): L_kl += (m_b / rho_b) x_ab,k (v_b - v_a)_l f
        const V wj = inv_rj * f;  // times m below
        const V wx = wj * dx, wy = wj * dy, wz = wj * dz;
        L0 -= wx * dvx, L1 -= wx * dvy, L2 -= wx * dvz;
        L3 -= wy * dvx, L4 -= wy * dvy, L5 -= wy * dvz;
        L6 -= wz * dvx, L7 -= wz * dvy, L8 -= wz * dvz;
        if constexpr (Moment) G0 += wx * dx, G1 += wx * dy, G2 += wx * dz, G4 += wy * dy, G5 += wy * dz, G8 += wz * dz;
      }
    };
    const NeighbourList::Windows ws = nl.windows_of_block(b);
    for (const std::uint32_t* w = ws.begin; w != ws.end; ++w)
      pairs_at.template operator()<false>(NeighbourList::window_first(*w), NeighbourList::window_mask(*w));
    // The mirror anvil: the images of the neighbours of the block's particles within 2h of the plane, and their own
    // images. An image is never nearer than its particle (every centre is above the plane), so the lists hold every
    // image in reach.
    if constexpr (Mirror) {
      unsigned near = 0;
      for (int l = 0; l < count; ++l) near |= (Z[i0 + l] < 2 * h ? 1u : 0u) << l;
      if (near) {
        for (const std::uint32_t* w = ws.begin; w != ws.end; ++w)
          if (const unsigned listed = NeighbourList::window_mask(*w) & near)
            pairs_at.template operator()<true>(NeighbourList::window_first(*w), listed);
        pairs_at.template operator()<true>(static_cast<std::ptrdiff_t>(i0), near);
      }
    }
    // each lane's sums, finished particle by particle
    const auto lanes = [](const V& v, double* o) { v.copy_to(o, simd::stdx::element_aligned); };
    if constexpr (Force) {
      double a[3][W];
      lanes(ax, a[0]), lanes(ay, a[1]), lanes(az, a[2]);
      for (int l = 0; l < count; ++l)
        for (int d = 0; d < 3; ++d) out.dv[d][i0 + l] = a[d][l];
    }
    if constexpr (Kin) {
      double sL[9][W], sG[6][W], sd[3][W];
      lanes(L0, sL[0]), lanes(L1, sL[1]), lanes(L2, sL[2]), lanes(L3, sL[3]), lanes(L4, sL[4]);
      lanes(L5, sL[5]), lanes(L6, sL[6]), lanes(L7, sL[7]), lanes(L8, sL[8]);
      lanes(G0, sG[0]), lanes(G1, sG[1]), lanes(G2, sG[2]), lanes(G4, sG[3]), lanes(G5, sG[4]), lanes(G8, sG[5]);
      lanes(drho, sd[0]), lanes(dE, sd[1]), lanes(dEv, sd[2]);
      for (int l = 0; l < count; ++l) {
        const std::size_t i = i0 + l;
        double L[9];
        for (int k = 0; k < 9; ++k) L[k] = m * sL[k][l];
        const double g0 = m * sG[0][l], g1 = m * sG[1][l], g2 = m * sG[2][l], g4 = m * sG[3][l], g5 = m * sG[4][l],
                     g8 = m * sG[5][l];
        const double Gm[9] = {g0, g1, g2, g1, g4, g5, g2, g5, g8};
        double drho_i = m * sd[0][l], dE_i = sd[1][l];
        double A[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
        if (Moment && inverse_moment(Gm, A)) {
          double Lc[9];
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) Lc[3 * r + c] = A[3 * r] * L[c] + A[3 * r + 1] * L[3 + c] + A[3 * r + 2] * L[6 + c];
          for (int k = 0; k < 9; ++k) L[k] = Lc[k];
          if (correction == Correction::consistent) {  // rates that match the corrected force (header)
            const double divv = L[0] + L[4] + L[8];
            drho_i = -RHO[i] * divv;
            dE_i = -PP[i] / RHO[i] * divv;
          }
        }
        out.drho[i] = drho_i;
        out.dE[i] = dE_i + sd[2][l];
        for (int k = 0; k < 9; ++k) out.L[k][i] = L[k];
        if constexpr (Moment)  // (A is allocated only with a correction)
          for (int k = 0; k < 9; ++k) out.A[k][i] = A[k];
      }
    }
  }
}

// f(std::true_type) if b, else f(std::false_type): a run-time choice made a template argument
template <class F>
void with_flag(bool b, F&& f) {
  if (b) f(std::true_type{});
  else f(std::false_type{});
}

// The pass with or without the moment sums G (kinematic passes with a correction), with the viscosity coefficients
// of the scene or (34) as printed, on the pairs' own or reconstructed (34c) velocities, and with or without the mirror anvil's images (the split passes of the leapfrog
// step only: the scene refuses the mirror without the hold, which needs leapfrog).
template <bool Force, bool Kin, int NT>
void pair_pass(const Particles& p, const NeighbourList& nl, Correction correction, const PairFields<NT>& pd,
               Rates& out) {
  constexpr bool split = !(Force && Kin);
  if (!split && p.mirror_anvil) throw std::logic_error("compute_rates: the mirror anvil needs the split passes");
  const auto with_moment = [&](auto body) {
    if constexpr (Kin) with_flag(correction != Correction::none, body);
    else body(std::false_type{});
  };
  with_moment([&](auto moment) {
    with_flag(!(p.av_alpha == 1 && p.av_beta == 2), [&](auto custom) {
      with_flag(p.av_reconstruct, [&](auto rec) {
        if constexpr (split) {
          with_flag(p.mirror_anvil, [&](auto mirror) {
            pair_pass<Force, Kin, moment(), custom(), mirror(), rec()>(p, nl, correction, pd, out);
          });
        } else {
          pair_pass<Force, Kin, moment(), custom(), false, rec()>(p, nl, correction, pd, out);
        }
      });
    });
  });
}

// The forces (and, with Kin, the kinematic sums in the same pass), on the record the correction needs.
template <bool Kin>
void force_pass(const Particles& p, const NeighbourList& nl, bool deviatoric, Correction correction, Rates& out) {
  if (p.av_reconstruct) pack_strain_rate(p, out.strain_pack);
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
  if (p.av_reconstruct) pack_strain_rate(p, out.strain_pack);
  pair_pass<false, true>(p, nl, correction, out.pair_data, out);
}

}  // namespace annsph::sph
