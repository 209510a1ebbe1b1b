#include "annsph/eos/ann_table_eos.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace annsph::eos {
namespace {

constexpr int kOut = 3;  // P, T, K
// per node: the values, d/dt, d/ds and d2/dtds of P, T, K, in the cell's units (t, s: rho and E over one spacing)
constexpr int kNode = 4 * kOut;

}  // namespace

AnnTableEos::AnnTableEos(AnnEos eos, int nodes_rho, int nodes_E) : eos_(std::move(eos)), nr_(nodes_rho), ne_(nodes_E) {
  for (int n : {nodes_rho, nodes_E})
    if (n < 2 || n > 1025)
      throw InputError("EOS table: nodes along each axis must be 2 ... 1025, got " + std::to_string(n));
  const Range rb = eos_.rho_box(), eb = eos_.E_box();
  if (!(rb.span() > 0) || !(eb.span() > 0)) throw InputError("EOS table: the training box is empty");
  rho0_ = rb.min, E0_ = eb.min;
  const double drho = rb.span() / (nr_ - 1), dE = eb.span() / (ne_ - 1);
  inv_drho_ = 1 / drho, inv_dE_ = 1 / dE;

  // the net and its analytic derivatives at every node
  const std::size_t nn = static_cast<std::size_t>(nr_) * ne_;
  std::vector<double> rho(nn), E(nn);
  for (int i = 0; i < nr_; ++i)
    for (int j = 0; j < ne_; ++j) {
      // the last node is the box's edge exactly, not the sum of the spacings
      const std::size_t k = static_cast<std::size_t>(i) * ne_ + j;
      rho[k] = i == nr_ - 1 ? rb.max : rb.min + i * drho;
      E[k] = j == ne_ - 1 ? eb.max : eb.min + j * dE;
    }
  std::vector<double> f[kOut], ft[kOut], fs[kOut];
  for (int o = 0; o < kOut; ++o) f[o].resize(nn), ft[o].resize(nn), fs[o].resize(nn);
  {
    const double* x[2] = {rho.data(), E.data()};
    double* y[3] = {f[0].data(), f[1].data(), f[2].data()};
    double* jac[6] = {ft[0].data(), fs[0].data(), ft[1].data(), fs[1].data(), ft[2].data(), fs[2].data()};
    eos_.net().evaluate_batch(static_cast<int>(nn), x, y, jac);
  }
  // the cross derivative: the central difference along E of the analytic d/dt (second order; one-sided second
  // order at the box's edges, and the plain difference with only two nodes)
  const auto fts = [&](int o, int i, int j) {
    const auto at = [&](int jj) { return ft[o][static_cast<std::size_t>(i) * ne_ + jj] * drho; };
    if (ne_ == 2) return at(1) - at(0);
    if (j == 0) return 0.5 * (-3 * at(0) + 4 * at(1) - at(2));
    if (j == ne_ - 1) return 0.5 * (3 * at(j) - 4 * at(j - 1) + at(j - 2));
    return 0.5 * (at(j + 1) - at(j - 1));
  };
  node_.resize(nn * kNode);
  for (int i = 0; i < nr_; ++i)
    for (int j = 0; j < ne_; ++j) {
      const std::size_t k = static_cast<std::size_t>(i) * ne_ + j;
      double* d = node_.data() + k * kNode;
      for (int o = 0; o < kOut; ++o) {
        d[o] = f[o][k];
        d[kOut + o] = ft[o][k] * drho;
        d[2 * kOut + o] = fs[o][k] * dE;
        d[3 * kOut + o] = fts(o, i, j);
      }
    }
}

void AnnTableEos::interpolate(double rho, double E, double& P, double& T, double& K) const {
  const double u = (rho - rho0_) * inv_drho_, v = (E - E0_) * inv_dE_;
  // the box's upper edge belongs to the last cell
  const int i = std::clamp(static_cast<int>(u), 0, nr_ - 2), j = std::clamp(static_cast<int>(v), 0, ne_ - 2);
  const double t = u - i, s = v - j;
  // the cubic Hermite basis in t and s (model.md §7.7): value weights h, slope weights g, at the cell's two ends
  const auto basis = [](double x, double h[2], double g[2]) {
    const double x2 = x * x, x3 = x2 * x;
    h[0] = 2 * x3 - 3 * x2 + 1, h[1] = 3 * x2 - 2 * x3;
    g[0] = x3 - 2 * x2 + x, g[1] = x3 - x2;
  };
  double ht[2], gt[2], hs[2], gs[2];
  basis(t, ht, gt);
  basis(s, hs, gs);
  double out[kOut] = {0, 0, 0};
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      const double* d = node_.data() + (static_cast<std::size_t>(i + a) * ne_ + (j + b)) * kNode;
      const double w[4] = {ht[a] * hs[b], gt[a] * hs[b], ht[a] * gs[b], gt[a] * gs[b]};
      for (int o = 0; o < kOut; ++o)
        out[o] += w[0] * d[o] + w[1] * d[kOut + o] + w[2] * d[2 * kOut + o] + w[3] * d[3 * kOut + o];
    }
  P = out[0], T = out[1], K = out[2];
}

