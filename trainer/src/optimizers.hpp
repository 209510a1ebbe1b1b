#pragma once
// The three optimisers, each running until the monitor says stop. One file each.
#include <Eigen/Core>

#include "objective.hpp"
#include "training_monitor.hpp"

namespace annsph::trainer {

// Levenberg-Marquardt on the residuals: (J^T J + lambda diag(J^T J)) dp = -J^T r.
void levenberg_marquardt(const Objective& obj, const Batch& train, Eigen::VectorXd p, const TrainConfig& cfg,
                         TrainingMonitor& mon);
// Full-batch L-BFGS (LBFGSpp) with the backpropagated gradient.
void lbfgs(const Objective& obj, const Batch& train, Eigen::VectorXd p, const TrainConfig& cfg, TrainingMonitor& mon);
// Mini-batch Adam with step decay of the learning rate; seeded shuffles.
void adam(const Objective& obj, const Batch& train, Eigen::VectorXd p, const TrainConfig& cfg, std::uint64_t seed,
          TrainingMonitor& mon);

}  // namespace annsph::trainer
