#pragma once
// DIR/summary.json at the end of a shot, DIR/failure.json when it stopped on a bad state.
#include <nlohmann/json.hpp>
#include <string>

#include "../measure/shot_shape.hpp"
#include "../run/simulation.hpp"

namespace annsph::shot {

// After the final gather (every particle's state): shape, peaks, energy budget, counts, timings.
nlohmann::json shot_summary(run::Simulation& sim, const measure::ShotShape& shape, const std::string& end_reason,
                            double wall_s, double output_s);
nlohmann::json failure_record(const run::Failure& f, const run::Simulation& sim, double wall_s);
void write_json(const std::string& path, const nlohmann::json& j);  // atomically

}  // namespace annsph::shot
