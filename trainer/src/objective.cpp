#include "objective.hpp"

#include <cmath>

namespace annsph::trainer {
using Eigen::MatrixXd;
using Eigen::VectorXd;

const char* term_name(int t) {
  static const char* n[kTermCount] = {"values", "k_consistency", "stability", "grueneisen"};
  return n[t];
}

namespace {
constexpr int kQ = 9;  // per state: P, T, K, then dP/drho, dP/dE, dT/drho, dT/dE, dK/drho, dK/dE
enum { yP = 0, yT, yK, jPr, jPE, jTr, jTE };

// The net with unit ranges: it maps normalised inputs to normalised outputs.
eos::AnnNet unit_net(const std::vector<int>& sizes, const VectorXd& p, eos::HiddenActivation hidden) {
  eos::AnnNet net = eos::AnnNet::zeros(sizes, hidden);
  net.set_parameters(p);
  return net;
}

// Values, input derivatives and (optionally) their parameter Jacobian at the columns of X.
struct Eval {
  long n = 0;
  std::vector<double> q;  // kQ x n, quantity-major
  std::vector<double> G;  // n*kQ x P row-major
  double at(int k, long s) const { return q[static_cast<size_t>(k) * n + s]; }
};
Eval evaluate(const eos::AnnNet& net, const MatrixXd& X, bool jacobian) {
  Eval e;
  e.n = X.cols();
  e.q.assign(static_cast<size_t>(kQ) * e.n, 0.0);
  if (e.n == 0) return e;
  const Eigen::Matrix<double, 2, Eigen::Dynamic, Eigen::RowMajor> Xr = X;
  const double* xp[2] = {Xr.data(), Xr.data() + e.n};
  double* yp[3];
  double* jp[6];
  for (int k = 0; k < 3; ++k) yp[k] = e.q.data() + static_cast<size_t>(k) * e.n;
  for (int k = 0; k < 6; ++k) jp[k] = e.q.data() + static_cast<size_t>(3 + k) * e.n;
  if (jacobian) {
    e.G.resize(static_cast<size_t>(e.n) * kQ * net.parameter_count());
    net.parameter_jacobian(static_cast<int>(e.n), xp, yp, jp, e.G.data());
  } else {
    net.evaluate_batch(static_cast<int>(e.n), xp, yp, jp);
  }
  return e;
}

struct Res {
  double r = 0;
  double d[kQ] = {};  // dr / d quantity
  bool live = true;   // false: an inactive one-sided penalty or an undefined point (row of zeros)
};
}  // namespace

Objective::Objective(std::vector<int> sizes, VectorXd output_weights, PhysicsSpec physics,
                     eos::HiddenActivation hidden)
    : sizes_(std::move(sizes)), w_(std::move(output_weights)), phys_(std::move(physics)), hidden_(hidden) {
  for (size_t l = 1; l < sizes_.size(); ++l) nparams_ += sizes_[l] * sizes_[l - 1] + sizes_[l];
  if (phys_.in.empty()) phys_.in.assign(2, eos::Range{0, 1});
  if (phys_.out.empty()) phys_.out.assign(3, eos::Range{0, 1});
}

MatrixXd Objective::predict(const VectorXd& p, const MatrixXd& X) const {
  const Eval e = evaluate(unit_net(sizes_, p, hidden_), X, false);
  MatrixXd Z(3, e.n);
  for (int o = 0; o < 3; ++o)
    for (long s = 0; s < e.n; ++s) Z(o, s) = e.at(o, s);
  return Z;
}

// Residual rows in a fixed order: values (3 per data point), K consistency and stability at the
// data points then at the collocation points, Grueneisen at its points. Inactive rows stay in
// place as zeros so that the layout never depends on p.
void Objective::assemble(const VectorXd& p, const Batch& b, VectorXd& r, MatrixXd* J, std::vector<int>* term) const {
  const eos::AnnNet net = unit_net(sizes_, p, hidden_);
  const bool with_k = phys_.w_k > 0, with_s = phys_.w_stability > 0, with_g = phys_.w_grueneisen > 0 && phys_.gamma_points.cols() > 0;
  const long n = b.n(), m = (with_k || with_s) ? phys_.collocation.cols() : 0, g = with_g ? phys_.gamma_points.cols() : 0;
  const long nk = (with_k || with_s) ? n + m : 0;
  const long rows = 3 * n + (with_k ? nk : 0) + (with_s ? 2 * nk : 0) + g;
  r.setZero(rows);
  if (J) J->setZero(rows, nparams_);
  if (term) term->assign(rows, 0);
  const double sr = phys_.in[0].span(), sE = phys_.in[1].span();
  const double sP = phys_.out[0].span(), sK = phys_.out[2].span();
  auto rho_of = [&](double u) { return phys_.in[0].min + u * sr; };

  long row = 0;
  auto emit = [&](const Eval& e, long s, const Res& res, int t) {
    if (term) (*term)[row] = t;
    if (res.live) {
      r[row] = res.r;
      if (J) {
        auto Jr = J->row(row);
        const long P = nparams_;
        for (int k = 0; k < kQ; ++k)
          if (res.d[k] != 0)
            Jr += res.d[k] * Eigen::Map<const Eigen::RowVectorXd>(e.G.data() + (static_cast<size_t>(s) * kQ + k) * P, P);
      }
    }
    ++row;
  };

  const Eval ed = evaluate(net, b.X, J != nullptr);
  for (int o = 0; o < 3; ++o) {
    const double c = std::sqrt(w_[o] / std::max<long>(n, 1));
    for (long s = 0; s < n; ++s) {
      Res res;
      res.r = c * (ed.at(o, s) - b.Y(o, s));
      res.d[o] = c;
      emit(ed, s, res, kValues);
    }
  }
  if (nk > 0) {
    const Eval ec = evaluate(net, phys_.collocation, J != nullptr);
    auto each_point = [&](auto fn) {
      for (long s = 0; s < n; ++s) fn(ed, s, b.X(0, s));
      for (long s = 0; s < m; ++s) fn(ec, s, phys_.collocation(0, s));
    };
    if (with_k) {
      // K_T = rho (dP/drho)_T = rho sP/sr (J_Pr - J_PE J_Tr / J_TE); r = c (1 - K_T / K_net)
      const double c = std::sqrt(phys_.w_k / nk);
      each_point([&](const Eval& e, long s, double u) {
        Res res;
        const double a = rho_of(u) * sP / sr;
        const double Pr = e.at(jPr, s), PE = e.at(jPE, s), Tr = e.at(jTr, s), TE = e.at(jTE, s);
        const double Kn = phys_.out[2].min + e.at(yK, s) * sK;
        if (!(TE > 1e-6) || !(Kn > 0)) {
          res.live = false;  // T not invertible at fixed rho here: the stability term acts
        } else {
          const double KT = a * (Pr - PE * Tr / TE);
          res.r = c * (1 - KT / Kn);
          res.d[yK] = c * KT * sK / (Kn * Kn);
          res.d[jPr] = -c * a / Kn;
          res.d[jPE] = c * a * Tr / (TE * Kn);
          res.d[jTr] = c * a * PE / (TE * Kn);
          res.d[jTE] = -c * a * PE * Tr / (TE * TE * Kn);
        }
        emit(e, s, res, kKConsistency);
      });
    }
    if (with_s) {
      const double c = std::sqrt(phys_.w_stability / nk);
      each_point([&](const Eval& e, long s, double u) {
        // rho dP/drho|_E in units of k_scale must exceed the margin
        const double a = rho_of(u) * sP / sr / phys_.k_scale;
        Res res;
        const double v = kStabilityMargin - a * e.at(jPr, s);
        res.live = v > 0;
        res.r = c * v;
        res.d[jPr] = -c * a;
        emit(e, s, res, kStability);
      });
      each_point([&](const Eval& e, long s, double) {
        Res res;
        const double v = kStabilityMargin - e.at(jTE, s);
        res.live = v > 0;
        res.r = c * v;
        res.d[jTE] = -c;
        emit(e, s, res, kStability);
      });
    }
  }
  if (g > 0) {
    const Eval eg = evaluate(net, phys_.gamma_points, J != nullptr);
    const double c = std::sqrt(phys_.w_grueneisen / g);
    for (long s = 0; s < g; ++s) {
      // Gamma_net = (1/rho) dP/dE|_rho = sP / (sE rho) J_PE, relative to the data's
      const double G = phys_.gamma_target[s], den = std::max(std::fabs(G), 0.5);
      const double a = sP / (sE * rho_of(phys_.gamma_points(0, s))) / den;
      Res res;
      res.r = c * (a * eg.at(jPE, s) - G / den);
      res.d[jPE] = c * a;
      emit(eg, s, res, kGrueneisen);
    }
  }
}

void Objective::residuals(const VectorXd& p, const Batch& b, VectorXd& r, std::vector<int>* term) const {
  assemble(p, b, r, nullptr, term);
}

void Objective::residuals_and_jacobian(const VectorXd& p, const Batch& b, VectorXd& r, MatrixXd& J) const {
  assemble(p, b, r, &J, nullptr);
}

double Objective::loss(const VectorXd& p, const Batch& b) const {
  VectorXd r;
  residuals(p, b, r);
  return r.squaredNorm();
}

std::array<double, kTermCount> Objective::term_losses(const VectorXd& p, const Batch& b) const {
  VectorXd r;
  std::vector<int> t;
  residuals(p, b, r, &t);
  std::array<double, kTermCount> l{};
  for (long k = 0; k < r.size(); ++k) l[t[k]] += r[k] * r[k];
  return l;
}

double Objective::loss_and_gradient(const VectorXd& p, const Batch& b, VectorXd& grad) const {
  VectorXd r;
  MatrixXd J;
  residuals_and_jacobian(p, b, r, J);
  grad = 2.0 * J.transpose() * r;
  return r.squaredNorm();
}

}  // namespace annsph::trainer
