#pragma once
// Checkpoints (HDF5, SI): every particle field, the material's internal variables, time, step
// and the gauge calibration; written atomically so an interrupted write keeps the previous one.
#include <string>

#include "../run/simulation.hpp"

namespace annsph::io {

// Collective: every rank calls it, rank 0 writes. Every rank reads (read_checkpoint).
void write_checkpoint(const std::string& path, run::Simulation& sim);
// Loads into a simulation built from the same scene; throws InputError on a mismatch.
void read_checkpoint(const std::string& path, run::Simulation& sim);

}  // namespace annsph::io
