#include "objective.hpp"

#include <cmath>

#include "annsph/eos/ann_net.hpp"

namespace annsph::trainer {
using Eigen::MatrixXd;
using Eigen::VectorXd;
using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

Objective::Objective(std::vector<int> sizes, VectorXd output_weights) : sizes_(std::move(sizes)), w_(std::move(output_weights)) {
  for (size_t l = 1; l < sizes_.size(); ++l) {
    offset_.push_back(nparams_);
    nparams_ += sizes_[l] * sizes_[l - 1] + sizes_[l];
  }
}

Objective::Forward Objective::forward(const VectorXd& p, const MatrixXd& X) const {
  Forward f;
  f.A.push_back(X);
  const int L = static_cast<int>(sizes_.size()) - 1;
  for (int l = 0; l < L; ++l) {
    const int no = sizes_[l + 1], ni = sizes_[l];
    Eigen::Map<const RowMat> W(p.data() + offset_[l], no, ni);
    Eigen::Map<const VectorXd> b(p.data() + offset_[l] + no * ni, no);
    MatrixXd Z = W * f.A.back();
    Z.colwise() += b;
    MatrixXd A = (l == L - 1) ? MatrixXd((1.0 + (-Z.array()).exp()).inverse())                        // eq. (28)
                              : MatrixXd(Z.array().max(eos::kLeakySlope * Z.array()));                 // eq. (27)
    f.Z.push_back(std::move(Z));
    f.A.push_back(std::move(A));
  }
  return f;
}

MatrixXd Objective::predict(const VectorXd& p, const MatrixXd& X) const { return forward(p, X).A.back(); }

double Objective::loss(const VectorXd& p, const Batch& b) const {
  const MatrixXd D = predict(p, b.X) - b.Y;
  return (w_.asDiagonal() * D.cwiseAbs2()).sum() / b.n();
}

namespace {
MatrixXd activation_slope(const MatrixXd& Z, const MatrixXd& A, bool last) {
  if (last) return (A.array() * (1.0 - A.array())).matrix();
  return (Z.array() >= 0).select(MatrixXd::Ones(Z.rows(), Z.cols()), eos::kLeakySlope);
}
}  // namespace

double Objective::loss_and_gradient(const VectorXd& p, const Batch& b, VectorXd& grad) const {
  const Forward f = forward(p, b.X);
  const int L = static_cast<int>(sizes_.size()) - 1;
  const MatrixXd D = f.A.back() - b.Y;
  const double n = static_cast<double>(b.n());
  grad.setZero(nparams_);
  MatrixXd delta = ((2.0 / n) * (w_.asDiagonal() * D)).cwiseProduct(activation_slope(f.Z[L - 1], f.A[L], true));
  for (int l = L - 1; l >= 0; --l) {
    const int no = sizes_[l + 1], ni = sizes_[l];
    Eigen::Map<RowMat> gW(grad.data() + offset_[l], no, ni);
    Eigen::Map<VectorXd> gb(grad.data() + offset_[l] + no * ni, no);
    gW.noalias() = delta * f.A[l].transpose();
    gb = delta.rowwise().sum();
    if (l > 0) {
      Eigen::Map<const RowMat> W(p.data() + offset_[l], no, ni);
      delta = (W.transpose() * delta).cwiseProduct(activation_slope(f.Z[l - 1], f.A[l], false));
    }
  }
  return (w_.asDiagonal() * D.cwiseAbs2()).sum() / n;
}

void Objective::residuals_and_jacobian(const VectorXd& p, const Batch& b, VectorXd& r, MatrixXd& J) const {
  const Forward f = forward(p, b.X);
  const int L = static_cast<int>(sizes_.size()) - 1, NL = sizes_.back();
  const long n = b.n();
  const MatrixXd D = f.A.back() - b.Y;
  r.resize(NL * n);
  J.resize(NL * n, nparams_);
  const MatrixXd slopeL = activation_slope(f.Z[L - 1], f.A[L], true);
  for (int o = 0; o < NL; ++o) {
    const double s = std::sqrt(w_[o] / n);
    for (long k = 0; k < n; ++k) r[o * n + k] = s * D(o, k);
    // backpropagate the residual of output o for every sample at once: delta holds, per
    // sample (column), d r_(o,s) / d Z of the current layer
    MatrixXd delta = MatrixXd::Zero(NL, n);
    delta.row(o) = s * slopeL.row(o);
    for (int l = L - 1; l >= 0; --l) {
      const int no = sizes_[l + 1], ni = sizes_[l];
      const MatrixXd& A = f.A[l];
      for (long k = 0; k < n; ++k) {
        auto row = J.row(o * n + k);
        for (int a = 0; a < no; ++a) {
          const double d = delta(a, k);
          for (int m = 0; m < ni; ++m) row[offset_[l] + a * ni + m] = d * A(m, k);
          row[offset_[l] + no * ni + a] = d;
        }
      }
      if (l > 0) {
        Eigen::Map<const RowMat> W(p.data() + offset_[l], no, ni);
        delta = (W.transpose() * delta).cwiseProduct(activation_slope(f.Z[l - 1], f.A[l], false));
      }
    }
  }
}

}  // namespace annsph::trainer
