#include "shot_runner.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "output_schedule.hpp"
#include "profile_csv.hpp"
#include "summary.hpp"
#include "wall_clock.hpp"

namespace annsph::shot {
namespace fs = std::filesystem;
namespace {
// collective: why the shot ends before the next step, if it does
std::optional<std::string> stop_reason(const run::Simulation& sim) {
  const auto& sc = sim.scene();
  if (sim.time() >= sc.end_time) return "end time reached";
  if (sim.steps() >= sc.max_steps) return "step limit reached";
  if (sc.final_state == scene::FinalState::unloaded) {
    if (sim.free_period_done()) return "one free period after the rod left the anvil";
    return std::nullopt;
  }
  if (sim.steps() > 10 && sim.rod_left_anvil()) return "rod left the anvil";
  if (sim.steps() > 10 && sim.rod_at_rest()) return "rod at rest";
  return std::nullopt;
}

// collective, every kEnergyCheckSteps steps: an unstable step shows up in the budget before NaN
constexpr long kEnergyCheckSteps = 20;
std::optional<run::Failure> check_energy(const run::Simulation& sim) {
  if (sim.steps() % kEnergyCheckSteps != 0) return std::nullopt;
  const double limit = sim.scene().max_energy_error;
  const double err = (sim.energy_budget().total() - sim.initial_energy()) / sim.initial_kinetic();
  if (std::fabs(err) <= limit) return std::nullopt;
  char b[200];
  std::snprintf(b, sizeof b, "energy budget off by %.3g of the initial kinetic energy (limit /time/max_energy_error = %g)",
                err, limit);
  return run::Failure{sim.steps(), 0, "energy budget", b};
}

ShotOutcome stopped(const run::Failure& f, const run::Simulation& sim, const std::string& dir, double wall_s) {
  ShotOutcome out{false, "failed", failure_record(f, sim, wall_s)};
  if (sim.comm().rank() != 0) return out;
  write_json((fs::path(dir) / "failure.json").string(), out.summary);
  std::fprintf(stderr, "sph-taylor: stopped at step %ld: particle %zu: %s\n", f.step, f.particle, f.detail.c_str());
  return out;
}
}  // namespace

ShotOutcome run_shot(run::Simulation& sim, const std::string& dir, bool resumed, bool quiet) {
  const WallClock wall;
  OutputSchedule outputs(sim, dir, resumed, quiet, wall);
  outputs.start();
  ShotOutcome out;
  while (true) {
    if (auto reason = stop_reason(sim)) {
      out.end_reason = *reason;
      break;
    }
    std::optional<run::Failure> fail = sim.step();
    if (!fail) fail = check_energy(sim);
    if (fail) return stopped(*fail, sim, dir, wall.seconds());
    outputs.after_step();
  }
  outputs.finish();
  const auto& sc = sim.scene();
  const sph::Particles& whole = sim.whole();  // collective: gathered on rank 0, which writes
  const measure::ShotShape shape = sim.comm().rank() == 0
                                       ? measure::measure_shape(whole, sc.length, sc.diameter, sc.spacing)
                                       : measure::ShotShape{};
  out.summary = shot_summary(sim, shape, out.end_reason, wall.seconds(), outputs.seconds());
  if (sim.comm().rank() == 0 && sc.final_state == scene::FinalState::unloaded &&
      out.summary["final_length_state"] != "unloaded")
    std::fprintf(stderr,
                 "sph-taylor: warning: %s before one free period after the rod left the anvil: final_length_mm is "
                 "the length at the stop, not unloaded (raise /time/end_time_s or /time/max_steps)\n",
                 out.end_reason.c_str());
  if (sim.comm().rank() == 0 && !shape.check.ok())
    std::fprintf(stderr, "sph-taylor: warning: %s: final_diameter_mm is not the footprint's diameter (summary.json face_check)\n",
                 shape.check.problem().c_str());
  if (sim.comm().rank() == 0) {
    write_profile_csv((fs::path(dir) / "profile.csv").string(), shape);
    write_json((fs::path(dir) / "summary.json").string(), out.summary);
  }
  return out;
}

}  // namespace annsph::shot
