#pragma once
// Runs a simulation to its end criterion and writes what the scene asks for into DIR:
// summary.json, timeseries.csv, snapshots/*.xyz, checkpoint.h5 (and failure.json on a blow-up).
#include <nlohmann/json.hpp>
#include <string>

#include "simulation.hpp"

namespace annsph::run {

struct ShotOutcome {
  bool ok = true;
  std::string end_reason;
  nlohmann::json summary;
};

ShotOutcome run_shot(Simulation& sim, const std::string& out_dir, bool resumed, bool quiet = false);

}  // namespace annsph::run
