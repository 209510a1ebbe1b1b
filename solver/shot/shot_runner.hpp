#pragma once
// Runs a simulation to its end criterion and writes what the scene asks for into DIR:
// summary.json, timeseries.csv, snapshots/*.xyz, checkpoint.h5 (and failure.json on a blow-up).
// The loop and its stop rules are here; output_schedule.hpp decides what is written when,
// summary.hpp what the summary holds.
#include <nlohmann/json.hpp>
#include <string>

#include "../run/simulation.hpp"

namespace annsph::shot {

struct ShotOutcome {
  bool ok = true;
  std::string end_reason;
  nlohmann::json summary;  // or the failure record
};

// Collective: every rank runs the loop (the solver's collectives are called in the same order).
ShotOutcome run_shot(run::Simulation& sim, const std::string& out_dir, bool resumed, bool quiet = false);

}  // namespace annsph::shot
