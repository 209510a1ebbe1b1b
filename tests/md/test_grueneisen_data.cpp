#include <gtest/gtest.h>

#include <cmath>

#include "grueneisen_data.hpp"

using namespace annsph::md;

TEST(GrueneisenData, RecoversTheGammaOfAMieGrueneisenSolid) {
  // P = P_c(rho) + Gamma(rho) rho (E - E_c(rho)), E - E_c = c_v T, Gamma = G0 rho0 / rho
  const double rho0 = 8930, G0 = 2.0, K0 = 140e9, cv = 385;
  auto gamma = [&](double r) { return G0 * rho0 / r; };
  std::vector<std::vector<double>> rho(3), E(3), P(3);
  const double T[3] = {300, 400, 500};
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 300; ++i) {
      const double r = 8400 + 25.0 * j + 6.0 * i;  // isotherms sampled at different densities
      const double Ec = K0 / rho0 / 2 * std::pow(std::log(r / rho0), 2);
      rho[j].push_back(r);
      E[j].push_back(Ec + cv * T[j]);
      P[j].push_back(K0 * std::log(r / rho0) + gamma(r) * r * cv * T[j]);
    }
  std::vector<IsothermView> iso;
  for (int j = 0; j < 3; ++j) iso.push_back({T[j], &rho[j], &E[j], &P[j]});
  const GrueneisenData g = grueneisen_from_isotherms(iso, 21, 2, 5);
  ASSERT_GT(g.rho.size(), 100u);
  for (size_t k = 0; k < g.rho.size(); ++k) {
    EXPECT_NEAR(g.Gamma[k], gamma(g.rho[k]), 2e-4) << g.rho[k];  // a quadratic is not the log curve
    EXPECT_GT(g.rho[k], 8400 + 25.0 * (g.T_low[k] == 300 ? 1 : 2));  // inside both isotherms' ranges
    EXPECT_EQ(g.T_high[k] - g.T_low[k], 100);
  }
  // block interpolation instead of the smooth fit: linear in rho, so only nearly exact
  const GrueneisenData lin = grueneisen_from_isotherms(iso, 2, 1, 1);
  for (size_t k = 0; k < lin.rho.size(); ++k) EXPECT_NEAR(lin.Gamma[k], gamma(lin.rho[k]), 0.01);
  EXPECT_THROW(grueneisen_from_isotherms({iso[1], iso[0]}, 21, 2, 5), std::invalid_argument);
}
