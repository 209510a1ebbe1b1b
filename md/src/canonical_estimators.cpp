#include "canonical_estimators.hpp"

namespace annsph::md {

BlockCanonical canonical_block(const BlockRaw& b, double N, double T, double E0, double m) {
  BlockCanonical c;
  c.T_K = T;
  c.E_J_per_kg = (b.PE_J / N - E0 + 1.5 * kBoltzmann * T) / m;
  // N, not the thermostat's 3N - 3 degrees of freedom over 3: E uses 3/2 k_B T per atom too, and
  // the difference (k_B T / V, 0.5 MPa at 900 K for 2,048 atoms) is below every other error.
  c.P_Pa = b.P_virial_Pa + N * kBoltzmann * T / b.V_m3;
  return c;
}

double raw_energy_J_per_kg(const BlockRaw& b, double N, double E0, double m) {
  return ((b.PE_J + b.KE_J) / N - E0) / m;
}

}  // namespace annsph::md
