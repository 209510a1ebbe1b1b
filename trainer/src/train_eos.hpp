#pragma once
// From a training set to a fitted EOS net: normalise, run the optimiser from one or more seeds,
// keep the best net on the held-out isotherms.
#include <functional>

#include "annsph/eos/ann_net.hpp"
#include "train_config.hpp"
#include "train_data.hpp"
#include "training_split.hpp"
#include "training_monitor.hpp"

namespace annsph::trainer {

struct TrainResult {
  eos::AnnNet net;
  Normaliser normaliser;
  Errors train, heldout, validation;
  bool has_validation = false;
  std::vector<CurveRow> curve;
  double wall_s = 0;
  long train_pairs = 0, heldout_pairs = 0, validation_pairs = 0;
};

TrainResult train_eos(const TrainConfig& cfg, const TrainingData& data,
                      const std::function<void(const CurveRow&)>& on_row = {});

// The thermodynamic terms at the data set's states, normalised the way the EOS file stores them.
PhysicsSpec physics_spec(const TrainingData& data, const Normaliser& nz);

// Writes the learning curve as CSV (wall time, iteration, loss, errors), stating its units.
void write_learning_curve(const std::string& path, const std::vector<CurveRow>& curve);

}  // namespace annsph::trainer
