#pragma once
// The SPH sums of model.md §6 over each particle's neighbours: density rate (32),
// acceleration with Monaghan viscosity (33-35), energy rate (36, without the plastic heating,
// which the material adds) and velocity gradient (37), optionally corrected.
//
// Correction::velocity_gradient: L_a = A_a L_raw,a with A_a = -G_a^-1, G_a = sum_b V_b x_ab (x) x_ab f
// (Randles-Libersky), exact for linear velocity fields up to the free surface; forces, density and
// energy rates as printed. Correction::consistent: the same A also enters the forces and the
// hydrostatic rates (Bonet-Lok), which makes the energy balance exact:
//   a_a     = sum_b m f_ab (sigma_a A_a + sigma_b A_b) x_ab / (rho_a rho_b) - viscosity     ((33) with A)
//   drho_a  = -rho_a tr L_a,   dE_a = -(P_a / rho_a) tr L_a + viscous heating              ((32), (36) with A)
// so that sum_a m a_a . v_a = -sum_a V_a sigma_a : L_a. With A = I these are (32), (33), (36) as
// printed. With the velocity gradient corrected alone, the corrected strain at the surface does
// plastic work no force paid for, so energy is created; the consistent form closes the budget but
// stiffens the impact face's edge, where A is far from I. The default is none ("article"): the sums
// as printed, whose budget closes to a few per cent (figures: bench/results/design_measurements.md).
//
// With p.av_reconstruct the viscosity (34) is formed on each pair's reconstructed midpoint velocities, (34c), from
// p.strain_rate of the particle and its neighbours (sph/viscosity_reconstruction.hpp).
//
// Two ways to call them: all in one pass (compute_rates, explicit and symplectic Euler), or split
// into the force pass and the kinematic pass the central-difference (leapfrog) step needs. The
// force pass uses A from the last kinematic pass (out.A). With p.mirror_anvil the split passes also
// sum over the images of the particles in the anvil plane z = 0 (model.md §6.7); the one-pass form
// refuses it.
#include "neighbour_list.hpp"
#include "particles.hpp"

namespace annsph::sph {

enum class Correction { none, velocity_gradient, consistent };

void compute_rates(const Particles& p, const NeighbourList& nl, bool deviatoric, Correction correction, Rates& out);

// Acceleration only, from the current x, v, rho, P, c, S and out.A. Writes out.dv.
void compute_forces(const Particles& p, const NeighbourList& nl, bool deviatoric, Correction correction, Rates& out);

// Density rate, energy rate, velocity gradient (and A) at positions x + shift v (shift in s: the
// mid-step geometry of the leapfrog step). Writes out.drho, out.dE, out.L, out.A.
void compute_kinematics(const Particles& p, const NeighbourList& nl, Correction correction, double shift,
                        Rates& out);

}  // namespace annsph::sph
