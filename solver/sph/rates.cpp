#include "rates.hpp"

#include <cmath>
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

// One pass over every particle's neighbours; Force and Kin select which sums it forms, so the
// fused and the split calls share one copy of the pair arithmetic. The neighbours come in windows
// of kWindow consecutive indices (neighbour_list.hpp), one or two per SIMD vector (sph/pair_lanes.hpp; the lanes of
// non-neighbours and pairs beyond 2h get f = 0, and every contribution carries f); each lane
// accumulates its own partial sums, added at the end. The order of every sum is fixed by the
// particle's windows, so the result does not depend on the thread or rank count. Moment adds the
// sums of G that a gradient correction needs (6 accumulators the default does without); the mass
// multiplies the sums of (32) and (37) once, after the loop.
template <class Lanes, bool Force, bool Kin, bool Moment, bool CustomAV, bool Mirror, bool Rec, int NT>
void pair_pass(const Particles& p, const NeighbourList& nl, Correction correction, const PairFields<NT>& pd,
               Rates& out) {
  using F = PairFields<NT>;
  using V = typename Lanes::V;
  static_assert(!Mirror || Lanes::kWindows == 1, "the mirror's images are summed one window at a time");
  const double m = p.mass, h = p.h, h2 = h * h, rmax2 = 4 * h2, inv_h = 1 / h, eps2 = 0.01 * h2;
  const double fs = kernel_f_prefactor(h) * p.kernel_scale;
  // (34) with alpha, beta (CustomAV): theta (alpha (c_a + c_b) + 2 beta theta) / (rho_a + rho_b); the defaults
  // (1, 2) run (34)'s own expression in their own instance, which keeps their results bit for bit
  const double av_a = p.av_alpha, av_2b = 2 * p.av_beta;
  const double *const X = pd[F::x], *const Y = pd[F::y], *const Z = pd[F::z];
  const double *const VX = pd[F::vx], *const VY = pd[F::vy], *const VZ = pd[F::vz];
  const double *const RHO = pd[F::rho], *const PP = pd[F::P], *const CC = pd[F::c], *const IR = pd[F::inv_rho];
  const double* TT[NT];
  for (int q = 0; q < NT; ++q) TT[q] = pd[F::T0 + q];
  const double* SD[6];  // (34c) only
  for (int k = 0; k < 6; ++k) SD[k] = Rec ? out.strain_pack[k] : nullptr;
  const typename Lanes::Masks masks;
#pragma omp parallel for schedule(static)
  for (std::size_t i = p.first; i < p.last; ++i) {
    const double xi = X[i], yi = Y[i], zi = Z[i], vxi = VX[i], vyi = VY[i], vzi = VZ[i];
    const double ri = RHO[i], Pi = PP[i], ci = CC[i], inv_ri = IR[i];
    double Ti[9];
    for (int q = 0; q < 9; ++q) Ti[q] = TT[slot<NT>(q)][i];
    double Di[6] = {0, 0, 0, 0, 0, 0};
    if constexpr (Rec)
      for (int k = 0; k < 6; ++k) Di[k] = SD[k][i];
    V drho = 0, dE = 0, dEv = 0, ax = 0, ay = 0, az = 0;
    V L0 = 0, L1 = 0, L2 = 0, L3 = 0, L4 = 0, L5 = 0, L6 = 0, L7 = 0, L8 = 0;
    V G0 = 0, G1 = 0, G2 = 0, G4 = 0, G5 = 0, G8 = 0;  // G is symmetric
    const NeighbourList::Windows ws = nl.windows_of(i);
    const std::size_t nw = static_cast<std::size_t>(ws.end - ws.begin);
    for (std::size_t k = 0; k < nw; k += Lanes::kWindows) {
      // a lone last window shares its vector with an empty one
      const bool two = Lanes::kWindows == 2 && k + 1 < nw;
      const std::uint32_t wa = ws.begin[k], wb = two ? ws.begin[k + 1] : wa;
      const std::uint32_t j = NeighbourList::window_first(wa), j2 = NeighbourList::window_first(wb);
      const unsigned m1 = NeighbourList::window_mask(wa), m2 = two ? NeighbourList::window_mask(wb) : 0u;
      const auto load = [j, j2](const double* f) { return Lanes::load(f, j, j2); };
      const V dx = xi - load(X), dy = yi - load(Y), dz = zi - load(Z);
      // lanes that are not neighbours (the particle itself, say) get f = 0
      const V r2 = Lanes::listed(masks, dx * dx + dy * dy + dz * dz, V(4 * rmax2), m1, m2);
      const V dvx = vxi - load(VX), dvy = vyi - load(VY), dvz = vzi - load(VZ);
      const V vx = dvx * dx + dvy * dy + dvz * dz;
      const V rj = load(RHO), inv_rj = load(IR);
      // (31), the cubic spline's f
      const V q = simd::sqrt(r2) * inv_h, w2 = 2 - q;
      const V shape = simd::select(r2 >= rmax2, V(0), simd::select(q > 1, -w2 * w2 / q, 3 * q - 4));
      const V f = fs * shape;
      // (34), (35): approaching pairs only; (34c) at the pair's midpoint
      V va = vx;
      if constexpr (Rec)
        va = midpoint_approach(vx, slope(Di[0], Di[1], Di[2], Di[3], Di[4], Di[5], dx, dy, dz),
                               slope(load(SD[0]), load(SD[1]), load(SD[2]), load(SD[3]), load(SD[4]), load(SD[5]), dx,
                                     dy, dz));
      const V theta = simd::select(va >= 0, V(0), -h * va / (r2 + eps2));
      const V Theta = [&] {
        if constexpr (CustomAV) return theta * (av_a * (ci + load(CC)) + av_2b * theta) / (ri + rj);
        else return theta * (ci + load(CC) + 4 * theta) / (ri + rj);
      }();
      const V inv = inv_ri * inv_rj;
      const V mf = m * f;
      if constexpr (Force) {
        // (33) with the correction: (T_a + T_b) x_ab / (rho_a rho_b) - Theta x_ab, T = sigma A
        const V t0 = (Ti[0] + load(TT[slot<NT>(0)])) * inv - Theta, t1 = (Ti[1] + load(TT[slot<NT>(1)])) * inv,
                t2 = (Ti[2] + load(TT[slot<NT>(2)])) * inv;
        const V t3 = (Ti[3] + load(TT[slot<NT>(3)])) * inv, t4 = (Ti[4] + load(TT[slot<NT>(4)])) * inv - Theta,
                t5 = (Ti[5] + load(TT[slot<NT>(5)])) * inv;
        const V t6 = (Ti[6] + load(TT[slot<NT>(6)])) * inv, t7 = (Ti[7] + load(TT[slot<NT>(7)])) * inv,
                t8 = (Ti[8] + load(TT[slot<NT>(8)])) * inv - Theta;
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
    }
    // The mirror anvil (model.md §6.7): the images in the plane z = 0 of i's neighbours, and i's own, within 2h of
    // i. An image is never nearer than its particle (every centre is above the plane), so i's list holds every
    // image in reach. An image has -z, -v_z and R T R (R = diag(1, 1, -1): T's xz, yz, zx, zy change sign); the
    // sums are the window's above with those, written out apart so that the scenes without a mirror keep their
    // arithmetic bit for bit (SphSums.MirrorAnvilEqualsTheRodAndItsReflection holds the two copies together).
    if constexpr (Mirror) {
      const auto image_window = [&](const std::uint32_t j, const unsigned listed) {
        const auto load = [j](const double* f) { return Lanes::load(f, j, j); };
        const auto load_T = [&](int k) {
          const V t = load(TT[slot<NT>(k)]);
          return k == 2 || k == 5 || k == 6 || k == 7 ? V(-t) : t;
        };
        const V dx = xi - load(X), dy = yi - load(Y), dz = zi + load(Z);
        const V r2 = Lanes::listed(masks, dx * dx + dy * dy + dz * dz, V(4 * rmax2), listed, 0);
        const V dvx = vxi - load(VX), dvy = vyi - load(VY), dvz = vzi + load(VZ);
        const V vx = dvx * dx + dvy * dy + dvz * dz;
        const V rj = load(RHO), inv_rj = load(IR);
        const V q = simd::sqrt(r2) * inv_h, w2 = 2 - q;
        const V shape = simd::select(r2 >= rmax2, V(0), simd::select(q > 1, -w2 * w2 / q, 3 * q - 4));
        const V f = fs * shape;
        V va = vx;
        if constexpr (Rec) {  // the image's D is R D R: xz and yz change sign
          va = midpoint_approach(vx, slope(Di[0], Di[1], Di[2], Di[3], Di[4], Di[5], dx, dy, dz),
                                 slope(load(SD[0]), load(SD[1]), V(-load(SD[2])), load(SD[3]), V(-load(SD[4])),
                                       load(SD[5]), dx, dy, dz));
        }
        const V theta = simd::select(va >= 0, V(0), -h * va / (r2 + eps2));
        const V Theta = theta * (av_a * (ci + load(CC)) + av_2b * theta) / (ri + rj);
        const V inv = inv_ri * inv_rj;
        const V mf = m * f;
        if constexpr (Force) {
          V t[9];
          for (int k = 0; k < 9; ++k) t[k] = (Ti[k] + load_T(k)) * inv - (k % 4 == 0 ? Theta : V(0));
          ax += mf * (t[0] * dx + t[1] * dy + t[2] * dz);
          ay += mf * (t[3] * dx + t[4] * dy + t[5] * dz);
          az += mf * (t[6] * dx + t[7] * dy + t[8] * dz);
        }
        if constexpr (Kin) {
          drho += vx * f;
          dE += 0.5 * mf * (Pi + load(PP)) * inv * vx;
          dEv += 0.5 * mf * Theta * vx;
          const V wj = inv_rj * f;
          const V wx = wj * dx, wy = wj * dy, wz = wj * dz;
          L0 -= wx * dvx, L1 -= wx * dvy, L2 -= wx * dvz;
          L3 -= wy * dvx, L4 -= wy * dvy, L5 -= wy * dvz;
          L6 -= wz * dvx, L7 -= wz * dvy, L8 -= wz * dvz;
          if constexpr (Moment) G0 += wx * dx, G1 += wx * dy, G2 += wx * dz, G4 += wy * dy, G5 += wy * dz, G8 += wz * dz;
        }
      };
      if (zi < 2 * h) {
        for (const std::uint32_t* w = ws.begin; w != ws.end; ++w)
          image_window(NeighbourList::window_first(*w), NeighbourList::window_mask(*w));
        image_window(static_cast<std::uint32_t>(i), 1u);
      }
    }
    if constexpr (Force) {
      out.dv[0][i] = simd::sum(ax), out.dv[1][i] = simd::sum(ay), out.dv[2][i] = simd::sum(az);
    }
    if constexpr (Kin) {
      double L[9] = {m * simd::sum(L0), m * simd::sum(L1), m * simd::sum(L2),
                     m * simd::sum(L3), m * simd::sum(L4), m * simd::sum(L5),
                     m * simd::sum(L6), m * simd::sum(L7), m * simd::sum(L8)};
      const double g0 = m * simd::sum(G0), g1 = m * simd::sum(G1), g2 = m * simd::sum(G2),
                   g4 = m * simd::sum(G4), g5 = m * simd::sum(G5), g8 = m * simd::sum(G8);
      const double Gm[9] = {g0, g1, g2, g1, g4, g5, g2, g5, g8};
      double drho_i = m * simd::sum(drho), dE_i = simd::sum(dE);
      double A[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
      if (Moment && inverse_moment(Gm, A)) {
        double Lc[9];
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) Lc[3 * r + c] = A[3 * r] * L[c] + A[3 * r + 1] * L[3 + c] + A[3 * r + 2] * L[6 + c];
        for (int k = 0; k < 9; ++k) L[k] = Lc[k];
        if (correction == Correction::consistent) {  // rates that match the corrected force (header)
          const double divv = L[0] + L[4] + L[8];
          drho_i = -ri * divv;
          dE_i = -Pi / ri * divv;
        }
      }
      out.drho[i] = drho_i;
      out.dE[i] = dE_i + simd::sum(dEv);
      for (int k = 0; k < 9; ++k) out.L[k][i] = L[k];
      if constexpr (Moment)  // (A is allocated only with a correction)
        for (int k = 0; k < 9; ++k) out.A[k][i] = A[k];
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
            using Lanes = std::conditional_t<mirror(), OneWindowLanes, WideLanes>;
            pair_pass<Lanes, Force, Kin, moment(), custom(), mirror(), rec()>(p, nl, correction, pd, out);
          });
        } else {
          pair_pass<WideLanes, Force, Kin, moment(), custom(), false, rec()>(p, nl, correction, pd, out);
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
