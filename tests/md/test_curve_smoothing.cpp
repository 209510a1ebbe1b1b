#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "curve_smoothing.hpp"

using namespace annsph::md;

TEST(CurveSmoothing, LocalQuadraticIsExactForAQuadraticAndFollowsACurvedIsotherm) {
  std::vector<double> rho, P, M;
  for (int i = 0; i < 200; ++i) {
    rho.push_back(8000 + 15.0 * i);
    const double x = rho.back() / 8900;
    P.push_back(3e9 + 2e9 * x + 5e9 * x * x);
    M.push_back(140e9 / 5 * (std::pow(x, 5) - 1));  // Murnaghan
  }
  for (double r : {8000.0, 8123.4, 9000.0, 10985.0})
    EXPECT_NEAR(local_polynomial(rho, P, r, 21, 2), 3e9 + 2e9 * r / 8900 + 5e9 * r * r / 8900 / 8900, 1e-3);
  // a quadratic over 21 blocks (300 kg/m^3) misses the Murnaghan curve by far less than block noise
  for (double r : {8100.0, 9000.0, 10500.0}) EXPECT_NEAR(local_polynomial(rho, M, r, 21, 2), 140e9 / 5 * (std::pow(r / 8900, 5) - 1), 2e6);
  EXPECT_LT(local_fit_noise(rho, M, 21, 2), 2e6);
}

TEST(CurveSmoothing, NoiseOfGaussianScatterIsItsStandardDeviation) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0, 0.1e9);
  std::vector<double> rho, P;
  for (int i = 0; i < 2000; ++i) rho.push_back(8000 + 1.0 * i), P.push_back(140e9 * std::log(rho.back() / 8900) + g(rng));
  // leaving the point out: the residual's variance is sigma^2 (1 + ~3/20), not below sigma^2
  const double n = local_fit_noise(rho, P, 21, 2);
  EXPECT_GT(n, 0.1e9);
  EXPECT_LT(n, 0.1e9 * 1.12);
  EXPECT_NEAR(local_fit_noise(rho, std::vector<double>(rho.size(), 300.0), 21, 2), 0.0, 1e-9);
}
