#pragma once
// The SPH sums of MODEL.md section 6 in one pass over each particle's neighbours:
// density rate (32), acceleration with Monaghan viscosity (33-35), energy rate (36, without
// the plastic heating, which the material adds) and velocity gradient (37), optionally
// corrected.
#include "neighbour_list.hpp"
#include "particles.hpp"

namespace annsph::sph {

// correct_gradient: normalise the velocity gradient per particle (Randles-Libersky), so that
// linear velocity fields, rigid rotation included, give their exact gradient at the surface too.
void compute_rates(const Particles& p, const NeighbourList& nl, bool deviatoric, bool correct_gradient, Rates& out);

}  // namespace annsph::sph
