#pragma once
// A Taylor-impact scene (JSON, validated: errors name the JSON path). SI units, unit in the key.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../io/snapshot_xyz.hpp"
#include "../material/eos/eos_config.hpp"
#include "../material/material_config.hpp"
#include "../run/integrators/integrator_kind.hpp"
#include "../sph/bulk_viscosity.hpp"
#include "../sph/kernel_normalisation.hpp"
#include "../sph/rates.hpp"

namespace annsph::scene {

// Which state the final length is taken in (model.md §9): where the shot stops ("rest", the article's
// convention), or the free rod's mean length over one period after it has left the anvil ("unloaded":
// the elastic compression given back, as a rod measured after the test is).
enum class FinalState { rest, unloaded };

struct Scene {
  double length = 0.040, diameter = 0.008;  // m
  double spacing = 4e-4;                    // m, BCC lattice period = smoothing length (model.md §6.1)
  double impact_velocity = 92.6;            // m/s, towards the anvil (-z)
  double T0 = 300;                          // K
  material::MaterialConfig material;       // /material (material/material_config.hpp)
  material::EosConfig eos;                 // /eos (material/eos/eos_config.hpp)
  run::IntegratorKind integrator = run::IntegratorKind::euler;  // the article's (run/integrators/)
  double cfl = 0.01;                        // dt = cfl min h / c (model.md eq. (38))
  double end_time = 150e-6;                 // s
  double stop_kinetic_fraction = 0.002;     // stop when KE < this x initial KE (rod at rest)
  FinalState final_state = FinalState::rest;  // /time/final_state: "rest" | "unloaded"
  double skin_fraction = 0.15;              // neighbour-list skin, fraction of h (model.md §6.8)
  sph::Correction gradient_correction = sph::Correction::none;  // "article"; sph/rates.hpp
  sph::KernelNormalisation kernel_normalisation = sph::KernelNormalisation::lattice;  // "none": the article's raw sums
  double av_alpha = 1, av_beta = 2;         // /artificial_viscosity: Monaghan's alpha, beta (model.md eq. (34))
  sph::BulkViscosity bulk_viscosity;        // /artificial_viscosity/bulk_{linear,quadratic} (model.md eq. (34b)); off
  bool av_reconstruct = false;              // /artificial_viscosity/velocities "reconstructed": (34) on (34c); "pair"
  double anvil_standoff = 0.25;             // /anvil/standoff_h: particle centres kept this x h above the face
  // /formulation "total_lagrangian": the sums over the reference configuration (sph/total_lagrangian.hpp, model.md
  // §6.10), with /hourglass_control's alpha; "updated_lagrangian" (the article's): the sums of sph/rates.hpp
  bool total_lagrangian = false;
  double hourglass = 0;
  bool hourglass_viscous = false;  // /hourglass_form "viscous_when_plastic": (45b) in plastic pairs
  bool anvil_stick = false;                 // /anvil/friction "stick": contact removes tangential velocity
  bool anvil_hold = false;                  // /anvil/separation "none": a particle on the anvil plane cannot leave it
  bool anvil_mirror = false;                // /anvil/boundary "mirror": the sums see the rod's image in the anvil face
  std::uint64_t orientation_seed = 1;
  long max_steps = 100000000;
  // stop when the energy budget (run/simulation.hpp) is off by more than this x initial KE: an
  // unstable step shows up here before it shows up as NaN
  double max_energy_error = 0.1;
  // outputs
  long timeseries_every = 50;               // steps
  double snapshot_every = 0;                // s; 0 = only the final state
  std::vector<io::SnapshotField> snapshot_fields{io::SnapshotField::velocity, io::SnapshotField::von_mises,
                                                 io::SnapshotField::plastic_strain, io::SnapshotField::temperature};
  // snapshot files: extended XYZ (OVITO; one rank gathers and writes), HDF5 + XDMF (ParaView;
  // every rank writes its own particles)
  bool snapshot_xyz = true, snapshot_hdf5 = true;
  double checkpoint_every = 10e-6;          // s of simulated time
  double progress_every_s = 5;              // wall seconds between progress lines
  nlohmann::json source;
  std::string path;
};

Scene load_scene(const std::string& path);
Scene scene_from_json(const nlohmann::json& j, const std::string& name, const std::string& base_dir);

}  // namespace annsph::scene
