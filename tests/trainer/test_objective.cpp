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

namespace {
// A physics spec over random states with physical scales like copper's, so that every term has
// live rows (a random net has folds and negative slopes of T somewhere).
PhysicsSpec random_physics(int m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto u = [&] { return (rng() >> 11) * 0x1.0p-53; };
  PhysicsSpec ps;
  ps.w_k = 0.7, ps.w_stability = 3, ps.w_grueneisen = 0.4;
  ps.collocation.resize(2, m);
  ps.gamma_points.resize(2, m);
  ps.gamma_target.resize(m);
  for (int s = 0; s < m; ++s) {
    ps.collocation(0, s) = u(), ps.collocation(1, s) = u();
    ps.gamma_points(0, s) = u(), ps.gamma_points(1, s) = u();
    ps.gamma_target[s] = 1.5 + u();
  }
  ps.in = test::eos_inputs();
  ps.out = test::eos_outputs();
  ps.k_scale = 5e11;
  return ps;
}
}  // namespace

class ObjectiveActivation : public ::testing::TestWithParam<eos::HiddenActivation> {};

TEST_P(ObjectiveActivation, PhysicsResidualsAndTheirJacobianMatchFiniteDifferences) {
  PhysicsSpec ps = random_physics(40, 3);
  ps.k_scale = 1e15;  // margin far above this net's slopes: every dP/drho penalty row is active
  const Objective obj({2, 8, 8, 3}, Eigen::Vector3d(1.0, 0.5, 2.0), ps, GetParam());
  const Batch b = random_batch(30, 4);
  // the first seed from 7 on whose random net has dT/dE > 0 at a few points (the K rows are
  // live only there): a net with T falling in E everywhere would leave that term untested
  Eigen::VectorXd r, r0, p;
  Eigen::MatrixXd J;
  std::vector<int> term;
  for (std::uint64_t seed = 7; seed < 40; ++seed) {
    p = test::random_eos_net(seed, {2, 8, 8, 3}, GetParam()).parameters();
    obj.residuals(p, b, r0, &term);
    long k_live = 0;
    for (long k = 0; k < r0.size(); ++k) k_live += term[k] == kKConsistency && r0[k] != 0;
    if (k_live > 10) break;
  }
  obj.residuals_and_jacobian(p, b, r, J);
  obj.residuals(p, b, r0, &term);
  ASSERT_EQ(r.size(), r0.size());
  EXPECT_LT((r - r0).cwiseAbs().maxCoeff(), 1e-15);
  const auto losses = obj.term_losses(p, b);
  EXPECT_NEAR(losses[kValues] + losses[kKConsistency] + losses[kStability] + losses[kGrueneisen], r.squaredNorm(),
              1e-12 * r.squaredNorm());
  int live[kTermCount] = {};
  for (long k = 0; k < r.size(); ++k) live[term[k]] += r[k] != 0;
  for (int t = 0; t < kTermCount; ++t) EXPECT_GT(live[t], 3) << term_name(t) << " has too few active rows to test";
  int checked[kTermCount] = {};
  const double h = 1e-6;
  for (int k = 0; k < p.size(); ++k) {
    Eigen::VectorXd pp = p, pm = p, rp, rm;
    pp[k] += h, pm[k] -= h;
    obj.residuals(pp, b, rp);
    obj.residuals(pm, b, rm);
    for (long row = 0; row < r.size(); ++row) {
      // one-sided penalties switching on or off, and Leaky ReLU kinks, inside the step: not a derivative
      const double fwd = (rp[row] - r[row]) / h, bwd = (r[row] - rm[row]) / h;
      if (std::fabs(fwd - bwd) > 1e-4 * (std::fabs(fwd) + std::fabs(bwd)) + 1e-9) continue;
      if ((rp[row] == 0) != (r[row] == 0) || (rm[row] == 0) != (r[row] == 0)) continue;
      const double fd = (rp[row] - rm[row]) / (2 * h);
      EXPECT_NEAR(J(row, k), fd, 1e-6 * std::fabs(fd) + 1e-8) << term_name(term[row]) << " row " << row << " parameter " << k;
      checked[term[row]] += fd != 0;
    }
  }
  for (int t = 0; t < kTermCount; ++t) EXPECT_GT(checked[t], 20) << term_name(t);
}

INSTANTIATE_TEST_SUITE_P(Hidden, ObjectiveActivation,
                         ::testing::Values(eos::HiddenActivation::kLeakyRelu, eos::HiddenActivation::kLeakySoftplus),
                         [](const auto& info) { return std::string(eos::hidden_activation_name(info.param)); });

TEST(Objective, StabilityPenaltyIsOneSided) {
  const auto net = test::random_eos_net(9, {2, 8, 8, 3});
  PhysicsSpec ps = random_physics(60, 5);
  ps.w_k = ps.w_grueneisen = 0;
  const Objective obj(net.sizes(), Eigen::Vector3d(1, 1, 1), ps);
  const Batch b = random_batch(10, 6);
  Eigen::VectorXd r;
  std::vector<int> term;
  obj.residuals(net.parameters(), b, r, &term);
  // a penalty row is zero where the slope is positive beyond the margin, positive where it is not
  long pos = 0, zero = 0;
  for (long k = 0; k < r.size(); ++k)
    if (term[k] == kStability) {
      EXPECT_GE(r[k], 0);
      (r[k] > 0 ? pos : zero) += 1;
    }
  EXPECT_GT(pos, 0);
  EXPECT_GT(zero, 0);
}
