#pragma once
// A fully connected feed-forward net of any layer sizes as model.md §7 defines it:
// Leaky ReLU (slope 0.01) hidden layers, sigmoid output layer, min-max normalisation of
// inputs and outputs (model.md eqs. (25)-(27)); opt-in, a smooth hidden activation with the same
// asymptotic slopes (model.md eq. (26s), §11 D11), which the EOS file marks (model.md §7.4). Value type: copyable, immutable once built except through
// parameters(), which the trainer uses; the trainer, eos-query and the solver all evaluate
// through this one class, so they can never disagree.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "annsph/common/aligned_allocator.hpp"

namespace annsph::eos {

inline constexpr double kLeakySlope = 0.01;

// The hidden layers' transfer function. kLeakyRelu is the article's eq. (26); kLeakySoftplus is
// f(z) = a z + (1 - a) (ln(1 + e^z) - ln 2), a = kLeakySlope (model.md eq. (26s)): slopes a and 1
// far below and above 0 like eq. (26), f(0) = 0, but with continuous derivatives of every order, so
// dP/drho and dP/dE do not jump between linear regions.
enum class HiddenActivation { kLeakyRelu, kLeakySoftplus };
// The names used by the EOS file's marker and the trainer's config ("leaky_relu", "leaky_softplus").
const char* hidden_activation_name(HiddenActivation a);
// false if `name` is not one of them.
bool hidden_activation_from_name(const std::string& name, HiddenActivation& out);

struct Range {
  double min = 0, max = 1;
  double span() const { return max - min; }
  bool contains(double x) const { return x >= min && x <= max; }
};

class AnnNet {
 public:
  // sizes = N1..NL (input layer included, so sizes.size() == L >= 2).
  // weights[j] is N(j+2) x N(j+1) (row k = neuron k's incoming weights, as in the file);
  // biases[j] has N(j+2) entries. Throws InputError on inconsistent shapes or ranges.
  AnnNet(std::vector<int> sizes, std::vector<Eigen::MatrixXd> weights,
         std::vector<Eigen::VectorXd> biases, std::vector<Range> input_ranges,
         std::vector<Range> output_ranges, HiddenActivation hidden = HiddenActivation::kLeakyRelu);

  // All weights and biases zero, ranges [0,1]: a shape for the trainer to fill.
  static AnnNet zeros(const std::vector<int>& sizes, HiddenActivation hidden = HiddenActivation::kLeakyRelu);

  HiddenActivation hidden_activation() const { return hidden_; }
  void set_hidden_activation(HiddenActivation a) { hidden_ = a; }

  int layers() const { return static_cast<int>(sizes_.size()); }
  const std::vector<int>& sizes() const { return sizes_; }
  int inputs() const { return sizes_.front(); }
  int outputs() const { return sizes_.back(); }
  int parameter_count() const;
  int max_width() const { return max_width_; }

  const Eigen::MatrixXd& weights(int j) const { return weights_[j]; }  // j = 0..L-2
  const Eigen::VectorXd& biases(int j) const { return biases_[j]; }
  const std::vector<Range>& input_ranges() const { return in_range_; }
  const std::vector<Range>& output_ranges() const { return out_range_; }

  // Flat parameter vector (per layer: weights row-major, then biases) for optimisers.
  Eigen::VectorXd parameters() const;
  void set_parameters(const Eigen::VectorXd& p);
  void set_ranges(std::vector<Range> input_ranges, std::vector<Range> output_ranges);

  // One state, physical units. jac (optional) receives d y_o / d x_i, row-major NL x N1.
  void evaluate(const double* x, double* y, double* jac = nullptr) const;

  // Many states, structure of arrays: x[i] points at n values of input i, y[o] at n values of
  // output o; jac (optional) holds NL*N1 pointers, jac[o*N1+i] -> n values of d y_o/d x_i.
  void evaluate_batch(int n, const double* const* x, double* const* y,
                      double* const* jac = nullptr) const;

  // Rows per state of the parameter derivatives (order of parameters()) of the outputs and of
  // their input Jacobian, in evaluate_batch's units: what a fit needs for residuals built from
  // values and derivatives (Levenberg-Marquardt, gradients). Q = NL*(1+N1) rows per state s:
  // row s*Q + o is d y_o/dp, row s*Q + NL + o*N1 + i is d(dy_o/dx_i)/dp. G is row-major,
  // n*Q x parameter_count(). y and jac as evaluate_batch (both required).
  int jacobian_rows_per_state() const { return outputs() * (1 + inputs()); }
  void parameter_jacobian(int n, const double* const* x, double* const* y, double* const* jac, double* G) const;

 private:
  void rebuild_packed();
  std::vector<int> sizes_;
  std::vector<Eigen::MatrixXd> weights_;
  std::vector<Eigen::VectorXd> biases_;
  std::vector<Range> in_range_, out_range_;
  std::vector<std::vector<double>> packed_rows_;  // row-major copies for the batched kernel
  // The scalar kernel's copy of each layer on a cache-line boundary: its biases, padded to a
  // multiple of 8, then its weights column-major, so a layer of 8, 16 or 32 neurons loads whole
  // lines (bias_stride(nout) doubles before the weights, ann_net.cpp).
  std::vector<AlignedDoubles> packed_cols_;
  int max_width_ = 0;
  HiddenActivation hidden_ = HiddenActivation::kLeakyRelu;
};

}  // namespace annsph::eos
