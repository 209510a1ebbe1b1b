#include "restart.hpp"

#include "../io/checkpoint.hpp"

namespace annsph::shot {

void save_checkpoint(const std::string& path, run::Simulation& sim) {
  const run::RunState s = sim.run_state();  // gathers the particles
  if (sim.comm().rank() != 0) return;
  io::write_checkpoint(path, sim.particles(), sim.material(), s, sim.scene().source.dump());
}

void resume_from_checkpoint(const std::string& path, run::Simulation& sim) {
  sim.restore(io::read_checkpoint(path, sim.particles(), sim.material()));
}

}  // namespace annsph::shot
