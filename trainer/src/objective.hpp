#pragma once
// The fitting objective in normalised units: the value misfit at the data points plus the
// thermodynamic terms (model.md §7 and the trainer README): consistency of the K output with
// rho (dP/drho)_T of the net's own P, one-sided stability penalties on dP/drho|_E and dT/dE|_rho,
// and the net's Grueneisen parameter (1/rho) dP/dE|_rho against the data's. Every term is a
// set of residuals, loss = |r|^2; values and input derivatives come from the EOS library's
// batched evaluation and their parameter Jacobian from AnnNet::parameter_jacobian, so the fit
// runs the very arithmetic the library's evaluation (and the table the solver samples from it) uses.
// Parameter order is AnnNet::parameters().
#include <Eigen/Core>
#include <array>
#include <vector>

#include "annsph/eos/ann_net.hpp"
#include "train_data.hpp"

namespace annsph::trainer {

enum Term { kValues = 0, kKConsistency, kStability, kGrueneisen, kTermCount };
const char* term_name(int t);

// Where and with what weight the thermodynamic terms act. Points are normalised like Batch::X.
struct PhysicsSpec {
  double w_k = 0, w_stability = 0, w_grueneisen = 0;
  Eigen::MatrixXd collocation;     // 2 x m: K consistency and stability act here and at the data
  Eigen::MatrixXd gamma_points;    // 2 x g
  Eigen::VectorXd gamma_target;    // g, dimensionless
  // physical scales (the normaliser's ranges: inputs unpadded, outputs padded as in the file)
  std::vector<eos::Range> in, out;
  double k_scale = 1;              // Pa: the stability margin is a fraction of it
};

// Margins of the one-sided penalties: rho dP/drho|_E >= kStabilityMargin * k_scale and
// dT/dE|_rho (normalised) >= kStabilityMargin, so a fitted net keeps a little room.
inline constexpr double kStabilityMargin = 0.01;

class Objective {
 public:
  Objective(std::vector<int> sizes, Eigen::VectorXd output_weights, PhysicsSpec physics = {},
            eos::HiddenActivation hidden = eos::HiddenActivation::kLeakyRelu);
  int parameter_count() const { return nparams_; }
  eos::HiddenActivation hidden_activation() const { return hidden_; }
  const std::vector<int>& sizes() const { return sizes_; }
  const PhysicsSpec& physics() const { return phys_; }

  Eigen::MatrixXd predict(const Eigen::VectorXd& p, const Eigen::MatrixXd& X) const;  // NL x n
  // loss = (1/n) sum_s sum_o w_o (z_os - y_os)^2 + the physics terms
  double loss(const Eigen::VectorXd& p, const Batch& b) const;
  std::array<double, kTermCount> term_losses(const Eigen::VectorXd& p, const Batch& b) const;
  double loss_and_gradient(const Eigen::VectorXd& p, const Batch& b, Eigen::VectorXd& grad) const;
  // Residuals (loss = |r|^2) and their exact parameter Jacobian.
  void residuals_and_jacobian(const Eigen::VectorXd& p, const Batch& b, Eigen::VectorXd& r,
                              Eigen::MatrixXd& J) const;
  void residuals(const Eigen::VectorXd& p, const Batch& b, Eigen::VectorXd& r,
                 std::vector<int>* term = nullptr) const;

 private:
  void assemble(const Eigen::VectorXd& p, const Batch& b, Eigen::VectorXd& r, Eigen::MatrixXd* J,
                std::vector<int>* term) const;
  std::vector<int> sizes_;
  Eigen::VectorXd w_;
  PhysicsSpec phys_;
  eos::HiddenActivation hidden_;
  int nparams_ = 0;
};

}  // namespace annsph::trainer
