#pragma once
// Watches a training run: errors per output on the training, held-out and validation sets
// (mean and max of |prediction - target| / target data range), the learning curve, the best
// parameters on the held-out split, and when to stop (iterations, time, patience, target).
#include <Eigen/Core>
#include <array>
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
  std::array<double, kTermCount> terms;  // the loss by term of the objective
  Errors train, heldout, validation;
};

class TrainingMonitor {
 public:
  TrainingMonitor(const Objective& obj, const Normaliser& nz, const Batch& train, const Batch& heldout,
                  const Batch& validation, const TrainConfig& cfg, std::function<void(const CurveRow&)> on_row,
                  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now());  // wall_s from t0
  void start_restart(int restart);
  // A phase of a restart: its own iteration budget (counted on in the curve) and patience; only
  // nets of an eligible phase can become the best (a values-only warm-up is not eligible).
  void start_phase(bool eligible, int max_iterations, double max_seconds = 1e300);
  const Eigen::VectorXd& last() const { return last_p_; }
  // Records one iteration; returns true when training should stop.
  bool record(int iteration, double loss, const Eigen::VectorXd& p);
  const Eigen::VectorXd& best() const { return best_p_; }
  double best_score() const { return best_score_; }
  // The best eligible net of the current restart and its score (empty before its first eligible iteration).
  const Eigen::VectorXd& restart_best() const { return restart_best_p_; }
  double restart_best_score() const { return restart_best_score_; }
  const std::vector<CurveRow>& curve() const { return curve_; }
  double elapsed_s() const;
  // Phases stopped by a wall-clock limit (max_seconds) rather than by iterations, patience or target:
  // their result depends on the machine's speed and load.
  int wall_clock_stops() const { return wall_clock_stops_; }

 private:
  double score(const CurveRow& r) const;  // held-out mean error, or training when there is no split
  const Objective& obj_;
  const Normaliser& nz_;
  const Batch &train_, &heldout_, &validation_;
  const TrainConfig& cfg_;
  std::function<void(const CurveRow&)> on_row_;
  std::chrono::steady_clock::time_point t0_, restart_t0_;
  int wall_clock_stops_ = 0;
  int restart_ = 0, since_best_ = 0, offset_ = 0, last_iteration_ = 0, phase_max_ = 0;
  bool eligible_ = true;
  double phase_max_s_ = 1e300;
  std::chrono::steady_clock::time_point phase_t0_;
  Eigen::VectorXd last_p_;
  double restart_best_ = 1e300, best_score_ = 1e300;
  Eigen::VectorXd best_p_, restart_best_p_;
  double restart_best_score_ = 1e300;
  std::vector<CurveRow> curve_;
};

}  // namespace annsph::trainer
