#include "shot_runner.hpp"

#include <omp.h>

#include <cctype>
#include <chrono>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "../io/checkpoint.hpp"
#include "../io/snapshot_xyz.hpp"
#include "annsph/common/atomic_file.hpp"
#include "annsph/common/provenance.hpp"

namespace annsph::run {
namespace fs = std::filesystem;

ShotOutcome run_shot(Simulation& sim, const std::string& dir, bool resumed, bool quiet) {
  const auto& sc = sim.scene();
  // every rank runs this loop (the solver's collectives are called in the same order); rank 0 writes
  const bool writer = sim.comm().rank() == 0;
  const auto wall0 = std::chrono::steady_clock::now();
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(); };
  fs::create_directories(fs::path(dir) / "snapshots");
  const std::string ts_path = (fs::path(dir) / "timeseries.csv").string();
  if (writer && resumed && fs::exists(ts_path)) {
    // rows written after the checkpoint by the interrupted run would appear twice: drop them
    std::ifstream in(ts_path);
    std::string line, kept;
    while (std::getline(in, line)) {
      const bool header = !line.empty() && !(std::isdigit(static_cast<unsigned char>(line[0])) || line[0] == '-');
      if (header || std::strtod(line.c_str(), nullptr) <= sim.time()) kept += line + "\n";
    }
    write_text_atomically(ts_path, [&](std::ostream& o) { o << kept; });
  }
  std::unique_ptr<std::ostream> ts;  // opened with O_NOFOLLOW: never through a planted symlink
  if (writer) ts = open_output_stream(ts_path, resumed);
  if (writer && !resumed)
    *ts << "time_s,kinetic_energy_J,internal_energy_J,length_m,face_diameter_m,max_von_mises_Pa,max_temperature_K\n";
  auto row = [&] {
    sim.sync_state();
    if (!writer) return;
    const Diagnostics d = sim.diagnostics();
    char b[256];
    std::snprintf(b, sizeof b, "%.9e,%.9e,%.9e,%.9e,%.9e,%.6e,%.6e\n", sim.time(), d.kinetic, d.internal,
                  sim.gauge().length(sim.particles()), sim.gauge().face_diameter(sim.particles()), d.max_von_mises,
                  d.max_temperature);
    *ts << b << std::flush;  // a killed run keeps its history up to the last row
  };
  const std::string ckpt = (fs::path(dir) / "checkpoint.h5").string();
  double next_snap = sc.snapshot_every > 0 ? sim.time() + sc.snapshot_every : 1e300;
  double next_ckpt = sc.checkpoint_every > 0 ? sim.time() + sc.checkpoint_every : 1e300;
  double next_progress = 0;
  int snap_index = 0;
  for (const auto& e : fs::directory_iterator(fs::path(dir) / "snapshots")) (void)e, ++snap_index;
  auto snapshot = [&](const std::string& name) {
    sim.sync_state();
    if (writer) io::write_snapshot_xyz((fs::path(dir) / "snapshots" / name).string(), sim.particles(), sim.time(), sc.snapshot_fields);
  };
  double peak_T = 0;
  ShotOutcome out;
  double t_out = 0;
  if (!resumed) row();
  while (true) {
    if (sim.time() >= sc.end_time) { out.end_reason = "end time reached"; break; }
    if (sim.steps() >= sc.max_steps) { out.end_reason = "step limit reached"; break; }
    if (sim.steps() > 10 && sim.rod_left_anvil()) { out.end_reason = "rod left the anvil"; break; }
    if (sim.steps() > 10 && sim.rod_at_rest()) { out.end_reason = "rod at rest"; break; }
    std::optional<Failure> fail = sim.step();
    if (!fail && sim.steps() % 20 == 0) {
      const double err = (sim.energy_budget().total() - sim.initial_energy()) / sim.initial_kinetic();
      if (!(std::fabs(err) <= sc.max_energy_error)) {
        char b[200];
        std::snprintf(b, sizeof b, "energy budget off by %.3g of the initial kinetic energy (limit /time/max_energy_error = %g)",
                      err, sc.max_energy_error);
        fail = Failure{sim.steps(), 0, "energy budget", b};
      }
    }
    if (fail) {
      out.ok = false;
      out.end_reason = "failed";
      nlohmann::json f = {{"step", fail->step}, {"particle", fail->particle}, {"quantity", fail->quantity},
                          {"detail", fail->detail}, {"time_s", sim.time()}, {"wall_time_s", wall()},
                          {"scene", sc.source},
                          {"kept", "last good checkpoint.h5 and snapshots are from before this step"}};
      out.summary = f;
      if (!writer) return out;
      write_text_atomically(fs::path(dir) / "failure.json", [&](std::ostream& o) { o << f.dump(2) << "\n"; });
      std::fprintf(stderr, "sph-taylor: stopped at step %ld: particle %zu: %s\n", fail->step, fail->particle,
                   fail->detail.c_str());
      return out;
    }
    const auto t0 = std::chrono::steady_clock::now();
    if (sim.steps() % sc.timeseries_every == 0) row();
    if (sim.steps() % 20 == 0) peak_T = std::max(peak_T, sim.max_temperature());
    if (sim.time() >= next_snap) {
      char name[64];
      std::snprintf(name, sizeof name, "snap_%05d.xyz", snap_index++);
      snapshot(name);
      next_snap += sc.snapshot_every;
    }
    if (sim.time() >= next_ckpt) {
      io::write_checkpoint(ckpt, sim);
      next_ckpt += sc.checkpoint_every;
    }
    t_out += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // rank 0's clock decides, so that every rank joins the gather
    if (!quiet && sim.comm().bcast(wall() >= next_progress, 0)) {
      next_progress = wall() + sc.progress_every_s;
      sim.sync_state();
      const double ke = sim.diagnostics().kinetic;
      const double frac = sim.time() / sc.end_time;
      if (writer) std::printf("sph-taylor: t = %7.2f us  step %8ld  dt %.3g s  KE %.3g of initial  L = %.3f mm  D = %.3f mm  "
                  "wall %.0f s  (end time in <= %.0f s)\n",
                  sim.time() * 1e6, sim.steps(), sim.last_dt(), ke / sim.initial_kinetic(),
                  sim.gauge().length(sim.particles()) * 1e3, sim.gauge().face_diameter(sim.particles()) * 1e3, wall(),
                  frac > 0 ? wall() * (1 - frac) / frac : 0.0);
      std::fflush(stdout);
    }
  }
  row();
  if (writer) ts.reset();
  snapshot("final.xyz");
  io::write_checkpoint(ckpt, sim);  // also gathers the state for what follows
  const Diagnostics d = sim.diagnostics();
  const auto& p = sim.particles();
  const double Lf = sim.gauge().length(p), Df = sim.gauge().face_diameter(p);
  const auto& pt = sim.phase_times();
  const EnergyBudget eb = sim.energy_budget();
  out.summary = {
      {"units", "SI except where the key says mm"},
      {"end_reason", out.end_reason},
      {"final_length_mm", Lf * 1e3},
      {"final_diameter_mm", Df * 1e3},
      {"initial_length_mm", sc.length * 1e3},
      {"initial_diameter_mm", sc.diameter * 1e3},
      {"radial_strain", 0.5 * ((Df / sc.diameter) * (Df / sc.diameter) - 1)},  // article eq. (41)
      {"peak_radial_strain_rate_face_per_s", sim.peak_face_strain_rate()},
      {"peak_temperature_K", std::max(peak_T, d.max_temperature)},
      {"final_min_density_kg_m3", d.min_density},
      {"final_max_temperature_K", d.max_temperature},
      {"stop_time_s", sim.time()},
      {"steps", sim.steps()},
      {"particles", p.n},
      {"eos_out_of_range_queries", sim.eos_out_of_range()},
      {"plasticity_substeps", sim.plastic_substeps()},
      {"neighbour_builds", sim.neighbour_builds()},
      {"wall_time_s", wall()},
      {"threads", omp_get_max_threads()},
      {"ranks", sim.comm().size()},
      {"rank0_time_in_mpi_s", sim.comm().seconds_in_mpi()},  // halo exchange, reductions and waiting for the others
      {"energy_J", {{"initial_total", sim.initial_energy()}, {"kinetic", eb.kinetic}, {"internal", eb.internal},
                    {"elastic_deviatoric", eb.elastic}, {"stored_plastic", eb.stored}, {"anvil_loss", eb.anvil_loss}}},
      {"energy_error", (eb.total() - sim.initial_energy()) / sim.initial_kinetic()},
      {"time_per_phase_s",
       {{"neighbours", pt.neighbours}, {"eos", pt.eos}, {"sph_sums", pt.sph}, {"material", pt.material},
        {"integrate", pt.integrate}, {"output", t_out}}},
      {"ns_per_particle_step", 1e9 * wall() / std::max<double>(1, static_cast<double>(p.n) * sim.steps())},
      {"scene", sc.source},
      {"provenance", provenance_record("sph-taylor")}};
  if (writer)
    write_text_atomically(fs::path(dir) / "summary.json", [&](std::ostream& o) { o << out.summary.dump(2) << "\n"; });
  return out;
}

}  // namespace annsph::run
