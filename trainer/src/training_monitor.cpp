#include "training_monitor.hpp"

#include <algorithm>
#include <cmath>

namespace annsph::trainer {

Errors relative_errors(const Objective& obj, const Eigen::VectorXd& p, const Batch& b, const Normaliser& nz) {
  Errors e;
  if (b.n() == 0) return e;
  const Eigen::MatrixXd Z = obj.predict(p, b.X);
  for (int o = 0; o < 3; ++o) {
    // back to physical units, then relative to the unpadded data range of that output
    const double scale = nz.out[o].span() / nz.out_data[o].span();
    const Eigen::ArrayXd d = (Z.row(o) - b.Y.row(o)).array().abs() * scale;
    e.mean[o] = d.mean();
    e.max[o] = d.maxCoeff();
  }
  return e;
}

TrainingMonitor::TrainingMonitor(const Objective& obj, const Normaliser& nz, const Batch& train, const Batch& heldout,
                                 const Batch& validation, const TrainConfig& cfg,
                                 std::function<void(const CurveRow&)> on_row,
                                 std::chrono::steady_clock::time_point t0)
    : obj_(obj), nz_(nz), train_(train), heldout_(heldout), validation_(validation), cfg_(cfg),
      on_row_(std::move(on_row)), t0_(t0) {}

double TrainingMonitor::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

void TrainingMonitor::start_restart(int restart) {
  restart_ = restart;
  restart_t0_ = std::chrono::steady_clock::now();
  offset_ = last_iteration_ = 0;
  restart_best_p_.resize(0);
  restart_best_score_ = 1e300;
  start_phase(true, cfg_.max_iterations);
}

void TrainingMonitor::start_phase(bool eligible, int max_iterations, double max_seconds) {
  eligible_ = eligible;
  phase_max_s_ = max_seconds;
  phase_t0_ = std::chrono::steady_clock::now();
  phase_max_ = max_iterations;
  offset_ = last_iteration_;
  since_best_ = 0;
  restart_best_ = 1e300;
}

double TrainingMonitor::score(const CurveRow& r) const {
  return heldout_.n() > 0 ? r.heldout.mean_all() : r.train.mean_all();
}

bool TrainingMonitor::record(int phase_iteration, double loss, const Eigen::VectorXd& p) {
  const int iteration = offset_ + phase_iteration;
  last_iteration_ = iteration;
  last_p_ = p;
  CurveRow row{elapsed_s(), restart_, iteration, loss, obj_.term_losses(p, train_), relative_errors(obj_, p, train_, nz_),
               relative_errors(obj_, p, heldout_, nz_), relative_errors(obj_, p, validation_, nz_)};
  curve_.push_back(row);
  if (on_row_) on_row_(row);
  const double s = score(row);
  if (s < restart_best_) {
    restart_best_ = s;
    since_best_ = 0;
  } else {
    ++since_best_;
  }
  if (eligible_ && s < best_score_) {
    best_score_ = s;
    best_p_ = p;
  }
  if (eligible_ && s < restart_best_score_) {
    restart_best_score_ = s;
    restart_best_p_ = p;
  }
  const double restart_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - restart_t0_).count();
  const double phase_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - phase_t0_).count();
  const bool other = phase_iteration >= phase_max_ || since_best_ >= cfg_.patience ||
                     (cfg_.target_mean_error > 0 && s <= cfg_.target_mean_error) || !std::isfinite(loss);
  const bool clock = phase_s >= phase_max_s_ || restart_s >= cfg_.max_seconds;
  if (clock && !other) ++wall_clock_stops_;
  return other || clock;
}

}  // namespace annsph::trainer
