#pragma once
// The SPH sums of MODEL.md section 6 over each particle's neighbours: density rate (32),
// acceleration with Monaghan viscosity (33-35), energy rate (36, without the plastic heating,
// which the material adds) and velocity gradient (37), optionally corrected.
//
// Correction (correct_gradient): L_a = A_a L_raw,a with A_a = -G_a^-1, G_a = sum_b V_b x_ab (x) x_ab f
// (Randles-Libersky), exact for linear velocity fields up to the free surface. To keep the energy
// balance exact, the same A enters the forces and the hydrostatic rates (Bonet-Lok):
//   a_a     = sum_b m f_ab (sigma_a A_a + sigma_b A_b) x_ab / (rho_a rho_b) - viscosity     ((33) with A)
//   drho_a  = -rho_a tr L_a,   dE_a = -(P_a / rho_a) tr L_a + viscous heating              ((32), (36) with A)
// so that sum_a m a_a . v_a = -sum_a V_a sigma_a : L_a. With A = I these are (32), (33), (36) as
// printed. Without the consistent force, the corrected strain at the surface did plastic work
// that no force paid for: +38 % of the impact energy in a small test shot.
//
// Two ways to call them: all in one pass (compute_rates, explicit and symplectic Euler), or split
// into the force pass and the kinematic pass the central-difference (leapfrog) step needs. The
// force pass uses A from the last kinematic pass (out.A).
#include "neighbour_list.hpp"
#include "particles.hpp"

namespace annsph::sph {

void compute_rates(const Particles& p, const NeighbourList& nl, bool deviatoric, bool correct_gradient, Rates& out);

// Acceleration only, from the current x, v, rho, P, c, S and out.A. Writes out.dv.
void compute_forces(const Particles& p, const NeighbourList& nl, bool deviatoric, Rates& out);

// Density rate, energy rate, velocity gradient (and A) at positions x + shift v (shift in s: the
// mid-step geometry of the leapfrog step). Writes out.drho, out.dE, out.L, out.A.
void compute_kinematics(const Particles& p, const NeighbourList& nl, bool correct_gradient, double shift,
                        Rates& out);

}  // namespace annsph::sph
