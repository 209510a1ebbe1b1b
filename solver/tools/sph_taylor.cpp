// sph-taylor: one Taylor-impact shot (MODEL.md 1-6, 9).
//   sph-taylor --scene SCENE.json --out DIR [--eos FILE] [--restart]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <omp.h>

#include "annsph/common/error.hpp"
#include "annsph/common/json_reader.hpp"
#include "../io/checkpoint.hpp"
#include "../run/shot_runner.hpp"
#include "../scene/scene.hpp"

using namespace annsph;

int main(int argc, char** argv) {
  CLI::App app{"3D SPH Taylor impact with dislocation plasticity and an ANN equation of state (SI units)"};
  std::string scene_path, out, eos_file;
  bool restart = false;
  app.add_option("--scene", scene_path, "scene JSON (solver/scenes/)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out, "output directory")->required();
  app.add_option("--eos", eos_file, "EOS file overriding the scene's /eos/file (type ann)")->check(CLI::ExistingFile);
  app.add_flag("--restart", restart, "continue from OUT/checkpoint.h5");
  CLI11_PARSE(app, argc, argv);
  try {
    auto j = JsonReader::parse_file(scene_path);
    if (!eos_file.empty()) {
      if (!j.contains("eos") || !j["eos"].is_object()) j["eos"] = nlohmann::json::object();
      j["eos"]["type"] = "ann";
      j["eos"]["file"] = std::filesystem::absolute(eos_file).string();
    }
    const scene::Scene s =
        scene::scene_from_json(j, scene_path, std::filesystem::absolute(scene_path).parent_path().string());
    std::filesystem::create_directories(out);
    run::Simulation sim(s);
    std::printf("sph-taylor: %zu particles, material %s, EOS %s, %s integrator, CFL %.3g, %d threads\n",
                sim.particles().n, s.material.c_str(), s.eos.c_str(), s.integrator.c_str(), s.cfl, omp_get_max_threads());
    if (restart) {
      io::read_checkpoint((std::filesystem::path(out) / "checkpoint.h5").string(), sim);
      std::printf("sph-taylor: resumed at t = %.3f us, step %ld\n", sim.time() * 1e6, sim.steps());
    }
    const run::ShotOutcome o = run::run_shot(sim, out, restart);
    if (!o.ok) return 3;
    std::printf("sph-taylor: %s at t = %.2f us after %ld steps: L = %.3f mm, D = %.3f mm (%.1f s wall)\n",
                o.end_reason.c_str(), sim.time() * 1e6, sim.steps(), o.summary["final_length_mm"].get<double>(),
                o.summary["final_diameter_mm"].get<double>(), o.summary["wall_time_s"].get<double>());
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "sph-taylor: error: %s\n", e.what());
    return 2;
  }
}
