// sph-snapshot-bench: wall time of one HDF5 snapshot (io/snapshot_h5.hpp) of N particles written by
// every rank together, against the extended XYZ one rank writes after gathering.
//   mpirun -np R sph-snapshot-bench [--particles N] [--repeat K] [--dir FOLDER] [--xyz]
// The particles are synthetic (a block of a lattice with smooth fields); the write is what a shot
// does: each rank its block of global ids, collective MPI-IO, the temporary fsync'ed and renamed.
// Prints the times (max over ranks) of each repetition and the file sizes.
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "../io/snapshot_h5.hpp"
#include "../io/snapshot_xyz.hpp"
#include "../parallel/partition.hpp"

using namespace annsph;
namespace fs = std::filesystem;

namespace {
sph::Particles synthetic(std::size_t n) {
  sph::Particles p;
  p.resize(n);
  const auto side = static_cast<std::size_t>(std::cbrt(static_cast<double>(n))) + 1;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 4e-4 * static_cast<double>(i % side), b = 4e-4 * static_cast<double>((i / side) % side),
                 z = 4e-4 * static_cast<double>(i / (side * side));
    p.x[0][i] = a, p.x[1][i] = b, p.x[2][i] = z;
    p.v[0][i] = 1e3 * a, p.v[1][i] = 1e3 * b, p.v[2][i] = -150 + 1e4 * z;
    p.rho[i] = 8930 + 10 * std::sin(1e3 * z);
    p.P[i] = 1e9 * std::cos(1e3 * z);
    p.T[i] = 300 + 50 * std::sin(2e3 * z);
    for (int k = 0; k < 9; ++k) p.S[k][i] = 1e8 * std::sin(k + 1e3 * z), p.w[k][i] = 1e-2 * std::cos(k + 1e3 * z);
  }
  return p;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  std::size_t n = 1000000;
  int repeat = 5;
  bool xyz = false;
  std::string dir = (fs::temp_directory_path() / "annsph_snapshot_bench").string();
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--particles" && k + 1 < argc) n = std::strtoull(argv[++k], nullptr, 10);
    else if (a == "--repeat" && k + 1 < argc) repeat = std::atoi(argv[++k]);
    else if (a == "--dir" && k + 1 < argc) dir = argv[++k];
    else if (a == "--xyz") xyz = true;
    else {
      std::fprintf(stderr, "usage: sph-snapshot-bench [--particles N] [--repeat K] [--dir FOLDER] [--xyz]\n");
      MPI_Abort(MPI_COMM_WORLD, 2);
    }
  }
  int size = 1, rank = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const parallel::Comm comm = parallel::Comm::world();
  if (rank == 0) fs::create_directories(dir);
  sph::Particles p = synthetic(n);  // every rank builds all (as the solver's storage does today) and owns a block
  const auto ranges = parallel::block_partition(n, size);
  p.first = ranges[rank].first, p.last = ranges[rank].last;
  const auto owned = io::owned_particles(p);
  for (const auto& [label, fields] : std::vector<std::pair<const char*, std::vector<io::SnapshotField>>>{
           {"default fields (velocity, von_mises, plastic_strain, temperature)",
            {io::SnapshotField::velocity, io::SnapshotField::von_mises, io::SnapshotField::plastic_strain,
             io::SnapshotField::temperature}},
           {"all six fields",
            {io::SnapshotField::velocity, io::SnapshotField::von_mises, io::SnapshotField::plastic_strain,
             io::SnapshotField::temperature, io::SnapshotField::density, io::SnapshotField::pressure}}}) {
    const std::string path = (fs::path(dir) / "bench.h5").string();
    std::vector<double> t;
    for (int r = 0; r < repeat; ++r) {
      MPI_Barrier(MPI_COMM_WORLD);
      const auto t0 = std::chrono::steady_clock::now();
      io::write_snapshot_h5(path, comm, p, owned, 1e-6, 100, fields);
      t.push_back(comm.max(seconds_since(t0)));
    }
    if (rank == 0) {
      std::printf("HDF5 snapshot, %zu particles, %d rank(s), %s: %.1f MB\n  wall s:", n, size, label,
                  static_cast<double>(fs::file_size(path)) / 1e6);
      for (const double s : t) std::printf(" %.3f", s);
      std::sort(t.begin(), t.end());
      std::printf("  (median %.3f, %.0f MB/s)\n", t[t.size() / 2], static_cast<double>(fs::file_size(path)) / 1e6 / t[t.size() / 2]);
    }
    if (xyz && rank == 0) {  // one rank writes every particle (the solver gathers first: not timed here)
      const std::string xp = (fs::path(dir) / "bench.xyz").string();
      const auto t0 = std::chrono::steady_clock::now();
      io::write_snapshot_xyz(xp, p, 1e-6, fields);
      std::printf("  extended XYZ, rank 0 alone: %.3f s, %.1f MB\n", seconds_since(t0),
                  static_cast<double>(fs::file_size(xp)) / 1e6);
    }
    MPI_Barrier(MPI_COMM_WORLD);
  }
  if (rank == 0) fs::remove_all(dir);
  MPI_Finalize();
  return 0;
}
