#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "curve_reduction.hpp"

using namespace annsph::md;

TEST(CurveReduction, LeastSquaresSlopeIsExactForLogLinearPressure) {
  // P = K0 ln(rho/rho0) has rho dP/drho = K0 everywhere
  std::vector<double> rho, P;
  for (int i = 0; i < 100; ++i) rho.push_back(8000 + 20.0 * i), P.push_back(140e9 * std::log(rho.back() / 8900));
  for (double k : bulk_modulus_least_squares(rho, P, 20)) EXPECT_NEAR(k, 140e9, 1e-7 * 140e9);
}

TEST(CurveReduction, SlopeAgreesWithFiniteDifferenceOnACurvedIsotherm) {
  std::vector<double> rho, P;
  const double K0 = 140e9, Kp = 5;  // Murnaghan: P = K0/Kp ((rho/rho0)^Kp - 1), rho dP/drho = K0 (rho/rho0)^Kp
  for (int i = 0; i < 400; ++i) rho.push_back(7500 + 10.0 * i), P.push_back(K0 / Kp * (std::pow(rho.back() / 8900, Kp) - 1));
  const auto K = bulk_modulus_least_squares(rho, P, 20);
  for (int i = 20; i < 380; i += 37) {
    const double fd = rho[i] * (P[i + 1] - P[i - 1]) / (rho[i + 1] - rho[i - 1]);
    EXPECT_NEAR(K[i], fd, 5e-3 * fd);  // 20 points cannot centre on i: half a point of bias
  }
}

TEST(CurveReduction, CavitationCutKeepsPointsBeforeTheVoid) {
  std::vector<double> P;
  for (int i = 0; i < 50; ++i) P.push_back(-0.4e9 * i);  // tension builds to -19.6 GPa
  P.push_back(-5e9);                                     // void: tension released
  P.push_back(-3e9);
  EXPECT_EQ(cavitation_cut(P, CavitationRule{}), 49);
  P.resize(50);
  EXPECT_EQ(cavitation_cut(P, CavitationRule{}), 50);  // no cavitation seen: keep everything
}

TEST(CurveReduction, CavitationCutAgreesWithTheRunsStopRuleBlockByBlock) {
  // what run_branch does: stop at the first block the rule calls released
  const CavitationRule rule;
  std::vector<double> P;
  for (int i = 0; i < 30; ++i) P.push_back(-0.2e9 * i + (i % 3 == 0 ? 0.1e9 : 0));  // noisy build-up to -5.8 GPa
  P.push_back(-4.8e9);  // released by 17 %: not yet
  P.push_back(-4.0e9);  // by 31 %: cavitated
  double Pmin = 0;
  long stop = -1;
  for (long k = 0; k < static_cast<long>(P.size()) && stop < 0; ++k) {
    if (rule.released(Pmin, P[k])) stop = k;
    Pmin = std::min(Pmin, P[k]);
  }
  ASSERT_EQ(stop, 31);
  EXPECT_EQ(cavitation_cut(P, rule), 29);  // the most negative block before the release, excluded
  // small releases at low tension are noise, not a void
  EXPECT_EQ(cavitation_cut({-0.2e9, -0.5e9, -0.3e9, -0.9e9, -0.6e9}, rule), 5);
}
