// AnnTableEos (model.md §7.7): the bicubic table of a smooth net holds the net at its nodes, its error inside the
// cells falls as the fourth power of the spacing, and outside the box every policy holds as for the net.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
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

// Points that are neither nodes, centres nor quarter points (where max_error looks): the error still falls as
// the fourth power (a wrong cross derivative or slope scaling drops it to the second or first).
TEST(AnnTableEos, ErrorAnywhereInTheCellsFallsAsTheFourthPower) {
  const eos::AnnEos net = smooth_eos();
  const eos::Range rb = net.rho_box(), eb = net.E_box();
  const auto worst = [&](int n) {
    const eos::AnnTableEos table(net, n, n);
    std::array<double, 3> e{0, 0, 0};
    for (int a = 0; a < 97; ++a)
      for (int b = 0; b < 89; ++b) {
        const double rho = rb.min + rb.span() * (a + 0.137) / 97, E = eb.min + eb.span() * (b + 0.711) / 89;
        const eos::EosState x = net.evaluate(rho, E), y = table.evaluate(rho, E);
        e[0] = std::max(e[0], std::fabs(x.P - y.P) / 1.4e11);
        e[1] = std::max(e[1], std::fabs(x.T - y.T) / 1.15e3);
        e[2] = std::max(e[2], std::fabs(x.K - y.K) / 5.5e11);
      }
    return e;
  };
  const std::array<double, 3> coarse = worst(33), fine = worst(65);
  for (int o = 0; o < 3; ++o) {
    EXPECT_GT(std::log2(coarse[o] / fine[o]), 3.3) << "output " << o << ": " << coarse[o] << " -> " << fine[o];
    EXPECT_LT(fine[o], 1e-5) << "output " << o;
  }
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
  std::vector<double> nP(n), nT(n), nK(n);
  net.evaluate(rho, E, {nP, nT, nK});
  long expected = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const eos::EosState s = table.evaluate(rho[k], E[k]);
    EXPECT_EQ(in[k] != 0, s.in_range);
    EXPECT_EQ(s.in_range, net.inside(rho[k], E[k]));
    const eos::EosState a = net.evaluate(rho[k], E[k]);
    if (!s.in_range) {  // outside: the net's own answer, as given under "warn" (its batch, and its scalar call)
      ++expected;
      EXPECT_EQ(P[k], nP[k]);
      EXPECT_EQ(T[k], nT[k]);
      EXPECT_EQ(K[k], nK[k]);
      EXPECT_EQ(s.P, a.P);
      EXPECT_EQ(s.T, a.T);
      EXPECT_EQ(s.K, a.K);
    } else {  // inside: the batch is the scalar call, and the net to the table's error at 65 nodes
      EXPECT_EQ(P[k], s.P);
      EXPECT_EQ(T[k], s.T);
      EXPECT_EQ(K[k], s.K);
      EXPECT_NEAR(s.P, a.P, 1e-6 * 1.4e11);
      EXPECT_NEAR(s.T, a.T, 1e-5 * 1.15e3);
      EXPECT_NEAR(s.K, a.K, 1e-6 * 5.5e11);
    }
  }
  EXPECT_EQ(outside, expected);
  EXPECT_GT(expected, 10);
}

TEST(AnnTableEos, OutsideTheBoxFollowsThePolicy) {
  const eos::Range rb = smooth_eos().rho_box(), eb = smooth_eos().E_box();
  const double rho = rb.max + 0.05 * rb.span(), E = eb.min + 0.3 * eb.span();
  const eos::AnnTableEos strict(smooth_eos(eos::RangePolicy::Error), 17, 17);
  EXPECT_THROW(strict.evaluate(rho, E), eos::OutOfRangeError);
  // a batch is refused before anything is written, naming the state, as the net's batch is
  std::vector<double> r = {rb.min + 0.5 * rb.span(), rho}, e = {E, E}, P = {-1, -1}, T = {-1, -1}, K = {-1, -1};
  try {
    strict.evaluate(r, e, {P, T, K});
    ADD_FAILURE() << "accepted";
  } catch (const eos::OutOfRangeError& x) {
    EXPECT_NE(std::string(x.what()).find("point 1"), std::string::npos) << x.what();
  }
  EXPECT_EQ(P[0], -1);
  // clamp: the table at the nearest state of the box, so that nothing jumps at its edge
  const eos::AnnTableEos clamped(smooth_eos(eos::RangePolicy::Clamp), 17, 17);
  const eos::EosState c = clamped.evaluate(rho, E), edge = clamped.evaluate(rb.max, E);
  EXPECT_FALSE(c.in_range);
  EXPECT_TRUE(edge.in_range);
  EXPECT_EQ(c.P, edge.P);
  EXPECT_EQ(c.T, edge.T);
  std::vector<std::uint8_t> in(2);
  clamped.evaluate(r, e, {P, T, K, in});
  EXPECT_EQ(P[1], c.P);
  EXPECT_EQ(in[0], 1);
  EXPECT_EQ(in[1], 0);
}

// A call that asks for derivatives is answered by the net, values and derivatives alike.
TEST(AnnTableEos, DerivativesAreTheNetsAnalyticOnes) {
  const eos::AnnEos net = smooth_eos();
  const eos::AnnTableEos table(net, 17, 17);
  const double rho = net.rho_box().min + 0.37 * net.rho_box().span(), E = net.E_box().min + 0.61 * net.E_box().span();
  eos::EosDerivatives a, b;
  net.evaluate(rho, E, &a);
  table.evaluate(rho, E, &b);
  EXPECT_EQ(a.dP_drho, b.dP_drho);
  EXPECT_EQ(a.dK_dE, b.dK_dE);
  EXPECT_EQ(net.evaluate(rho, E).P, table.evaluate(rho, E, &b).P);
}

TEST(AnnTableEos, RefusesTooFewOrTooManyNodes) {
  EXPECT_THROW(eos::AnnTableEos(smooth_eos(), 1, 17), InputError);
  EXPECT_THROW(eos::AnnTableEos(smooth_eos(), 17, 1026), InputError);
}

}  // namespace
