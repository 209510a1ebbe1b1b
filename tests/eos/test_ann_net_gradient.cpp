#include <gtest/gtest.h>

#include <random>

#include "test_nets.hpp"

using namespace annsph;
using namespace annsph::test;

namespace {
// values and input Jacobian of one state, physical units: y[0..NL), then jac row-major
std::vector<double> quantities(const eos::AnnNet& net, const double* x) {
  std::vector<double> q(net.jacobian_rows_per_state());
  net.evaluate(x, q.data(), q.data() + net.outputs());
  return q;
}
}  // namespace

TEST(AnnNetParameterJacobian, MatchesFiniteDifferencesOfValuesAndInputDerivatives) {
  for (const std::vector<int>& sizes : {std::vector<int>{2, 6, 5, 3}, std::vector<int>{2, 16, 16, 16, 16, 3}}) {
    const eos::AnnNet net = random_eos_net(11, sizes);
    const int n = 70, Q = net.jacobian_rows_per_state(), P = net.parameter_count();  // 70: more than one block
    std::mt19937_64 rng(4);
    std::vector<std::vector<double>> x(2, std::vector<double>(n));
    for (int i = 0; i < 2; ++i)
      for (int s = 0; s < n; ++s)
        x[i][s] = net.input_ranges()[i].min + net.input_ranges()[i].span() * ((rng() >> 11) * 0x1.0p-53);
    std::vector<std::vector<double>> y(3, std::vector<double>(n)), jac(6, std::vector<double>(n));
    const double* xp[2] = {x[0].data(), x[1].data()};
    double* yp[3];
    double* jp[6];
    for (int o = 0; o < 3; ++o) yp[o] = y[o].data();
    for (int k = 0; k < 6; ++k) jp[k] = jac[k].data();
    std::vector<double> G(static_cast<size_t>(n) * Q * P);
    net.parameter_jacobian(n, xp, yp, jp, G.data());
    const Eigen::VectorXd p0 = net.parameters();
    for (int s : {0, 33, 69}) {
      const double xs[2] = {x[0][s], x[1][s]};
      const std::vector<double> q0 = quantities(net, xs);
      for (int o = 0; o < 3; ++o) EXPECT_NEAR(y[o][s], q0[o], 1e-12 * net.output_ranges()[o].span());
      for (int k = 0; k < 6; ++k) EXPECT_NEAR(jac[k][s], q0[3 + k], 1e-9 * std::fabs(q0[3 + k]) + 1e-6);
      for (int p = 0; p < P; ++p) {
        const double h = 1e-6;
        eos::AnnNet np = net, nm = net;
        Eigen::VectorXd pp = p0, pm = p0;
        pp[p] += h, pm[p] -= h;
        np.set_parameters(pp), nm.set_parameters(pm);
        const std::vector<double> qp = quantities(np, xs), qm = quantities(nm, xs);
        for (int q = 0; q < Q; ++q) {
          const double fd = (qp[q] - qm[q]) / (2 * h);
          const double an = G[(static_cast<size_t>(s) * Q + q) * P + p];
          // Leaky ReLU kinks: a finite difference straddling one is not a derivative; skip those
          const double fd2 = (qp[q] - q0[q]) / h, fd3 = (q0[q] - qm[q]) / h;
          if (std::fabs(fd2 - fd3) > 1e-4 * (std::fabs(fd) + 1e-9 * std::fabs(q0[q]) + 1)) continue;
          EXPECT_NEAR(an, fd, 1e-5 * std::fabs(fd) + 1e-7 * (std::fabs(q0[q]) + 1))
              << "sizes " << sizes.size() << " state " << s << " quantity " << q << " parameter " << p;
        }
      }
    }
  }
}
