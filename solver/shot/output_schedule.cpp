#include "output_schedule.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <set>

#include "../io/snapshot_h5.hpp"
#include "../io/snapshot_xyz.hpp"
#include "restart.hpp"

namespace annsph::shot {
namespace fs = std::filesystem;
namespace {
const std::string& with_snapshot_folder(const std::string& dir) {
  fs::create_directories(fs::path(dir) / "snapshots");
  return dir;
}
}  // namespace

OutputSchedule::OutputSchedule(run::Simulation& sim, const std::string& dir, bool resumed, bool quiet,
                               const WallClock& wall)
    : sim_(sim),
      dir_(dir),
      checkpoint_((fs::path(dir) / "checkpoint.h5").string()),
      writer_(sim.comm().rank() == 0),
      resumed_(resumed),
      quiet_(quiet),
      wall_(wall),
      ts_(with_snapshot_folder(dir), writer_, resumed, sim.time()) {
  const auto& sc = sim.scene();
  next_snapshot_ = sc.snapshot_every > 0 ? sim.time() + sc.snapshot_every : 1e300;
  next_checkpoint_ = sc.checkpoint_every > 0 ? sim.time() + sc.checkpoint_every : 1e300;
  std::set<std::string> stems;  // a resumed run numbers on after the snapshots already there, in any format
  for (const auto& e : fs::directory_iterator(fs::path(dir) / "snapshots"))
    if (e.path().filename().string().rfind("snap_", 0) == 0) stems.insert(e.path().stem().string());
  snapshot_index_ = static_cast<int>(stems.size());
}

// A resumed run writes the row at its first step only where the unsplit run had one (the time
// series then has the same rows, whatever the split)
void OutputSchedule::start() {
  if (!resumed_ || sim_.steps() % sim_.scene().timeseries_every == 0) ts_.row(sim_);
}

void OutputSchedule::snapshot(const std::string& stem) {
  const auto& sc = sim_.scene();
  const fs::path folder = fs::path(dir_) / "snapshots";
  if (sc.snapshot_hdf5) {  // each rank its own particles: no gather
    io::write_snapshot_h5((folder / (stem + ".h5")).string(), sim_.comm(), sim_.particles(),
                          io::owned_particles(sim_.particles()), sim_.time(), sim_.steps(), sc.snapshot_fields);
    if (writer_) io::write_snapshot_series_xdmf(folder.string());
  }
  if (sc.snapshot_xyz) {
    const sph::Particles& whole = sim_.whole();  // collective: gathered on rank 0
    if (writer_) io::write_snapshot_xyz((folder / (stem + ".xyz")).string(), whole, sim_.time(), sc.snapshot_fields);
  }
}

void OutputSchedule::after_step() {
  const auto t0 = std::chrono::steady_clock::now();
  const auto& sc = sim_.scene();
  if (sim_.steps() % sc.timeseries_every == 0) ts_.row(sim_);
  if (sim_.time() >= next_snapshot_) {
    char name[64];
    std::snprintf(name, sizeof name, "snap_%05d", snapshot_index_++);
    snapshot(name);
    next_snapshot_ += sc.snapshot_every;
  }
  if (sim_.time() >= next_checkpoint_) {
    save_checkpoint(checkpoint_, sim_);
    next_checkpoint_ += sc.checkpoint_every;
  }
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // rank 0's clock decides, so that every rank joins the gather
  if (!quiet_ && sim_.comm().bcast(wall_.seconds() >= next_progress_, 0)) progress();
}

void OutputSchedule::progress() {
  next_progress_ = wall_.seconds() + sim_.scene().progress_every_s;
  const double ke = sim_.diagnostics().kinetic;
  const double L = sim_.rod_length(), D = sim_.face_diameter();
  const double frac = sim_.time() / sim_.scene().end_time, wall = wall_.seconds();
  if (writer_)
    std::printf("sph-taylor: t = %7.2f us  step %8ld  dt %.3g s  KE %.3g of initial  L = %.3f mm  D = %.3f mm  "
                "wall %.0f s  (end time in <= %.0f s)\n",
                sim_.time() * 1e6, sim_.steps(), sim_.last_dt(), ke / sim_.initial_kinetic(),
                L * 1e3, D * 1e3, wall,
                frac > 0 ? wall * (1 - frac) / frac : 0.0);
  std::fflush(stdout);
}

void OutputSchedule::finish() {
  ts_.row(sim_);
  ts_.close();
  snapshot("final");
  save_checkpoint(checkpoint_, sim_);  // also gathers the state for what follows
}

}  // namespace annsph::shot
