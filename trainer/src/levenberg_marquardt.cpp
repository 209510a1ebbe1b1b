#include <Eigen/Cholesky>
#include <vector>

#include "optimizers.hpp"

namespace annsph::trainer {

void levenberg_marquardt(const Objective& obj, const Batch& train, Eigen::VectorXd p, const TrainConfig& cfg,
                         TrainingMonitor& mon) {
  Eigen::VectorXd r, r_try, g;
  Eigen::MatrixXd J, JtJ;
  double lambda = cfg.lm_lambda0;
  obj.residuals_and_jacobian(p, train, r, J);
  double cost = r.squaredNorm();
  for (int it = 1;; ++it) {
    // J^T J (~P x P, P ~ 900 for the article's net) as a symmetric rank update: half a GEMM,
    // over the rows that are live (inactive one-sided penalties are rows of zeros)
    std::vector<Eigen::Index> live;
    for (Eigen::Index k = 0; k < J.rows(); ++k)
      if (r[k] != 0 || J.row(k).squaredNorm() > 0) live.push_back(k);
    JtJ.setZero(J.cols(), J.cols());
    if (static_cast<Eigen::Index>(live.size()) < J.rows()) {
      const Eigen::MatrixXd Jl = J(live, Eigen::all);
      JtJ.selfadjointView<Eigen::Lower>().rankUpdate(Jl.transpose());
    } else {
      JtJ.selfadjointView<Eigen::Lower>().rankUpdate(J.transpose());
    }
    JtJ.triangularView<Eigen::StrictlyUpper>() = JtJ.transpose();
    g.noalias() = J.transpose() * r;
    // Marquardt's scaling, floored so that parameters of idle neurons (zero curvature) are
    // still damped instead of taking huge steps.
    const Eigen::VectorXd diag = JtJ.diagonal().array() + 1e-3 * JtJ.diagonal().mean() + 1e-15;
    bool accepted = false;
    for (int tries = 0; tries < 12 && !accepted; ++tries) {
      Eigen::MatrixXd A = JtJ;
      A.diagonal() += lambda * diag;
      const Eigen::LLT<Eigen::MatrixXd> llt(A);  // damped normal matrix is positive definite
      if (llt.info() != Eigen::Success) {
        lambda *= 10;
        continue;
      }
      const Eigen::VectorXd dp = llt.solve(-g);
      const Eigen::VectorXd p_try = p + dp;
      const double c_try = obj.loss(p_try, train);
      if (std::isfinite(c_try) && c_try < cost) {
        p = p_try;
        cost = c_try;
        lambda = std::max(lambda * 0.3, 1e-12);
        accepted = true;
      } else {
        lambda = std::min(lambda * 10, 1e12);
      }
    }
    if (mon.record(it, cost, p) || !accepted) return;
    obj.residuals_and_jacobian(p, train, r, J);
  }
}

}  // namespace annsph::trainer
