// sph-taylor: one Taylor-impact shot (MODEL.md 1-6, 9).
//   [mpirun -np N] sph-taylor --scene SCENE.json --out DIR [--eos FILE] [--restart]
// Under mpirun each rank advances a slab of the rod (parallel/); rank 0 writes every output.
#include <CLI/CLI.hpp>
#include <mpi.h>

#include <cstdio>
#include <filesystem>
#include <omp.h>

#include "annsph/common/error.hpp"
#include "annsph/common/json_reader.hpp"
#include "../shot/restart.hpp"
#include "../shot/shot_runner.hpp"
#include "../scene/scene.hpp"

using namespace annsph;

namespace {
int run_cli(int argc, char** argv);
}

int main(int argc, char** argv) {
  const parallel::Environment mpi(argc, argv);
  return run_cli(argc, argv);
}

namespace {
int run_cli(int argc, char** argv) {
  const parallel::Comm comm = parallel::Comm::world();
  CLI::App app{"3D SPH Taylor impact with dislocation plasticity and an ANN equation of state (SI units)"};
  std::string scene_path, out, eos_file;
  bool restart = false;
  app.add_option("--scene", scene_path, "scene JSON (solver/scenes/)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out, "output directory")->required();
  app.add_option("--eos", eos_file, "EOS file overriding the scene's /eos/file (type ann)")->check(CLI::ExistingFile);
  app.add_flag("--restart", restart, "continue from OUT/checkpoint.h5");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return comm.rank() == 0 ? app.exit(e) : (e.get_exit_code());
  }
  bool running = false;  // from here an error may be one rank's alone: it must stop them all
  try {
    auto j = JsonReader::parse_file(scene_path);
    if (!eos_file.empty()) {
      // an ANN EOS replaces the scene's, keeping its out-of-range policy
      nlohmann::json e = {{"type", "ann"}, {"file", std::filesystem::absolute(eos_file).string()}};
      if (j.contains("eos") && j["eos"].is_object() && j["eos"].contains("policy")) e["policy"] = j["eos"]["policy"];
      j["eos"] = e;
    }
    const scene::Scene s =
        scene::scene_from_json(j, scene_path, std::filesystem::absolute(scene_path).parent_path().string());
    std::filesystem::create_directories(out);
    running = true;
    run::Simulation sim(s, comm);
    const bool root = comm.rank() == 0;
    if (root)
      std::printf("sph-taylor: %zu particles, material %s, EOS %s, %s integrator, CFL %.3g, %d rank(s) x %d thread(s)\n",
                  sim.particles().n, material::name(s.material.model), material::name(s.eos.kind), std::string(run::name(s.integrator)).c_str(), s.cfl, comm.size(),
                  omp_get_max_threads());
    if (restart) {
      shot::resume_from_checkpoint((std::filesystem::path(out) / "checkpoint.h5").string(), sim);
      if (root) std::printf("sph-taylor: resumed at t = %.3f us, step %ld\n", sim.time() * 1e6, sim.steps());
    }
    const shot::ShotOutcome o = shot::run_shot(sim, out, restart);
    if (!o.ok) return 3;
    if (root) std::printf("sph-taylor: %s at t = %.2f us after %ld steps: L = %.3f mm, D = %.3f mm (%.1f s wall)\n",
                o.end_reason.c_str(), sim.time() * 1e6, sim.steps(), o.summary["final_length_mm"].get<double>(),
                o.summary["final_diameter_mm"].get<double>(), o.summary["wall_time_s"].get<double>());
    return 0;
  } catch (const InputError& e) {
    if (running && !comm.serial()) {
      std::fprintf(stderr, "sph-taylor: rank %d: error: %s\n", comm.rank(), e.what());
      MPI_Abort(MPI_COMM_WORLD, 2);
    }
    if (comm.rank() == 0) std::fprintf(stderr, "sph-taylor: error: %s\n", e.what());
    return 2;
  }
}
}  // namespace
