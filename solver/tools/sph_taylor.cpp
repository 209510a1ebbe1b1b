// sph-taylor: one Taylor-impact shot (model.md §1-§6, §9).
//   [mpirun -np N] sph-taylor --scene SCENE.json --out DIR [--eos FILE] [--restart [--restart-force]]
// Under mpirun each rank advances a slab of the rod (parallel/); rank 0 writes every output.
#include <CLI/CLI.hpp>
#include <mpi.h>

#include <cstdio>
#include <filesystem>
#include <omp.h>
#include <unistd.h>

#include <utility>
#include <vector>

#include "annsph/common/atomic_file.hpp"
#include "annsph/common/error.hpp"
#include "annsph/common/isa.hpp"
#include "annsph/common/json_reader.hpp"
#include "../shot/restart.hpp"
#include "../shot/shot_runner.hpp"
#include "../sph/memory_estimate.hpp"
#include "../scene/scene.hpp"

using namespace annsph;

namespace {
int run_cli(int argc, char** argv);
}

int main(int argc, char** argv) {
  const parallel::Environment mpi(argc, argv);
  try {
    return run_cli(argc, argv);
  } catch (const std::exception& e) {  // not the user's input: still a message, not an abort
    std::fprintf(stderr, "sph-taylor: internal error: %s\n", e.what());
    if (!parallel::Comm::world().serial()) MPI_Abort(MPI_COMM_WORLD, 3);
    return 3;
  }
}

