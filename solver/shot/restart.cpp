#include "restart.hpp"

#include "../io/checkpoint.hpp"

namespace annsph::shot {

void save_checkpoint(const std::string& path, run::Simulation& sim) {
  const run::RunState s = sim.run_state();  // gathers the particles (for what follows a checkpoint)
  io::write_checkpoint(path, sim.comm(), io::owned_particles(sim.particles()), sim.particles(), sim.material(), s,
                       sim.scene().source.dump());
}

void resume_from_checkpoint(const std::string& path, run::Simulation& sim) {
  sim.restore(io::read_checkpoint(path, io::stored_particles(sim.particles()), sim.particles(), sim.material()));
}

}  // namespace annsph::shot
