// md-isotherms: runs the isotherms of model.md §8 through LAMMPS and writes the HDF5
// training set. Under mpirun, independent runs are spread over groups of `ranks_per_run` ranks.
//   md-isotherms --config CONFIG.json --out DATA.h5 [--force]
// Each finished run is kept at once in DATA.h5.parts/; running again resumes.
#include <mpi.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "annsph/common/atomic_file.hpp"
#include "annsph/common/error.hpp"
#include "isotherm_run.hpp"
#include "lammps_failure_report.hpp"
#include "lammps_session.hpp"
#include "md_config.hpp"
#include "training_set.hpp"

using namespace annsph;
using namespace annsph::md;
namespace fs = std::filesystem;

namespace {
int run(int argc, char** argv, int rank, int size) {
  CLI::App app{"Isothermal MD compression/tension with LAMMPS -> (rho, E) -> (P, T, K) training set (HDF5, SI)"};
  std::string config_path, out;
  bool force = false;
  app.add_option("--config", config_path, "md config (JSON); presets in md/presets/")->required();
  app.add_option("--out", out, "output HDF5 training set")->required();
  app.add_flag("--force", force, "recompute runs already present in OUT.parts/");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return rank == 0 ? app.exit(e) : (e.get_exit_code() ? 2 : 0);
  }

  const MdConfig cfg = load_md_config(config_path);  // every rank validates: all fail alike
  check_output_target(out);
  refuse_output_equal_to_input("--out", out, {{"--config", config_path}, {"the potential file", cfg.potential_file}});
  const std::string hash = config_hash(cfg);
  const std::string parts = out + ".parts";
  if (rank == 0) fs::create_directories(parts);
  MPI_Barrier(MPI_COMM_WORLD);

  const int per = std::min(cfg.ranks_per_run, size);
  const int ngroups = std::max(1, size / per);
  const int group = std::min(rank / per, ngroups - 1);
  MPI_Comm comm;
  MPI_Comm_split(MPI_COMM_WORLD, group, rank, &comm);
  int grank = 0;
  MPI_Comm_rank(comm, &grank);
  const bool leader = grank == 0;

