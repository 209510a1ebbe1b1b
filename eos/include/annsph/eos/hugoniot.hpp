#pragma once
// The principal Hugoniot of an EOS: the states a single shock reaches from (rho0, E0, P0), by the
// Rankine-Hugoniot relations (mass, momentum, energy):
//   E - E0 = (P + P0)/2 (1/rho0 - 1/rho),  up = sqrt((P - P0)(1/rho0 - 1/rho)),  Us = up / (1 - rho0/rho).
#include <vector>

#include "annsph/eos/ann_eos.hpp"

namespace annsph::eos {

struct HugoniotPoint {
  double up = 0, Us = 0, rho = 0, E = 0, P = 0, T = 0;  // m/s, m/s, kg/m^3, J/kg, Pa, K
  bool in_range = true;  // the state lies inside the EOS's training box
};

// Hugoniot states for particle velocities `up` (m/s, > 0), from (rho0, E0) at pressure P0.
// The EOS is evaluated as given outside its box (flagged by in_range). A velocity beyond
// what densities up to rho_max_factor * rho0 reach is left out.
std::vector<HugoniotPoint> principal_hugoniot(const AnnEos& eos, double rho0, double E0, double P0,
                                              const std::vector<double>& up, double rho_max_factor = 1.6);

}  // namespace annsph::eos
