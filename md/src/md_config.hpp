#pragma once
// The md stage's configuration, read from JSON and validated before any LAMMPS run.
// SI units with the unit in the key; conversion to LAMMPS "metal" units happens only where
// commands are written (lammps_session.cpp / isotherm_run.cpp).
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace annsph::md {

struct MdConfig {
  std::vector<std::string> elements{"Cu"};  // LAMMPS type order
  std::vector<double> masses_amu{63.546};
  std::map<std::string, double> alloy_fractions;  // element (not the first) -> atom fraction
  std::string pair_style = "eam/alloy";            // "eam/alloy" | "adp"
  std::string potential_file = "Cu_mishin1.eam.alloy";  // resolved absolute path after load
  double a0_guess_m = 3.615e-10;
  int repeat = 4;  // cubic FCC cells per side (4 atoms each)
  std::vector<double> temperatures_K{100, 200, 300, 400, 500, 600, 700, 800, 900};
  std::vector<double> validation_temperatures_K{350, 550};
  double strain_rate_per_s = 1e9;     // engineering, hydrostatic (each box edge)
  double max_pressure_Pa = 100e9;     // compression stops here
  double max_tension_strain = 0.2;    // safety stop if no cavitation is seen
  double timestep_s = 1e-15;
  double thermostat_damping_s = 0.1e-12;
  double barostat_damping_s = 1e-12;
  double equilibration_s = 10e-12;    // NPT to the zero-pressure state, then averaging as long again
  int block_steps = 100;              // one block average per this many steps
  int sample_every_steps = 5;         // samples within a block
  int fit_points = 20;                // K by least squares over this many nearest blocks (article)
  // E and P of each isotherm: the local quadratic in rho over this many nearest blocks, or 0 for the
  // block values themselves (model.md §8.6). Only the merge reads it: changing it re-runs no MD.
  int smoothing_points = 0;
  std::uint64_t seed = 12345;
  int ranks_per_run = 1;
  nlohmann::json source;              // the config text as read, for provenance
  std::string source_path;
};

// Throws InputError naming the file and JSON path for any unknown key or bad value, and for a
// potential file that cannot be found (searched as given, beside the config, and in
// $LAMMPS_POTENTIALS or /usr/share/lammps/potentials).
MdConfig load_md_config(const std::string& path);
MdConfig md_config_from_json(const nlohmann::json& j, const std::string& name, const std::string& base_dir);

double mean_atom_mass_kg(const MdConfig& c);
// sha-256 of the canonical config JSON without the keys no LAMMPS run reads (description, and
// smoothing_points, which only the merge reads), so a change of those reuses the finished runs
std::string config_hash(const MdConfig& c);

}  // namespace annsph::md
