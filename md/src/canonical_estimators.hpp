#pragma once
// Estimators of an NVT block at the thermostat's temperature (model.md §8). In the canonical
// ensemble the temperature is a parameter, not a measurement: the block's kinetic temperature
// scatters about it by sqrt(2/(3N)) T (14 K at 900 K for 2,048 atoms over a short block), and
// that scatter enters E and P through the kinetic energy. Classical equipartition gives the
// canonical mean of the kinetic energy exactly, 3/2 k_B T per atom, so only the configurational
// parts (potential energy, virial) are left to average. Pure functions, SI.
namespace annsph::md {

inline constexpr double kBoltzmann = 1.380649e-23;  // J/K

struct BlockRaw {           // block averages as LAMMPS measures them, whole box, SI
  double P_Pa = 0;          // virial + kinetic part at the block's kinetic temperature
  double P_virial_Pa = 0;   // configurational part only
  double PE_J = 0;          // potential energy of the box
  double KE_J = 0;          // kinetic energy of the box
  double T_K = 0;           // kinetic temperature
  double V_m3 = 0;
};

struct BlockCanonical {
  double E_J_per_kg = 0;  // from the static 0 K crystal: <PE>/N - E0 + 3/2 k_B T, per mass
  double P_Pa = 0;        // <P_virial> + N k_B T / V
  double T_K = 0;         // the thermostat's
};

BlockCanonical canonical_block(const BlockRaw& b, double natoms, double T_nominal_K, double E0_J_per_atom,
                               double atom_mass_kg);

// The block's own total energy from the same reference (what a microcanonical reading gives).
double raw_energy_J_per_kg(const BlockRaw& b, double natoms, double E0_J_per_atom, double atom_mass_kg);

}  // namespace annsph::md
