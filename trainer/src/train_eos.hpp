#pragma once
// From a training set to a fitted EOS net: normalise, run the optimiser from one or more seeds,
// keep the best: fewest thermodynamic failures (folds + negative heat capacity over the data's domain),
// then the lowest held-out error.
#include <functional>

#include "annsph/eos/ann_net.hpp"
#include "train_config.hpp"
#include "train_data.hpp"
#include "training_split.hpp"
#include "training_monitor.hpp"

namespace annsph::trainer {

// One restart's chosen net as the restart choice saw it: held-out mean error (mean over P, T, K) and the
// thermodynamic check over the data's domain (thermo_check.hpp; counts -1 when the data have fewer than
// two isotherm curves and no check was made).
struct RestartSummary {
  int restart = 0;
  double heldout_mean = 0;
  long folds = -1, negative_cv = -1;
  double gamma_p95 = 0, k_p95 = 0;
  long failures() const { return folds < 0 ? 0 : folds + negative_cv; }
};

// The restart choice: fewer failures first, then the lower held-out mean error.
bool restart_ranks_before(const RestartSummary& a, const RestartSummary& b);

struct TrainResult {
  eos::AnnNet net;
  Normaliser normaliser;
  Errors train, heldout, validation;
  bool has_validation = false;
  std::vector<CurveRow> curve;
  double wall_s = 0;
  long train_pairs = 0, heldout_pairs = 0, validation_pairs = 0;
  std::vector<RestartSummary> restarts;  // one per restart, in order
  int chosen_restart = 0;
};

TrainResult train_eos(const TrainConfig& cfg, const TrainingData& data,
                      const std::function<void(const CurveRow&)>& on_row = {});

// The thermodynamic terms at the data set's states, normalised the way the EOS file stores them.
PhysicsSpec physics_spec(const TrainingData& data, const Normaliser& nz);

// Writes the learning curve as CSV (wall time, iteration, loss, errors), stating its units.
void write_learning_curve(const std::string& path, const std::vector<CurveRow>& curve);

}  // namespace annsph::trainer
