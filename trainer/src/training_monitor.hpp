#pragma once
// Watches a training run: errors per output on the training, held-out and validation sets
// (mean and max of |prediction - target| / target data range), the learning curve, the best
// parameters on the held-out split, and when to stop (iterations, time, patience, target).
#include <Eigen/Core>
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "objective.hpp"
#include "train_config.hpp"
#include "train_data.hpp"

namespace annsph::trainer {

struct Errors {
  double mean[3] = {0, 0, 0}, max[3] = {0, 0, 0};
  double mean_all() const { return (mean[0] + mean[1] + mean[2]) / 3; }
  double max_all() const { return std::max({max[0], max[1], max[2]}); }
};

Errors relative_errors(const Objective& obj, const Eigen::VectorXd& p, const Batch& b, const Normaliser& nz);

struct CurveRow {
  double wall_s;
  int restart, iteration;
  double loss;
  Errors train, heldout, validation;
};

class TrainingMonitor {
 public:
  TrainingMonitor(const Objective& obj, const Normaliser& nz, const Batch& train, const Batch& heldout,
                  const Batch& validation, const TrainConfig& cfg, std::function<void(const CurveRow&)> on_row);
  void start_restart(int restart);
  // Records one iteration; returns true when training should stop.
  bool record(int iteration, double loss, const Eigen::VectorXd& p);
  const Eigen::VectorXd& best() const { return best_p_; }
  double best_score() const { return best_score_; }
  const std::vector<CurveRow>& curve() const { return curve_; }
  double elapsed_s() const;

 private:
  double score(const CurveRow& r) const;  // held-out mean error, or training when there is no split
  const Objective& obj_;
  const Normaliser& nz_;
  const Batch &train_, &heldout_, &validation_;
  const TrainConfig& cfg_;
  std::function<void(const CurveRow&)> on_row_;
  std::chrono::steady_clock::time_point t0_, restart_t0_;
  int restart_ = 0, since_best_ = 0;
  double restart_best_ = 1e300, best_score_ = 1e300;
  Eigen::VectorXd best_p_;
  std::vector<CurveRow> curve_;
};

}  // namespace annsph::trainer
