// sph-weak: one point of a weak-scaling run. The scene's rod is made as long as the ranks need to
// hold --per-rank particles each (whole lattice planes, the slabs of the initial split), so that
// every rank has the same work and, away from the ends, the same halo. After --warmup steps it runs
// --steps steps and prints, per rank: owned, halo and stored particles, the process's maximum
// resident set, and per step the point-to-point bytes and messages it sent, the collective calls it
// took part in, its wall time and the part of it inside MPI. Units: bytes, particles, seconds.
//   mpirun -np R sph-weak --scene SCENE.json [--per-rank N] [--steps K] [--warmup W] [--record FILE]
// The traffic is counted where it is sent (parallel/comm.hpp, Traffic), so it is exact on any machine;
// the times are only scaling figures when every rank has a core of its own.
#include <mpi.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "annsph/common/provenance.hpp"
#include "max_rss.hpp"
#include "../run/simulation.hpp"
#include "../scene/scene.hpp"
#include "../sph/rod_geometry.hpp"

using namespace annsph;
using bench::max_rss_bytes;

namespace {
// Length of a rod of whole planes holding about per_rank x ranks particles (an even plane count per
// rank, so that every slab starts on a plane of the same kind).
double weak_length(const scene::Scene& sc, double per_rank, int ranks) {
  const sph::RodLattice one(4 * sc.spacing, sc.diameter, sc.spacing);  // 8 planes
  const double per_plane = static_cast<double>(one.total()) / static_cast<double>(one.planes());
  const long planes = std::max(2L, 2 * std::lround(per_rank / per_plane / 2));
  return (static_cast<double>(planes * ranks) + 0.5) * sc.spacing / 2;
}
}  // namespace

int main(int argc, char** argv) {
  const parallel::Environment mpi(argc, argv);
  const parallel::Comm comm = parallel::Comm::world();
  const bool root = comm.rank() == 0;
  std::string scene_path, record;
  double per_rank = 20000;
  int steps = 24, warmup = 2;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--scene" && i + 1 < argc) scene_path = argv[++i];
    else if (a == "--per-rank" && i + 1 < argc) per_rank = std::stod(argv[++i]);
    else if (a == "--steps" && i + 1 < argc) steps = std::stoi(argv[++i]);
    else if (a == "--warmup" && i + 1 < argc) warmup = std::stoi(argv[++i]);
    else if (a == "--record" && i + 1 < argc) record = argv[++i];
    else {
      if (root)
        std::fprintf(stderr, "usage: sph-weak --scene SCENE.json [--per-rank N] [--steps K] [--warmup W] [--record FILE]\n");
      return 2;
    }
  }
  if (scene_path.empty() || steps < 1 || !(per_rank > 0)) {
    if (root) std::fprintf(stderr, "sph-weak: --scene is required; --steps and --per-rank must be positive\n");
    return 2;
  }
  auto sc = scene::load_scene(scene_path);
  sc.length = weak_length(sc, per_rank, comm.size());
  run::Simulation sim(sc, comm);
  for (int s = 0; s < warmup; ++s)
    if (sim.step()) return 1;
  const parallel::Traffic t0 = comm.traffic();
  const long builds0 = sim.neighbour_builds();
  const double mpi0 = comm.seconds_in_mpi();
  if (!comm.serial()) MPI_Barrier(comm.handle());
  const auto c0 = std::chrono::steady_clock::now();
  for (int s = 0; s < steps; ++s)
    if (auto f = sim.step()) {
      if (root) std::fprintf(stderr, "sph-weak: step %d failed: %s\n", s, f->detail.c_str());
      return 1;
    }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
  const parallel::Traffic t1 = comm.traffic();
  const auto& p = sim.particles();
  const double k = steps;
  const std::vector<double> mine = {static_cast<double>(p.last - p.first), static_cast<double>(p.halo.size()),
                                    static_cast<double>(p.n), max_rss_bytes(), (t1.bytes - t0.bytes) / k,
                                    static_cast<double>(t1.messages - t0.messages) / k,
                                    static_cast<double>(t1.collectives - t0.collectives) / k, wall / k,
                                    (comm.seconds_in_mpi() - mpi0) / k};
  std::vector<double> all(mine.size() * comm.size());
  if (comm.serial()) all = mine;
  else MPI_Gather(mine.data(), static_cast<int>(mine.size()), MPI_DOUBLE, all.data(), static_cast<int>(mine.size()),
                  MPI_DOUBLE, 0, comm.handle());
  const long builds = sim.neighbour_builds() - builds0;
  if (!root) return 0;
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line,
                "sph-weak: %s, %d ranks x %d thread(s), rod %.1f mm (%zu particles, about %.0f per rank), %s, %d steps "
                "after %d, %ld list builds in them\n",
                std::filesystem::path(scene_path).filename().c_str(), comm.size(), omp_get_max_threads(),
                1e3 * sc.length, p.total, per_rank, material::name(sc.material.model), steps, warmup, builds);
  out += line;
  out += "| ranks | rank | owned | halo | stored | max RSS MB | p2p bytes/step | p2p messages/step | collectives/step | "
         "s/step | of which MPI s/step |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (int r = 0; r < comm.size(); ++r) {
    const double* v = &all[r * mine.size()];
    std::snprintf(line, sizeof line, "| %d | %d | %.0f | %.0f | %.0f | %.1f | %.0f | %.2f | %.2f | %.4f | %.4f |\n",
                  comm.size(), r, v[0], v[1], v[2], v[3] / 1e6, v[4], v[5], v[6], v[7], v[8]);
    out += line;
  }
  std::fputs(out.c_str(), stdout);
  if (!record.empty()) {
    std::ofstream f(record, std::ios::app);
    f << "## " << utc_timestamp() << " commit " << git_commit() << "\nmachine: " << host_description() << "\n\n"
      << out << "\n";
  }
  return 0;
}
