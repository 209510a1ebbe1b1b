#include <gtest/gtest.h>

#include "test_nets.hpp"

using namespace annsph;
using namespace annsph::test;

namespace {
std::vector<std::vector<double>> sample_states(int n, std::uint64_t seed, const eos::AnnNet& net) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<double>> x(net.inputs(), std::vector<double>(n));
  for (int i = 0; i < net.inputs(); ++i)
    for (int s = 0; s < n; ++s) {
      const auto r = net.input_ranges()[i];
      // include states 10% outside the box: the net must evaluate them the same way
      x[i][s] = r.min - 0.1 * r.span() + 1.2 * r.span() * ((rng() >> 11) * 0x1.0p-53);
    }
  return x;
}
}  // namespace

class NetShapes : public ::testing::TestWithParam<std::vector<int>> {};

TEST_P(NetShapes, ScalarAndBatchedMatchIndependentEvaluation) {
  const auto net = random_eos_net(7, GetParam());
  const int n = 1000;  // not a multiple of the batch block
  const auto x = sample_states(n, 3, net);
  const auto yb = evaluate_columns(net, x);
  double worst = 0;
  for (int s = 0; s < n; ++s) {
    std::vector<double> xs(net.inputs()), ys(net.outputs());
    for (int i = 0; i < net.inputs(); ++i) xs[i] = x[i][s];
    net.evaluate(xs.data(), ys.data());
    const auto ref = reference_eval(net, xs);
    for (int o = 0; o < net.outputs(); ++o) {
      const double scale = net.output_ranges()[o].span();  // relative to the output's range
      worst = std::max({worst, std::fabs(ys[o] - (double)ref[o]) / scale, std::fabs(yb[o][s] - (double)ref[o]) / scale});
    }
  }
  EXPECT_LT(worst, 1e-12);
}

TEST_P(NetShapes, DerivativesMatchFiniteDifferencesScalarAndBatched) {
  const auto net = random_eos_net(11, GetParam());
  const int n = 130, n1 = net.inputs(), nL = net.outputs();
  const auto x = sample_states(n, 5, net);
  std::vector<std::vector<double>> y(nL, std::vector<double>(n)), jb(nL * n1, std::vector<double>(n));
  std::vector<const double*> xp;
  std::vector<double*> yp, jp;
  for (auto& v : x) xp.push_back(v.data());
  for (auto& v : y) yp.push_back(v.data());
  for (auto& v : jb) jp.push_back(v.data());
  net.evaluate_batch(n, xp.data(), yp.data(), jp.data());
  for (int s = 0; s < n; ++s) {
    std::vector<double> xs(n1), ys(nL), jac(nL * n1);
    for (int i = 0; i < n1; ++i) xs[i] = x[i][s];
    net.evaluate(xs.data(), ys.data(), jac.data());
    for (int i = 0; i < n1; ++i) {
      const double h = 1e-6 * net.input_ranges()[i].span();
      auto xp1 = xs, xm1 = xs;
      xp1[i] += h;
      xm1[i] -= h;
      const auto fp = reference_eval(net, xp1), fm = reference_eval(net, xm1);
      for (int o = 0; o < nL; ++o) {
        const double fd = (double)((fp[o] - fm[o]) / (2 * h));
        const double scale = net.output_ranges()[o].span() / net.input_ranges()[i].span();
        // Leaky ReLU kinks make FD wrong only if one lies within h: rare, tolerated loosely.
        EXPECT_NEAR(jac[o * n1 + i], fd, 1e-5 * scale * 10) << "state " << s << " d y" << o << "/d x" << i;
        EXPECT_NEAR(jb[o * n1 + i][s], jac[o * n1 + i], 1e-12 * scale);
        EXPECT_NEAR(y[o][s], ys[o], 1e-12 * net.output_ranges()[o].span());
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Shapes, NetShapes,
                         ::testing::Values(std::vector<int>{2, 16, 16, 16, 16, 3}, std::vector<int>{2, 5, 3},
                                           std::vector<int>{2, 64, 3}, std::vector<int>{3, 7, 9, 2},
                                           std::vector<int>{2, 40, 40, 3}));

TEST(AnnNet, KnownFunctionAndItsExactDerivatives) {
  const KnownNet k;
  const auto net = k.net();
  for (double rho : {7000.0, 7890.5, 8930.0, 10000.0})
    for (double E : {-2e5, 0.0, 3.3e5, 1.5e6}) {
      double x[2] = {rho, E}, y[3], j[6];
      net.evaluate(x, y, j);
      for (int o = 0; o < 3; ++o) {
        EXPECT_LT(rel(y[o], k.value(o, rho, E)), 1e-14);
        for (int i = 0; i < 2; ++i) EXPECT_LT(rel(j[o * 2 + i], k.deriv(o, i, rho, E)), 1e-12);
      }
    }
}

TEST(AnnNet, ParametersRoundTripAndShapeChecks) {
  auto net = random_eos_net(3);
  EXPECT_EQ(net.parameter_count(), 2 * 16 + 16 + 3 * (16 * 16 + 16) + 16 * 3 + 3);
  const Eigen::VectorXd p = net.parameters();
  auto other = eos::AnnNet::zeros(net.sizes());
  other.set_ranges(net.input_ranges(), net.output_ranges());
  other.set_parameters(p);
  double x[2] = {8000, 1e5}, y1[3], y2[3];
  net.evaluate(x, y1);
  other.evaluate(x, y2);
  for (int o = 0; o < 3; ++o) EXPECT_EQ(y1[o], y2[o]);
  EXPECT_THROW(eos::AnnNet({2, 3}, {Eigen::MatrixXd::Zero(2, 2)}, {Eigen::VectorXd::Zero(3)}, eos_inputs(), eos_outputs()),
               InputError);
  EXPECT_THROW(other.set_ranges({{1, 1}, {0, 1}}, eos_outputs()), InputError);
}
