#pragma once
// The total-Lagrangian sums (model.md §6.10, eqs. (42)-(45)): every sum runs over the neighbours a particle had in
// the reference configuration X (the initial lattice, which is the neighbour list's build positions: the scene never
// rebuilds the list), with the kernel of the reference distances. Gradients with respect to X are corrected by the
// shape matrix, so the deformation gradient of any linear motion is exact, at the free surface too:
//   M_a     = sum_b V0 X_ba (x) g_ab,  g_ab = grad_a W(|X_ab|) = X_ab f(|X_ab|)                 (42)
//   F_a     = sum_b V0 x_ba (x) M_a^-T g_ab,  dF_a/dt the same with v                         (42)
//   L_a     = (dF_a/dt F_a^-1)^T (L_ij = dv_j / dx_i, model.md §0)                           (43)
//   m a_a   = V0^2 sum_b (T_a + T_b) g_ab + viscosity + hourglass,  T = J sigma F^-T M^-T       (44)
//   hourglass on a from b: -alpha K_ab V0^2 W(|X_ab|) delta_ab / |X_ab|^2 x_ba / |x_ba|,
//             delta_ab = ((F_a + F_b) X_ba / 2 - x_ba) . x_ba / |x_ba|                          (45)
//   or, where a or b is plastic (hourglass_form "viscous_when_plastic", LAMMPS' TLSPH), a pair viscosity
//   (34)'s linear term with alpha eps_ab, eps_ab = |(F_a + F_b) X_ba / 2 - x_ba| / |X_ab|, acting
//   only while the pair's motion makes delta_ab grow (v_ab . x_ab and delta_ab of opposite sign)     (45b)
// X_ab = X_a - X_b, x_ba = x_b - x_a, V0 = m / rho0, J = rho0 / rho, sigma = S - (P + q) I, K_ij the pair's mean
// rho c^2. (44) is the derivative of the stored energy sum_a V0 P_a : F_a, so its power is exactly
// -sum_a V0 (J sigma F^-T)_a : dF_a/dt and its pair terms cancel (momentum is exact). The viscosity is (34) on the
// current x_ab, v_ab with the reference kernel's gradient magnitude; it and the hourglass force heat the pair's
// particles by half the work they do each.
//
// Every function works on the particles this rank owns; the ones that read a neighbour's F or T need them on the halo
// too (the caller exchanges them). Sums run in each particle's list order, so results do not depend on the
// thread or rank count.
#include <cstdint>
#include <vector>

#include "neighbour_list.hpp"
#include "particles.hpp"

namespace annsph::sph {

// Each owned particle's reference neighbours within 2h, in list order, with what the sums need of the reference
// configuration: fixed for the run, built once (and again after a restart, from the same build positions).
struct ReferencePairs {
  std::size_t first = 0;               // the owned particles first .. first + offset.size() - 2
  std::vector<std::size_t> offset;     // particle first + k's pairs: [offset[k], offset[k + 1])
  std::vector<std::uint32_t> j;        // the neighbour (local index)
  std::vector<double> dX[3];           // m, X_ab = X_a - X_b
  std::vector<double> R;               // m, |X_ab|
  std::vector<double> f;               // 1/m^5, f(|X_ab|) of (31), not normalised (the shape matrix corrects it)
  std::vector<double> W;               // 1/m^3, W(|X_ab|) of (28)
  std::vector<double> g[3];            // 1, V0 M_a^-T g_ab: the corrected gradient of (42)
  Tensor shape;                        // M_a^-T (row-major), the identity where M is near singular
};
ReferencePairs reference_pairs(const Particles& p, const NeighbourList& nl, const Vec3Field& X);

// F_a of (42) at the positions x + shift v, and dF_a/dt from v when Fdot is given
void tl_deformation(const Particles& p, const ReferencePairs& rp, double shift, Tensor& F, Tensor* Fdot);

// T_a of (44) from F, M^-T, the stress deviator (when deviatoric) and P (+ q)
void tl_stress(const Particles& p, const Tensor& F, const ReferencePairs& rp, bool deviatoric, Tensor& T);

// out.tl_plastic of the owned particles: 1 where the equivalent plastic strain sqrt(2/3 w : w) exceeds 1e-3 (as
// LAMMPS' TLSPH), else 0. (45b) reads it on the halo too.
void tl_plastic_flags(const Particles& p, Rates& out);

// (44) with (34) and (45): out.dv, at the positions x (F at x, T and F on the halo)
void tl_forces(const Particles& p, const ReferencePairs& rp, const Tensor& F, const Tensor& T, Rates& out);

// (43) and the rates: out.L, out.drho = -rho tr L, out.dE = -(P/rho) tr L + the heating of (34) and (45) at x + shift
// v (F of that geometry, on the halo too)
void tl_kinematics(const Particles& p, const ReferencePairs& rp, const Tensor& F, const Tensor& Fdot, double shift,
                   Rates& out);

// p.stretch of the owned particles: F's smallest principal stretch (singular value)
void tl_store_stretch(const Tensor& F, Particles& p);
// max over the owned particles of c / p.stretch: the time step (38) on the reference spacing h, shortened in the
// direction a particle's neighbours have come closest
double tl_max_wave_rate(const Particles& p);

}  // namespace annsph::sph