  // Static reference (0 K), once, by group 0; everyone reads it.
  const std::string ref_path = parts + "/reference.h5";
  int ok = 1;
  if (group == 0) {
    bool have = false;
    if (rank == 0 && !force) {
      try {
        have = part_is_current(ref_path, hash);
      } catch (const InputError& e) {
        std::fprintf(stderr, "md-isotherms: error: %s\n", e.what());
        ok = 0;
      }
    }
    int h = have;
    MPI_Bcast(&h, 1, MPI_INT, 0, comm);
    MPI_Bcast(&ok, 1, MPI_INT, 0, comm);
    if (ok && !h) {
      const StaticReference r = compute_static_reference(comm, cfg, parts + "/reference.log");
      if (leader) {
        write_reference(ref_path, r, hash);
        std::printf("md-isotherms: static 0 K reference: a0 = %.5f Angstrom, E0 = %.5f eV/atom\n", r.a0_m * 1e10,
                    r.E0_J_per_atom / kEv);
        std::fflush(stdout);
      }
    }
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (!ok) return 2;
  MPI_Barrier(MPI_COMM_WORLD);
  const StaticReference ref = read_reference(ref_path);

  std::vector<RunKey> runs;
  for (double T : cfg.temperatures_K)
    for (Branch b : {Branch::Compression, Branch::Tension}) runs.push_back({T, b, false});
  for (double T : cfg.validation_temperatures_K)
    for (Branch b : {Branch::Compression, Branch::Tension}) runs.push_back({T, b, true});

  const auto t0 = std::chrono::steady_clock::now();
  int failed = 0;
  // Static hand-out, so that which group runs what depends only on the rank count (the last group may
  // be larger, and LAMMPS's sums depend on how many ranks share a run). The branch order alternates from
  // one temperature to the next: with two groups each gets half the compression runs, the longer ones,
  // instead of one group getting them all.
  const auto slot = [](size_t i) { return 2 * (i / 2) + ((i % 2) ^ ((i / 2) % 2)); };
  for (size_t i = 0; i < runs.size(); ++i) {
    if (static_cast<int>(slot(i) % ngroups) != group) continue;
    const RunKey& k = runs[i];
    const std::string part = parts + "/" + k.name() + ".h5";
    int skip = 0;
    if (leader && !force) {
      try {
        skip = part_is_current(part, hash);
      } catch (const InputError& e) {
        std::fprintf(stderr, "md-isotherms: error: %s\n", e.what());
        skip = -1;
      }
    }
    MPI_Bcast(&skip, 1, MPI_INT, 0, comm);
    if (skip < 0) {
      failed = 1;
      break;
    }
    if (skip) {
      if (leader) std::printf("md-isotherms: %-22s done earlier (%s)\n", k.name().c_str(), part.c_str());
      continue;
    }
    const auto ts = std::chrono::steady_clock::now();
    const auto progress = [&](double f, const std::string& status) {
      if (!leader) return;
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - ts).count();
      std::printf("md-isotherms: %-22s %3.0f%%  %s  ETA %.0f s\n", k.name().c_str(), 100 * f, status.c_str(),
                  f > 0 ? el * (1 - f) / f : 0.0);
      std::fflush(stdout);
    };
    const Curve c = run_branch(comm, cfg, ref, k.T_K, k.branch, parts + "/" + k.name() + ".log", progress);
    if (leader) {
      write_part(part, k, c, hash);
      std::printf("md-isotherms: %-22s finished: %zu blocks, %.0f atoms, %.1f s, %.3g atom-steps/s\n",
                  k.name().c_str(), c.P.size(), c.natoms, c.wall_s, c.atom_steps / c.wall_s);
      std::fflush(stdout);
    }
  }
  int any_failed = 0;
  MPI_Allreduce(&failed, &any_failed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Comm_free(&comm);
  if (any_failed) return 2;

  if (rank == 0) {
    int version = 0;
    {
      LammpsSession probe(MPI_COMM_SELF, parts + "/version.log");
      version = probe.version();
    }
    const MergeSummary s = merge_parts(out, parts, cfg, ref, runs, version);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("md-isotherms: wrote %s: %ld training pairs, %ld validation pairs (%.0f s)\n", out.c_str(),
                s.training_pairs, s.validation_pairs, wall);
    if (s.rho0_300K > 0)
      std::printf("md-isotherms: 300 K zero-pressure density %.1f kg/m^3, bulk modulus %.1f GPa\n", s.rho0_300K,
                  s.K0_300K / 1e9);
    // block scatter about the smooth isotherm, canonical estimators (raw block values in brackets)
    for (const auto& [name, n] : s.noise.items()) {
      if (!n.contains("P_Pa")) continue;
      std::printf("md-isotherms: noise %-16s P %.3f (%.3f) GPa, E %.3f (%.3f) kJ/kg, T %.2f (%.2f) K, K %.2f (%.2f) GPa\n",
                  name.c_str(), n["P_Pa"].get<double>() / 1e9, n["raw_P_Pa"].get<double>() / 1e9,
                  n["E_J_per_kg"].get<double>() / 1e3, n["raw_E_J_per_kg"].get<double>() / 1e3, n["T_K"].get<double>(),
                  n["raw_T_K"].get<double>(), n["K_Pa"].get<double>() / 1e9, n["raw_K_Pa"].get<double>() / 1e9);
    }
    if (s.noise.contains("grueneisen"))
      std::printf("md-isotherms: noise of block-interpolated Gamma %.3f (%.3f)\n",
                  s.noise["grueneisen"]["pointwise_Gamma"].get<double>(), s.noise["grueneisen"]["raw_pointwise_Gamma"].get<double>());
  }
  return 0;
}
}  // namespace

// LAMMPS (built without exceptions) ends a failing run through MPI_Abort; this wrapper (the
// MPI profiling interface's hook) says which run and command failed, and why, before it.
extern "C" int MPI_Abort(MPI_Comm comm, int errorcode) {
  report_lammps_failure("md-isotherms");
  return PMPI_Abort(comm, errorcode);
}

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  install_lammps_exit_report("md-isotherms");
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  int code = 0;
  try {
    code = run(argc, argv, rank, size);
  } catch (const InputError& e) {
    if (rank == 0) std::fprintf(stderr, "md-isotherms: error: %s\n", e.what());
    code = 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "md-isotherms: error (rank %d): %s\n", rank, e.what());
    MPI_Abort(MPI_COMM_WORLD, 3);
  }
  MPI_Finalize();
  return code;
}
