// AnnTableEos (model.md §7.7): the bicubic table of a smooth net holds the net at its nodes, its error at
// the cell centres falls as the fourth power of the spacing, and outside the box every policy is the net's own.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "annsph/eos/ann_table_eos.hpp"
#include "test_nets.hpp"

using namespace annsph;
using namespace annsph::test;

namespace {

eos::AnnEos smooth_eos(eos::RangePolicy policy = eos::RangePolicy::Error) {
  return eos::AnnEos(random_eos_net(5, {2, 16, 16, 16, 16, 3}, eos::HiddenActivation::kLeakySoftplus), policy);
}

TEST(AnnTableEos, HoldsTheNetAtItsNodes) {
  const eos::AnnEos net = smooth_eos();
  const eos::AnnTableEos table(net, 9, 7);
  const eos::Range rb = net.rho_box(), eb = net.E_box();
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 7; ++j) {
      const double rho = i == 8 ? rb.max : rb.min + i * rb.span() / 8, E = j == 6 ? eb.max : eb.min + j * eb.span() / 6;
      const eos::EosState a = net.evaluate(rho, E), b = table.evaluate(rho, E);
      EXPECT_NEAR(b.P, a.P, 1e-12 * 1.4e11) << i << " " << j;
      EXPECT_NEAR(b.T, a.T, 1e-12 * 1.2e3) << i << " " << j;
      EXPECT_NEAR(b.K, a.K, 1e-12 * 6e11) << i << " " << j;
      EXPECT_TRUE(b.in_range);
    }
}

TEST(AnnTableEos, ErrorFallsAsTheFourthPowerOfTheSpacing) {
  const eos::AnnEos net = smooth_eos();
  std::array<double, 3> prev{};
  for (int n : {17, 33, 65, 129}) {
    const std::array<double, 3> err = eos::AnnTableEos(net, n, n).max_error();
    for (int o = 0; o < 3; ++o) {
      EXPECT_GT(err[o], 0.0);
      if (n > 17) {
        const double order = std::log2(prev[o] / err[o]);
        EXPECT_GT(order, 3.5) << "output " << o << " at " << n << " nodes: " << prev[o] << " -> " << err[o];
      }
    }
    prev = err;
  }
  for (int o = 0; o < 3; ++o) EXPECT_LT(prev[o], 1e-8) << "output " << o;
}

TEST(AnnTableEos, BatchEqualsTheScalarCallAndCountsStatesOutside) {
  const eos::AnnEos net = smooth_eos(eos::RangePolicy::Warn);
  const eos::AnnTableEos table(net, 65, 65);
  const eos::Range rb = net.rho_box(), eb = net.E_box();
  std::vector<double> rho, E;
  for (int k = 0; k < 200; ++k) {
    rho.push_back(rb.min - 0.1 * rb.span() + 1.2 * rb.span() * ((k * 37) % 200) / 199.0);
    E.push_back(eb.min - 0.1 * eb.span() + 1.2 * eb.span() * ((k * 91) % 200) / 199.0);
  }
  const std::size_t n = rho.size();
  std::vector<double> P(n), T(n), K(n);
  std::vector<std::uint8_t> in(n);
  const long outside = table.evaluate(rho, E, {P, T, K, in});
  long expected = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const eos::EosState s = table.evaluate(rho[k], E[k]);
    EXPECT_EQ(P[k], s.P);
    EXPECT_EQ(T[k], s.T);
    EXPECT_EQ(K[k], s.K);
    EXPECT_EQ(in[k] != 0, s.in_range);
    EXPECT_EQ(s.in_range, net.inside(rho[k], E[k]));
    if (!s.in_range) {  // outside: the net's own answer, as given under "warn"
      ++expected;
      const eos::EosState a = net.evaluate(rho[k], E[k]);
      EXPECT_EQ(s.P, a.P);
      EXPECT_EQ(s.K, a.K);
    }
  }
  EXPECT_EQ(outside, expected);
  EXPECT_GT(expected, 10);
}

TEST(AnnTableEos, OutsideTheBoxFollowsTheNetsPolicy) {
  const eos::Range rb = smooth_eos().rho_box(), eb = smooth_eos().E_box();
  const double rho = rb.max + 0.05 * rb.span(), E = eb.min + 0.5 * eb.span();
  EXPECT_THROW(eos::AnnTableEos(smooth_eos(eos::RangePolicy::Error), 17, 17).evaluate(rho, E), eos::OutOfRangeError);
  const eos::EosState c = eos::AnnTableEos(smooth_eos(eos::RangePolicy::Clamp), 17, 17).evaluate(rho, E);
  const eos::EosState edge = smooth_eos().evaluate(rb.max, E);
  EXPECT_FALSE(c.in_range);
  EXPECT_EQ(c.P, edge.P);
}

TEST(AnnTableEos, DerivativesAreTheNetsAnalyticOnes) {
  const eos::AnnEos net = smooth_eos();
  const eos::AnnTableEos table(net, 17, 17);
  const double rho = net.rho_box().min + 0.37 * net.rho_box().span(), E = net.E_box().min + 0.61 * net.E_box().span();
  eos::EosDerivatives a, b;
  net.evaluate(rho, E, &a);
  table.evaluate(rho, E, &b);
  EXPECT_EQ(a.dP_drho, b.dP_drho);
  EXPECT_EQ(a.dK_dE, b.dK_dE);
}

TEST(AnnTableEos, RefusesTooFewOrTooManyNodes) {
  EXPECT_THROW(eos::AnnTableEos(smooth_eos(), 1, 17), InputError);
  EXPECT_THROW(eos::AnnTableEos(smooth_eos(), 17, 5000), InputError);
}

}  // namespace
