#include <gtest/gtest.h>

#include <random>

#include "annsph/eos/net_init.hpp"
#include "objective.hpp"
#include "test_nets.hpp"

using namespace annsph;
using namespace annsph::trainer;

namespace {
Batch random_batch(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto u = [&] { return (rng() >> 11) * 0x1.0p-53; };
  Batch b;
  b.X.resize(2, n);
  b.Y.resize(3, n);
  for (int s = 0; s < n; ++s) {
    b.X(0, s) = u(), b.X(1, s) = u();
    for (int o = 0; o < 3; ++o) b.Y(o, s) = 0.1 + 0.8 * u();
  }
  return b;
}
}  // namespace

TEST(Objective, PredictionIsTheEosLibraryEvaluation) {
  const auto net = test::random_eos_net(3);
  const Objective obj(net.sizes(), Eigen::Vector3d(1, 1, 1));
  const Batch b = random_batch(50, 1);
  const Eigen::MatrixXd Z = obj.predict(net.parameters(), b.X);
  for (int s = 0; s < 50; ++s) {
    double x[2], y[3];
    for (int i = 0; i < 2; ++i) x[i] = net.input_ranges()[i].min + b.X(i, s) * net.input_ranges()[i].span();
    net.evaluate(x, y);
    for (int o = 0; o < 3; ++o)
      EXPECT_NEAR(y[o], net.output_ranges()[o].min + Z(o, s) * net.output_ranges()[o].span(),
                  1e-12 * net.output_ranges()[o].span());
  }
}

TEST(Objective, GradientAndJacobianMatchFiniteDifferences) {
  const auto net = test::random_eos_net(5, {2, 6, 5, 3});
  const Objective obj(net.sizes(), Eigen::Vector3d(1.0, 0.5, 2.0));
  const Batch b = random_batch(20, 2);
  Eigen::VectorXd p = net.parameters(), g, r;
  Eigen::MatrixXd J;
  const double l = obj.loss_and_gradient(p, b, g);
  obj.residuals_and_jacobian(p, b, r, J);
  EXPECT_NEAR(r.squaredNorm(), l, 1e-14);
  EXPECT_NEAR(l, obj.loss(p, b), 1e-15);
  const Eigen::VectorXd gJ = 2 * J.transpose() * r;
  for (int k = 0; k < p.size(); ++k) {
    Eigen::VectorXd pp = p, pm = p;
    const double h = 1e-6;
    pp[k] += h;
    pm[k] -= h;
    const double fd = (obj.loss(pp, b) - obj.loss(pm, b)) / (2 * h);
    EXPECT_NEAR(g[k], fd, 1e-7 + 1e-5 * std::fabs(fd)) << "parameter " << k;
    EXPECT_NEAR(gJ[k], g[k], 1e-12 + 1e-9 * std::fabs(g[k])) << "parameter " << k;
  }
}
