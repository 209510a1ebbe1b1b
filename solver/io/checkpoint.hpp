#pragma once
// Checkpoints (HDF5, SI): every particle field, the material's internal variables and the run
// state (run/run_state.hpp), written atomically so an interrupted write keeps the previous one, by
// every rank together; particles in global-id order, so a restart may use any rank count.
// shot/restart.hpp gathers a running simulation into one and continues from one.
#include <string>

#include "../material/material.hpp"
#include "../run/run_state.hpp"
#include "../scene/scene_identity.hpp"
#include "../sph/particles.hpp"
#include "particle_h5.hpp"

namespace annsph::io {

// What the checkpoint was written from (scene/scene_identity.hpp); empty strings in a checkpoint
// from before these were recorded.
struct CheckpointRecord {
  std::size_t particles = 0;
  std::string material;
  std::string scene_canonical, scene_sha256, eos_file, eos_sha256;
};

// Collective over c: every rank writes the particles it owns (`owned`, io/particle_h5.hpp) into one
// file; attributes and non-particle data alike on every rank. scene: the scene's JSON text.
void write_checkpoint(const std::string& path, const parallel::Comm& c, const OwnedParticles& owned, sph::Particles& p,
                      material::Material& m, const run::RunState& s, const std::string& scene,
                      const scene::SceneIdentity& id);
CheckpointRecord read_checkpoint_record(const std::string& path);
// Loads the particles `stored` (those this rank keeps, on any rank count) into the particles and the
// material of the same scene. Throws InputError naming the file and the dataset or attribute on a
// mismatch (count, length, shape) or a value that is not finite, before changing anything.
run::RunState read_checkpoint(const std::string& path, const OwnedParticles& stored, sph::Particles& p,
                              material::Material& m);

}  // namespace annsph::io
