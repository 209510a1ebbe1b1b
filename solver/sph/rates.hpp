#pragma once
// The SPH sums of MODEL.md section 6 in one pass over each particle's neighbours:
// density rate (32), acceleration with Monaghan viscosity (33-35), energy rate (36, without
// the plastic heating, which the material adds) and velocity gradient (37).
#include "neighbour_list.hpp"
#include "particles.hpp"

namespace annsph::sph {

struct ViscosityCounters {
  double max_theta = 0;  // m/s, largest theta_ab of the step (diagnostic)
};

void compute_rates(const Particles& p, const NeighbourList& nl, bool deviatoric, Rates& out);

}  // namespace annsph::sph
