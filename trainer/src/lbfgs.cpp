#include <LBFGS.h>

#include "optimizers.hpp"

namespace annsph::trainer {

namespace {
struct Stop {};
}  // namespace

void lbfgs(const Objective& obj, const Batch& train, Eigen::VectorXd p, const TrainConfig& cfg, TrainingMonitor& mon) {
  LBFGSpp::LBFGSParam<double> param;
  param.m = 10;
  param.epsilon = 1e-12;
  param.max_iterations = cfg.max_iterations;
  param.max_linesearch = 40;
  LBFGSpp::LBFGSSolver<double> solver(param);
  int evals = 0;
  // LBFGSpp has no per-iteration callback; the monitor sees every evaluation and stops the
  // solver by exception when it says so.
  auto f = [&](const Eigen::VectorXd& x, Eigen::VectorXd& grad) {
    const double l = obj.loss_and_gradient(x, train, grad);
    if (mon.record(++evals, l, x)) throw Stop{};
    return l;
  };
  double fx = 0;
  // Leaky ReLU kinks make line searches fail now and then; restart the solver (fresh curvature
  // pairs) from where it stopped, until the monitor stops training or restarts stop helping.
  Eigen::VectorXd x = p;
  for (int attempt = 0; attempt < 50; ++attempt) {
    try {
      solver.minimize(f, x, fx);
      return;  // converged
    } catch (const Stop&) {
      return;
    } catch (const std::exception&) {
      x = mon.last();
    }
  }
}

}  // namespace annsph::trainer
