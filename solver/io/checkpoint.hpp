#pragma once
// Checkpoints (HDF5, SI): every particle field, the material's internal variables and the run
// state (run/run_state.hpp), written atomically so an interrupted write keeps the previous one.
// shot/restart.hpp gathers a running simulation into one and continues from one.
#include <string>

#include "../material/material.hpp"
#include "../run/run_state.hpp"
#include "../sph/particles.hpp"

namespace annsph::io {

// One process writes; p and m hold every particle's current values. scene: the scene's JSON text.
void write_checkpoint(const std::string& path, sph::Particles& p, material::Material& m, const run::RunState& s,
                      const std::string& scene);
// Loads into the particles and the material of the same scene; throws InputError on a mismatch.
run::RunState read_checkpoint(const std::string& path, sph::Particles& p, material::Material& m);

}  // namespace annsph::io
