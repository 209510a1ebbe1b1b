#pragma once
// One LAMMPS run of the protocol of model.md §8: the static 0 K reference, and one
// isothermal branch (compression or tension) at one temperature. SI in and out.
#include <mpi.h>

#include <functional>
#include <string>
#include <vector>

#include "md_config.hpp"

namespace annsph::md {

struct StaticReference {
  double a0_m = 0;          // 0 K zero-pressure lattice constant
  double E0_J_per_atom = 0; // its potential energy per atom (negative of the cohesive energy)
  double natoms = 0;
};

enum class Branch { Compression, Tension };
const char* to_string(Branch b);

struct RawBlocks {  // the blocks as measured, for the file's raw/ group (SI)
  std::vector<double> P;         // Pa: virial + kinetic part at the block's kinetic temperature
  std::vector<double> P_virial;  // Pa
  std::vector<double> T;         // K: kinetic temperature
  std::vector<double> E;         // J/kg: the block's total energy (potential + kinetic) from the reference
  std::vector<double> PE, KE;    // J/kg: its potential part (from the reference) and kinetic part
};

struct Curve {  // block averages along one isotherm branch
  // canonical estimators at the thermostat's T (canonical_estimators.hpp):
  std::vector<double> strain, rho, E, P, T;  // -, kg/m^3, J/kg (from the static reference), Pa, K
  RawBlocks raw;
  double rho0 = 0;                           // zero-pressure density at this temperature
  double natoms = 0;
  double atom_steps = 0;
  double wall_s = 0;
};

using Progress = std::function<void(double fraction, const std::string& status)>;

std::string lammps_setup_commands(const MdConfig& c, double a0_m);
StaticReference compute_static_reference(MPI_Comm comm, const MdConfig& c, const std::string& log);
Curve run_branch(MPI_Comm comm, const MdConfig& c, const StaticReference& ref, double T_K, Branch b,
                 const std::string& log, const Progress& progress);

inline constexpr double kEv = 1.602176634e-19;  // J
inline constexpr double kBar = 1e5;             // Pa

}  // namespace annsph::md
