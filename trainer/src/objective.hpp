#pragma once
// The fitting objective in normalised units and its derivatives by backpropagation over the
// whole batch as matrix products (Eigen). Parameter order is AnnNet::parameters(): per layer,
// weights row-major then biases, so a vector from here drops straight into the EOS net.
#include <Eigen/Core>
#include <vector>

#include "train_data.hpp"

namespace annsph::trainer {

class Objective {
 public:
  Objective(std::vector<int> sizes, Eigen::VectorXd output_weights);
  int parameter_count() const { return nparams_; }
  const std::vector<int>& sizes() const { return sizes_; }

  Eigen::MatrixXd predict(const Eigen::VectorXd& p, const Eigen::MatrixXd& X) const;  // NL x n
  // loss = (1/n) sum_s sum_o w_o (z_os - y_os)^2
  double loss(const Eigen::VectorXd& p, const Batch& b) const;
  double loss_and_gradient(const Eigen::VectorXd& p, const Batch& b, Eigen::VectorXd& grad) const;
  // Residuals r_(o,s) = sqrt(w_o / n) (z_os - y_os), ordered o-major, and their Jacobian (NL*n x P):
  // loss = |r|^2.
  void residuals_and_jacobian(const Eigen::VectorXd& p, const Batch& b, Eigen::VectorXd& r,
                              Eigen::MatrixXd& J) const;

 private:
  struct Forward {
    std::vector<Eigen::MatrixXd> A, Z;  // A[0] = X; Z[l] pre-activation of layer l+1
  };
  Forward forward(const Eigen::VectorXd& p, const Eigen::MatrixXd& X) const;
  std::vector<int> sizes_;
  Eigen::VectorXd w_;
  std::vector<int> offset_;  // start of each layer's block in p
  int nparams_ = 0;
};

}  // namespace annsph::trainer
