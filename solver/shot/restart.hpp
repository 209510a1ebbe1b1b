#pragma once
// A running simulation to a checkpoint file and back (io/checkpoint.hpp): a restart continues the
// same trajectory bit for bit, on any number of ranks.
#include <string>

#include "../run/simulation.hpp"

namespace annsph::shot {

// Collective: every rank calls it and writes the particles it owns.
void save_checkpoint(const std::string& path, run::Simulation& sim);
// Collective: every rank reads. The simulation must be built from the same scene.
void resume_from_checkpoint(const std::string& path, run::Simulation& sim);

}  // namespace annsph::shot
