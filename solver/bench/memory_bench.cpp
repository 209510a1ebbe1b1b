// sph-memory: what each rank stores for a scene, after a few steps: its owned and halo particles,
// the bytes of every kind of per-particle array (allocated capacity) and the process's maximum
// resident set size. Units: bytes, particles.
//   [mpirun -np R] sph-memory --scene SCENE.json [--spacing H_m] [--steps N]
#include <mpi.h>

#include <cstdio>
#include <string>
#include <vector>

#include "max_rss.hpp"
#include "../run/simulation.hpp"
#include "../scene/scene.hpp"

using namespace annsph;
using bench::max_rss_bytes;

int main(int argc, char** argv) {
  const parallel::Environment mpi(argc, argv);
  const parallel::Comm comm = parallel::Comm::world();
  std::string scene_path;
  double spacing = 0;
  int steps = 10;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--scene" && i + 1 < argc) scene_path = argv[++i];
    else if (a == "--spacing" && i + 1 < argc) spacing = std::stod(argv[++i]);
    else if (a == "--steps" && i + 1 < argc) steps = std::stoi(argv[++i]);
    else {
      if (comm.rank() == 0) std::fprintf(stderr, "usage: sph-memory --scene SCENE.json [--spacing H_m] [--steps N]\n");
      return 2;
    }
  }
  auto sc = scene::load_scene(scene_path);
  if (spacing > 0) sc.spacing = spacing;
  const double rss_before = max_rss_bytes();
  run::Simulation sim(sc, comm);
  const double rss_init = max_rss_bytes();
  for (int s = 0; s < steps; ++s)
    if (auto f = sim.step()) {
      if (comm.rank() == 0) std::fprintf(stderr, "sph-memory: step %d failed: %s\n", s, f->detail.c_str());
      return 1;
    }
  const auto& p = sim.particles();
  const auto groups = sim.storage_bytes();
  std::vector<double> mine = {static_cast<double>(p.last - p.first), static_cast<double>(p.halo.size()),
                              static_cast<double>(p.n), rss_before, rss_init, max_rss_bytes()};
  for (const auto& g : groups) mine.push_back(static_cast<double>(g.second));
  std::vector<double> all(mine.size() * comm.size());
  if (comm.serial()) all = mine;
  else MPI_Gather(mine.data(), static_cast<int>(mine.size()), MPI_DOUBLE, all.data(), static_cast<int>(mine.size()),
                  MPI_DOUBLE, 0, comm.handle());
  if (comm.rank() != 0) return 0;
  std::printf("sph-memory: %s, h = %g m, %zu particles, %s, %d ranks, after %d steps\n", scene_path.c_str(), sc.spacing,
              p.total, material::name(sc.material.model), comm.size(), steps);
  for (int r = 0; r < comm.size(); ++r) {
    const double* v = &all[r * mine.size()];
    double tracked = 0;
    for (std::size_t g = 0; g < groups.size(); ++g) tracked += v[6 + g];
    std::printf("rank %d: owned %.0f, halo %.0f, stored %.0f; max RSS %.1f MB (%.1f MB before the scene, %.1f MB after "
                "initialising); arrays %.1f MB = %.0f B per stored particle\n",
                r, v[0], v[1], v[2], v[5] / 1e6, v[3] / 1e6, v[4] / 1e6, tracked / 1e6, tracked / v[2]);
    for (std::size_t g = 0; g < groups.size(); ++g)
      std::printf("  %-34s %10.1f MB  %7.1f B/particle\n", groups[g].first.c_str(), v[6 + g] / 1e6, v[6 + g] / v[2]);
  }
  return 0;
}
