// sph-bench: time per particle-step of sph-taylor, and its strong scaling over threads.
//   sph-bench --scene SCENE.json [--steps N] [--warmup N] [--record FILE]
// Runs the scene's first steps (impact phase, plasticity active) with 1..max threads.
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "annsph/common/json_reader.hpp"
#include "annsph/common/provenance.hpp"
#include "../run/simulation.hpp"
#include "../scene/scene.hpp"

using namespace annsph;

int main(int argc, char** argv) {
  std::string scene_path, record;
  int steps = 100, warmup = 200;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--scene" && i + 1 < argc) scene_path = argv[++i];
    else if (a == "--steps" && i + 1 < argc) steps = std::stoi(argv[++i]);
    else if (a == "--warmup" && i + 1 < argc) warmup = std::stoi(argv[++i]);
    else if (a == "--record" && i + 1 < argc) record = argv[++i];
    else { std::fprintf(stderr, "usage: sph-bench --scene SCENE.json [--steps N] [--warmup N] [--record FILE]\n"); return 2; }
  }
  if (scene_path.empty()) { std::fprintf(stderr, "sph-bench: --scene is required\n"); return 2; }
  const auto sc = scene::load_scene(scene_path);
  const int maxt = omp_get_max_threads();
  std::string table;
  double t1 = 0;
  for (int th = 1; th <= maxt; th *= 2) {
    omp_set_num_threads(th);
    run::Simulation sim(sc);
    for (int s = 0; s < warmup; ++s) sim.step();  // into the impact, where plasticity works
    const auto t0 = std::chrono::steady_clock::now();
    for (int s = 0; s < steps; ++s) sim.step();
    const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double ns = 1e9 * w / (static_cast<double>(sim.particles().n) * steps);
    if (th == 1) t1 = w;
    char line[256];
    std::snprintf(line, sizeof line, "  %d thread(s): %8.0f ns per particle-step (wall), %8.0f ns per particle-step per core, speed-up %.2f\n",
                  th, ns, ns * th, t1 / w);
    table += line;
    if (th == 1) {
      char head[256];
      std::snprintf(head, sizeof head, "sph-bench: %s, %zu particles, %s, %d steps after %d warm-up steps\n",
                    std::filesystem::path(scene_path).filename().c_str(), sim.particles().n, sc.material.c_str(), steps, warmup);
      table = head + table;
    }
  }
  std::fputs(table.c_str(), stdout);
  if (!record.empty()) {
    std::ofstream out(record, std::ios::app);
    out << "## " << utc_timestamp() << " commit " << git_commit() << "\nmachine: " << host_description() << "\n" << table << "\n";
  }
  return 0;
}
