#include "restart.hpp"

#include <cstdio>
#include <stdexcept>

#include "annsph/common/error.hpp"
#include "../io/checkpoint.hpp"
#include "../scene/scene_identity.hpp"

namespace annsph::shot {

void save_checkpoint(const std::string& path, run::Simulation& sim) {
  const run::RunState s = sim.run_state();  // each rank writes its own particles
  io::write_checkpoint(path, sim.comm(), io::owned_particles(sim.particles()), sim.particles(), sim.material(), s,
                       sim.scene().source.dump(), scene::scene_identity(sim.scene()));
}

void check_restart(const std::string& path, const scene::Scene& s, bool force, bool warn) {
  const io::CheckpointRecord r = io::read_checkpoint_record(path);
  const std::string refuse = path + ": written for another scene: ";
  std::string why;
  const scene::SceneIdentity id = scene::scene_identity(s);
  if (r.scene_canonical.empty()) {
    why = "the checkpoint records no scene (written before scenes were recorded)";
  } else if (r.scene_canonical != id.canonical_json) {
    nlohmann::json old;
    const auto shallow = [&](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
      if (depth > 64) throw InputError(path + ": attribute /scene_canonical: nested deeper than any scene");
      return true;
    };
    try {
      old = nlohmann::json::parse(r.scene_canonical, shallow);
    } catch (const nlohmann::json::exception&) {
      throw InputError(path + ": attribute /scene_canonical: not JSON");
    }
    why = scene::first_difference(old, nlohmann::json::parse(id.canonical_json)).value_or("the scenes differ");
  } else if (r.eos_sha256 != id.eos_sha256) {
    why = "the EOS file differs: " + (r.eos_file.empty() ? std::string("none") : r.eos_file) + " (sha256 " +
          (r.eos_sha256.empty() ? "-" : r.eos_sha256.substr(0, 12)) + ") in the checkpoint, " +
          (id.eos_file.empty() ? std::string("none") : id.eos_file) + " (sha256 " +
          (id.eos_sha256.empty() ? "-" : id.eos_sha256.substr(0, 12)) + ") now";
  }
  if (why.empty()) return;
  if (!force) throw InputError(refuse + why + "; --restart-force continues anyway");
  if (warn) std::fprintf(stderr, "sph-taylor: warning: --restart-force: %s%s\n", refuse.c_str(), why.c_str());
}

void resume_from_checkpoint(const std::string& path, run::Simulation& sim) {
  run::RunState s = io::read_checkpoint(path, io::stored_particles(sim.particles()), sim.particles(), sim.material());
  try {
    sim.restore(std::move(s));
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {  // finite but absurd positions: the neighbour search refuses them
    throw InputError(path + ": the checkpoint's particle positions cannot be resumed: " + e.what());
  }
}

}  // namespace annsph::shot