void AnnTableEos::interpolate_clamped(double rho, double E, double& P, double& T, double& K) const {
  const Range rb = eos_.rho_box(), eb = eos_.E_box();
  interpolate(std::clamp(rho, rb.min, rb.max), std::clamp(E, eb.min, eb.max), P, T, K);
}

EosState AnnTableEos::evaluate(double rho, double E, EosDerivatives* d) const {
  const bool in = inside(rho, E);
  if (d || (!in && eos_.policy() != RangePolicy::Clamp)) return eos_.evaluate(rho, E, d);
  EosState st;
  st.in_range = in;
  interpolate_clamped(rho, E, st.P, st.T, st.K);
  return st;
}

long AnnTableEos::evaluate(std::span<const double> rho, std::span<const double> E, const EosBatchOut& out) const {
  if (!out.dP_drho.empty()) return eos_.evaluate(rho, E, out);
  const std::size_t n = rho.size();
  if (E.size() != n || out.P.size() != n || out.T.size() != n || out.K.size() != n ||
      (!out.in_range.empty() && out.in_range.size() != n))
    throw InputError("EOS batch: all arrays must have the same length");
  // "error": the net's batch refuses before it writes anything, naming the first state outside
  if (eos_.policy() == RangePolicy::Error)
    for (std::size_t k = 0; k < n; ++k)
      if (!inside(rho[k], E[k])) return eos_.evaluate(rho, E, out);
  const bool clamp = eos_.policy() == RangePolicy::Clamp;
  long outside = 0;
  std::vector<std::size_t> as_given;  // "warn": states outside, evaluated by the net as given, in one batch
  for (std::size_t k = 0; k < n; ++k) {
    const bool in = inside(rho[k], E[k]);
    if (!out.in_range.empty()) out.in_range[k] = in;
    outside += !in;
    // "clamp": the table at the nearest state of the box, so that P, T, K are continuous across its edge
    if (in || clamp) interpolate_clamped(rho[k], E[k], out.P[k], out.T[k], out.K[k]);
    else as_given.push_back(k);
  }
  if (!as_given.empty()) {
    const std::size_t m = as_given.size();
    std::vector<double> r(m), e(m), P(m), T(m), K(m);
    for (std::size_t q = 0; q < m; ++q) r[q] = rho[as_given[q]], e[q] = E[as_given[q]];
    eos_.evaluate(r, e, {P, T, K});
    for (std::size_t q = 0; q < m; ++q) out.P[as_given[q]] = P[q], out.T[as_given[q]] = T[q], out.K[as_given[q]] = K[q];
  }
  return outside;
}

std::array<double, 3> AnnTableEos::max_error() const {
  // the centre and the four quarter points of every cell: at the centre alone the cross derivative's weights
  // cancel to fourth order, so a wrong f_ts would go unseen there
  constexpr double kAt[5][2] = {{0.5, 0.5}, {0.25, 0.25}, {0.75, 0.25}, {0.25, 0.75}, {0.75, 0.75}};
  const Range rb = eos_.rho_box(), eb = eos_.E_box();
  const double drho = rb.span() / (nr_ - 1), dE = eb.span() / (ne_ - 1);
  const std::size_t nc = static_cast<std::size_t>(nr_ - 1) * (ne_ - 1) * 5;
  std::vector<double> rho(nc), E(nc), y[kOut];
  for (int o = 0; o < kOut; ++o) y[o].resize(nc);
  std::size_t c = 0;
  for (int i = 0; i + 1 < nr_; ++i)
    for (int j = 0; j + 1 < ne_; ++j)
      for (const auto& at : kAt) rho[c] = rb.min + (i + at[0]) * drho, E[c] = eb.min + (j + at[1]) * dE, ++c;
  const double* x[2] = {rho.data(), E.data()};
  double* yp[3] = {y[0].data(), y[1].data(), y[2].data()};
  eos_.net().evaluate_batch(static_cast<int>(nc), x, yp, nullptr);
  std::array<double, 3> lo, hi, err{0, 0, 0};
  lo.fill(INFINITY), hi.fill(-INFINITY);
  for (std::size_t k = 0; k < nc; ++k) {
    double t[kOut];
    interpolate(rho[k], E[k], t[0], t[1], t[2]);
    for (int o = 0; o < kOut; ++o) {
      err[o] = std::max(err[o], std::fabs(t[o] - y[o][k]));
      lo[o] = std::min(lo[o], y[o][k]), hi[o] = std::max(hi[o], y[o][k]);
    }
  }
  for (int o = 0; o < kOut; ++o) err[o] /= hi[o] > lo[o] ? hi[o] - lo[o] : 1.0;
  return err;
}

}  // namespace annsph::eos
