#pragma once
// Particle state, structure of arrays. Tensors are stored as 9 arrays (row-major component
// ij at [3*i+j]) so that kernels stay plain loops over particles. Arrays a scene does not need
// stay empty (no dislocation arrays for j2/elastic scenes; see material/).
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "annsph/common/aligned_allocator.hpp"

namespace annsph::sph {

using Field = AlignedDoubles;  // on cache lines: the material kernels load whole vectors
using Vec3Field = std::array<Field, 3>;
using Tensor = std::array<Field, 9>;

struct Particles {
  std::size_t n = 0;      // stored on this rank: local indices 0 .. n-1
  std::size_t total = 0;  // in the whole rod: global ids 0 .. total-1
  std::size_t base = 0;   // the global id of local index 0: this rank stores the ids base .. base+n-1
  double mass = 0;     // kg, identical for all particles (BCC lattice, rho0 h^3 / 2)
  double h = 0;        // m, smoothing length = lattice period (model.md §6.1)
  double kernel_scale = 1;  // f is multiplied by this (sph/kernel_normalisation.hpp)
  double av_alpha = 1, av_beta = 2;  // Monaghan's artificial viscosity coefficients (model.md eq. (34))
  bool mirror_anvil = false;  // the sums add the particles' images in the anvil plane z = 0 (model.md §6.7)
  bool av_reconstruct = false;  // (34) on reconstructed velocities, (34c) (sph/viscosity_reconstruction.hpp)
  double hourglass = 0;  // alpha of the total-Lagrangian hourglass force (45) (sph/total_lagrangian.hpp)
  bool hourglass_viscous = false;  // (45b) in pairs with a plastic particle, (45) in the others
  Vec3Field x, v;      // m, m/s
  Field rho, E;        // kg/m^3, J/kg (specific "hydrostatic" internal energy, model.md §1)
  Field P, T, K, c;    // Pa, K, Pa, m/s (bulk sound speed sqrt(K/rho))
  Tensor u, w, S;      // total strain, plastic strain, stress deviator (Pa)
  Field wdot_work;     // W/kg: (1 - eta) S : wdot / rho, plastic heating rate (model.md eq. (36))
  Field q;             // Pa, the bulk viscous pressure (34b), added to P in the sums; empty without it
  Field stretch;       // 1, F's smallest principal stretch at the last kinematic pass (total-Lagrangian only, for (38))
  std::array<Field, 6> strain_rate;  // 1/s, D of the last kinematic pass (xx xy xz yy yz zz) for (34c); empty without it
  // Domain decomposition (parallel/): this process advances the particles [first, last) (local
  // indices) and mirrors the halo (local indices, ascending), particles other ranks own that its
  // own interact with. A rank stores the consecutive global ids from its lowest halo particle to its
  // highest, its slab and the halo on either side (a slab of the rod is a block of ids); the few ids
  // in that window that are neither (a particle of the halo planes that is out of reach) hold stale
  // values nobody reads. Local index = global id - base, so a particle's neighbours keep their order
  // and their windows of consecutive indices (sph/neighbour_list.hpp). One rank: base 0, [0, n).
  std::size_t first = 0, last = 0;
  std::vector<std::uint32_t> halo;
  std::size_t global(std::size_t i) const { return base + i; }

  // count particles, all stored here (base 0, n = total)
  void resize(std::size_t count);
};

// N per-particle columns in one block, each padded on both sides so that a window of neighbours starting up to
// kPad - 1 before particle 0 or ending up to kPad - 1 past the last stays inside (sph/rates.cpp loads the partners of
// a block of consecutive particles with one vector load, which may start before 0: neighbour_list.hpp).
template <int N>
struct PaddedColumns {
  static constexpr std::size_t kPad = 8;
  std::size_t stride = 0;
  std::vector<double> data;
  double* operator[](int k) { return data.data() + k * stride + kPad; }
  const double* operator[](int k) const { return data.data() + k * stride + kPad; }
  // sized for n particles, every entry 0; false (and nothing touched) when it already was
  bool resize(std::size_t n) {
    if (stride == n + 2 * kPad) return false;
    stride = n + 2 * kPad;
    data.assign(N * stride, 0.0);
    return true;
  }
};

// What a neighbour contributes to the SPH sums, packed field by field (structure of arrays). T is the
// stress sigma, or sigma A with the consistent gradient correction: NT = 6 stores a symmetric T (xx xy
// xz yy yz zz), NT = 9 a general one, row-major. Entries nobody packed hold harmless values (far away,
// unit density), so masked-out lanes never produce inf or NaN.
template <int NT>
struct PairFields : PaddedColumns<10 + NT> {
  enum Field { x, y, z, vx, vy, vz, rho, P, c, inv_rho, T0, count = T0 + NT };
  static_assert(count == 10 + NT);
  void resize(std::size_t n) {
    if (!PaddedColumns<10 + NT>::resize(n)) return;
    for (int f : {x, y, z}) std::fill_n((*this)[f] - this->kPad, this->stride, 1e30);
    for (int f : {rho, inv_rho}) std::fill_n((*this)[f] - this->kPad, this->stride, 1.0);
  }
};

// The strain rates (xx xy xz yy yz zz) the pair sums reconstruct with (34c); padding holds 0, which
// reconstructs nothing.
using StrainRatePack = PaddedColumns<6>;

// Rates from the SPH sums (model.md eqs. (32), (33), (36), (37)), and the sums' scratch space.
struct Rates {
  PairFields<6> pair_data;
  PairFields<9> pair_data_full;  // consistent correction only
  StrainRatePack strain_pack;     // (34c) only
  Vec3Field dv;   // m/s^2
  Field drho;     // kg/m^3/s
  Field dE;       // J/kg/s (pressure and viscosity part; plastic heating added by the material)
  Tensor L;       // velocity gradient, L_ij = d v_j / d x_i (model.md §0)
  // gradient correction -G^-1 per particle (identity where G is singular), from the last kinematic
  // pass; allocated only for a scene with a correction (empty: none, nothing reads it)
  Tensor A;
  // total-Lagrangian sums only (sph/total_lagrangian.hpp): F, dF/dt and T of the last passes
  Tensor tl_F, tl_Fdot, tl_T;
  Field tl_plastic;  // 1 where the viscous hourglass form (45b) applies (sph/total_lagrangian.hpp), else 0
  Field anvil_v2; // m^2/s^2: twice the specific kinetic energy the anvil took in the step (run/integrators/anvil.hpp)
  void resize(std::size_t count, bool correction = true);
};

}  // namespace annsph::sph