namespace {
namespace fs = std::filesystem;

// The output folder must be a directory we can write; a new run (not --restart) first removes
// the outputs of an earlier run there, so that old snapshots are not numbered on from and an
// old summary.json does not stand beside a new failure.json. Only this tool's own file names
// are removed, and symlinks are removed, not followed.
void prepare_output_dir(const std::string& out, bool restart,
                        const std::vector<std::pair<std::string, fs::path>>& inputs) {
  if (out.empty()) throw InputError("--out: empty path; expected an output directory");
  std::error_code ec;
  const auto st = fs::symlink_status(out, ec);
  if (st.type() != fs::file_type::not_found && !fs::is_directory(out, ec))
    throw InputError("--out " + out + ": exists and is not a directory");
  fs::create_directories(fs::path(out) / "snapshots", ec);
  if (ec) throw InputError("--out " + out + ": cannot create the output directory: " + ec.message());
  if (::access(out.c_str(), W_OK) != 0 || ::access((fs::path(out) / "snapshots").c_str(), W_OK) != 0)
    throw InputError("--out " + out + ": directory is not writable");
  for (const char* name : {"summary.json", "failure.json", "timeseries.csv", "checkpoint.h5"})
    refuse_output_equal_to_input("--out", fs::path(out) / name, inputs);
  std::vector<fs::path> stale{fs::path(out) / "summary.json", fs::path(out) / "failure.json"};
  if (!restart) {
    stale.push_back(fs::path(out) / "timeseries.csv");
    stale.push_back(fs::path(out) / "checkpoint.h5");
    for (const auto& e : fs::directory_iterator(fs::path(out) / "snapshots", ec)) {
      const std::string n = e.path().filename().string();
      const auto x = e.path().extension();
      if ((n.rfind("snap_", 0) == 0 || e.path().stem() == "final" || n == "snapshots.xmf") &&
          (x == ".xyz" || x == ".h5" || x == ".xmf"))
        stale.push_back(e.path());
    }
  }
  for (const auto& p : stale) {
    const auto t = fs::symlink_status(p, ec).type();
    if (t == fs::file_type::regular || t == fs::file_type::symlink) fs::remove(p, ec);
  }
}

int run_cli(int argc, char** argv) {
  const parallel::Comm comm = parallel::Comm::world();
  CLI::App app{"3D SPH Taylor impact with dislocation plasticity and an ANN equation of state (SI units)"};
  std::string scene_path, out, eos_file;
  bool restart = false;
  app.add_option("--scene", scene_path, "scene JSON (solver/scenes/)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out, "output directory")->required();
  app.add_option("--eos", eos_file, "EOS file overriding the scene's /eos/file (type ann)")->check(CLI::ExistingFile);
  bool restart_force = false;
  app.add_flag("--restart", restart, "continue from OUT/checkpoint.h5, written from this scene and EOS file");
  app.add_flag("--restart-force", restart_force,
               "with --restart: continue even if the checkpoint's scene or EOS file differ (end time, stop and output "
               "keys may always differ)")->needs("--restart");
  double max_memory = 0;
  app.add_option("--max-memory", max_memory,
                 "bytes the shot may use on this machine, all ranks together (default: its physical memory); checked "
                 "before allocating")->check(CLI::PositiveNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return comm.rank() == 0 ? app.exit(e) : (e.get_exit_code());
  }
  bool running = false;  // from here an error may be one rank's alone: it must stop them all
  try {
    (void)isa::active();  // a refused ANNSPH_ISA stops the run before any output
    auto j = JsonReader::parse_file(scene_path);
    if (!eos_file.empty()) {
      // an ANN EOS replaces the scene's, keeping its out-of-range policy and table
      nlohmann::json e = {{"type", "ann"}, {"file", std::filesystem::absolute(eos_file).string()}};
      if (j.contains("eos") && j["eos"].is_object())
        for (const char* k : {"policy", "table_nodes"})
          if (j["eos"].contains(k)) e[k] = j["eos"][k];
      j["eos"] = e;
    }
    const scene::Scene s =
        scene::scene_from_json(j, scene_path, std::filesystem::absolute(scene_path).parent_path().string());
    {
      const double n = sph::rod_particle_count(s.length, s.diameter, s.spacing);
      const double need = sph::shot_memory_bytes(s.length, s.diameter, s.spacing, comm.size()), have = max_memory > 0 ? max_memory : sph::machine_memory_bytes();
      if (have > 0 && need > have) {
        char b[400];
        std::snprintf(b, sizeof b,
                      "%s: /particles/spacing_m: about %.3g particles need an estimated %.3g GB, more than the %.3g GB %s; "
                      "use a coarser spacing or --max-memory BYTES to override",
                      scene_path.c_str(), n, need / 1e9, have / 1e9,
                      max_memory > 0 ? "allowed by --max-memory" : "of this machine's memory");
        throw InputError(b);
      }
    }
    // before anything in --out is removed; every rank reads it alike
    const std::string checkpoint = (std::filesystem::path(out) / "checkpoint.h5").string();
    if (restart) shot::check_restart(checkpoint, s, restart_force, comm.rank() == 0);
    prepare_output_dir(out, restart, {{"--scene", scene_path}, {"--eos", s.eos.ann.file}});
    running = true;
    run::Simulation sim(s, comm);
    const bool root = comm.rank() == 0;
    if (root)
      std::printf("sph-taylor: %zu particles, material %s, EOS %s, %s integrator, CFL %.3g, %d rank(s) x %d thread(s)\n",
                  sim.particles().total, material::name(s.material.model), material::name(s.eos.kind), std::string(run::name(s.integrator)).c_str(), s.cfl, comm.size(),
                  omp_get_max_threads());
    if (root) std::printf("sph-taylor: kernels for %s\n", isa::describe().c_str());
    if (root) std::printf("sph-taylor: EOS evaluated by %s\n", sim.eos_evaluation().c_str());
    if (restart) {
      shot::resume_from_checkpoint(checkpoint, sim);
      if (root) std::printf("sph-taylor: resumed at t = %.3f us, step %ld\n", sim.time() * 1e6, sim.steps());
    }
    const shot::ShotOutcome o = shot::run_shot(sim, out, restart);
    if (!o.ok) return 3;
    if (root) std::printf("sph-taylor: %s at t = %.2f us after %ld steps: L = %.3f mm, D = %.3f mm (%.1f s wall)\n",
                o.end_reason.c_str(), sim.time() * 1e6, sim.steps(), o.summary["final_length_mm"].get<double>(),
                o.summary["final_diameter_mm"].get<double>(), o.summary["wall_time_s"].get<double>());
    return 0;
  } catch (const fs::filesystem_error& e) {  // an output that cannot be written: the user's setup
    if (running && !comm.serial()) {
      std::fprintf(stderr, "sph-taylor: rank %d: error: %s\n", comm.rank(), e.what());
      MPI_Abort(MPI_COMM_WORLD, 2);
    }
    if (comm.rank() == 0) std::fprintf(stderr, "sph-taylor: error: %s\n", e.what());
    return 2;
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
