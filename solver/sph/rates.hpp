#pragma once
// The SPH sums of MODEL.md section 6 over each particle's neighbours: density rate (32),
// acceleration with Monaghan viscosity (33-35), energy rate (36, without the plastic heating,
// which the material adds) and velocity gradient (37), optionally corrected.
//
// Two ways to call them: all in one pass (compute_rates, for the explicit and symplectic Euler
// steps, where every sum sees the same state), or split into the force pass and the kinematic
// pass that the central-difference (leapfrog) step needs, because there the stress and density
// must be advanced with the velocity the forces have just produced (run/simulation.cpp).
#include "neighbour_list.hpp"
#include "particles.hpp"

namespace annsph::sph {

// correct_gradient: normalise the velocity gradient per particle (Randles-Libersky), so that
// linear velocity fields, rigid rotation included, give their exact gradient at the surface too.
void compute_rates(const Particles& p, const NeighbourList& nl, bool deviatoric, bool correct_gradient, Rates& out);

// Acceleration only (33-35), from the current x, v, rho, P, c, S. Writes out.dv.
void compute_forces(const Particles& p, const NeighbourList& nl, bool deviatoric, Rates& out);

// Density rate (32), energy rate (36) and velocity gradient (37) at positions x + shift v
// (shift in s: the mid-step geometry of the leapfrog step). Writes out.drho, out.dE, out.L.
void compute_kinematics(const Particles& p, const NeighbourList& nl, bool correct_gradient, double shift,
                        Rates& out);

}  // namespace annsph::sph
