#pragma once
// A running simulation to a checkpoint file and back (io/checkpoint.hpp): a restart continues the
// same trajectory bit for bit, on any number of ranks, and the same statistics, so that a run split
// by restarts writes the summary.json of the unsplit run (apart from wall times and the scene's
// restart-mutable keys, scene/scene_identity.hpp).
#include <string>

#include "../run/simulation.hpp"
#include "../scene/scene.hpp"

namespace annsph::shot {

// Collective: every rank calls it and writes the particles it owns.
void save_checkpoint(const std::string& path, run::Simulation& sim);
// Before building the simulation: the checkpoint must come from this scene (its canonical JSON,
// scene/scene_identity.hpp) and this EOS file's content; otherwise InputError naming the checkpoint,
// the first differing key and both values. force: warn (on stderr, if warn) instead of refusing.
void check_restart(const std::string& path, const scene::Scene& s, bool force, bool warn);
// Collective: every rank reads. The particle count and the material must be the scene's, force or
// not (InputError), and every value finite.
void resume_from_checkpoint(const std::string& path, run::Simulation& sim);

}  // namespace annsph::shot
