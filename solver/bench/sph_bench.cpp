// sph-bench: time per particle-step of sph-taylor, and its strong scaling over threads or ranks.
//   sph-bench --scene SCENE.json [--steps N] [--warmup N] [--record FILE]
//   mpirun -np R sph-bench ...      (R ranks, each with its OpenMP threads)
// Runs the scene's first steps (impact phase, plasticity active). One process: 1, 2, 4 ... threads.
// Under mpirun: the given ranks x threads once, and the time of each rank's phases (load balance).
#include <mpi.h>
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "annsph/common/isa.hpp"
#include "annsph/common/json_reader.hpp"
#include "annsph/common/provenance.hpp"
#include "../run/simulation.hpp"
#include "../scene/scene.hpp"

using namespace annsph;

namespace {
struct Timed {
  double wall = 0;
  std::size_t n = 0;
  run::PhaseTimes phases;
  double mpi = 0;  // of which inside MPI calls (waiting included)
  std::size_t owned = 0;  // particles this rank owns at the end (after balancing)
};

Timed time_steps(const scene::Scene& sc, const parallel::Comm& comm, int warmup, int steps) {
  run::Simulation sim(sc, comm);
  for (int s = 0; s < warmup; ++s) sim.step();  // into the impact, where plasticity works
  if (!comm.serial()) MPI_Barrier(comm.handle());
  const run::PhaseTimes before = sim.phase_times();
  const double mpi0 = comm.seconds_in_mpi();
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < steps; ++s) sim.step();
  Timed t;
  t.wall = comm.max(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  t.n = sim.particles().total;
  t.mpi = comm.seconds_in_mpi() - mpi0;
  t.owned = sim.particles().last - sim.particles().first;
  const run::PhaseTimes& a = sim.phase_times();
  t.phases = {a.neighbours - before.neighbours, a.eos - before.eos, a.sph - before.sph,
              a.material - before.material, a.integrate - before.integrate, 0};
  return t;
}
}  // namespace

int main(int argc, char** argv) {
  const parallel::Environment mpi(argc, argv);
  const parallel::Comm comm = parallel::Comm::world();
  const bool root = comm.rank() == 0;
  std::string scene_path, record;
  int steps = 100, warmup = 200;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--scene" && i + 1 < argc) scene_path = argv[++i];
    else if (a == "--steps" && i + 1 < argc) steps = std::stoi(argv[++i]);
    else if (a == "--warmup" && i + 1 < argc) warmup = std::stoi(argv[++i]);
    else if (a == "--record" && i + 1 < argc) record = argv[++i];
    else {
      if (root) std::fprintf(stderr, "usage: sph-bench --scene SCENE.json [--steps N] [--warmup N] [--record FILE]\n");
      return 2;
    }
  }
  if (scene_path.empty()) {
    if (root) std::fprintf(stderr, "sph-bench: --scene is required\n");
    return 2;
  }
  try {
    (void)isa::active();
  } catch (const InputError& e) {
    if (root) std::fprintf(stderr, "sph-bench: error: %s\n", e.what());
    return 2;
  }
  const auto sc = scene::load_scene(scene_path);
  const int maxt = omp_get_max_threads();
  std::string table;
  auto head = [&](std::size_t n) {
    char h[256];
    std::snprintf(h, sizeof h, "sph-bench: %s, %zu particles, %s, %s, %d steps after %d warm-up steps\n",
                  std::filesystem::path(scene_path).filename().c_str(), n, material::name(sc.material.model), std::string(run::name(sc.integrator)).c_str(),
                  steps, warmup);
    return std::string(h) + "  kernels: " + isa::describe() + "\n";
  };
  if (comm.serial()) {
    double t1 = 0;
    for (int th = 1; th <= maxt; th *= 2) {
      omp_set_num_threads(th);
      const Timed t = time_steps(sc, comm, warmup, steps);
      const double ns = 1e9 * t.wall / (static_cast<double>(t.n) * steps);
      if (th == 1) t1 = t.wall, table = head(t.n);
      char line[256];
      std::snprintf(line, sizeof line,
                    "  1 rank x %d thread(s): %8.0f ns per particle-step (wall), %8.0f ns per particle-step per core, "
                    "speed-up %.2f\n", th, ns, ns * th, t1 / t.wall);
      table += line;
      std::snprintf(line, sizeof line,
                    "    neighbours %.3f s, eos %.3f s, sph sums %.3f s, material %.3f s, integrate %.3f s\n",
                    t.phases.neighbours, t.phases.eos, t.phases.sph, t.phases.material, t.phases.integrate);
      table += line;
    }
  } else {
    const Timed t = time_steps(sc, comm, warmup, steps);
    const double ns = 1e9 * t.wall / (static_cast<double>(t.n) * steps);
    const int cores = comm.size() * maxt;
    char line[256];
    std::snprintf(line, sizeof line, "  %d ranks x %d thread(s): %8.0f ns per particle-step (wall), %8.0f ns per particle-step per core\n",
                  comm.size(), maxt, ns, ns * cores);
    table = head(t.n) + line;
    // each rank's busy time per phase: how even the slabs are
    const double mine[7] = {t.phases.neighbours, t.phases.eos, t.phases.sph, t.phases.material, t.phases.integrate, t.mpi,
                            static_cast<double>(t.owned)};
    std::vector<double> all(7 * comm.size());
    MPI_Gather(mine, 7, MPI_DOUBLE, all.data(), 7, MPI_DOUBLE, 0, comm.handle());
    for (int r = 0; r < comm.size(); ++r) {
      const double* a = &all[7 * r];
      std::snprintf(line, sizeof line,
                    "    rank %d (%.0f particles at the end): neighbours %.3f s, eos %.3f s, sph sums %.3f s, material %.3f s, "
                    "integrate %.3f s; in MPI (halo, reductions, waiting) %.3f s of the %.3f s\n",
                    r, a[6], a[0], a[1], a[2], a[3], a[4], a[5], t.wall);
      table += line;
    }
  }
  if (root) {
    std::fputs(table.c_str(), stdout);
    if (!record.empty()) {
      std::ofstream out(record, std::ios::app);
      out << "## " << utc_timestamp() << " commit " << git_commit() << "\nmachine: " << host_description() << "\n"
          << table << "\n";
    }
  }
  return 0;
}
