#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "material/dislocation/dislocation_model.hpp"
#include "material/dislocation/slip_systems.hpp"
#include "material/dislocation/velocity.hpp"
#include "material/tensor3.hpp"

using namespace annsph::material;

TEST(DislocationVelocity, SatisfiesTheDragBalanceOverTwelveDecades) {
  for (double lz = -8; lz <= 4; lz += 0.25) {
    const double zeta = std::pow(10.0, lz);
    const double u = dislocation_velocity_ratio(zeta);
    ASSERT_GT(u, 0);
    ASSERT_LT(u, 1);
    const double back = u / std::pow(1 - u * u, 1.5);  // |zeta| = u / (1 - u^2)^(3/2)
    EXPECT_NEAR(back, zeta, 1e-11 * zeta) << "zeta 1e" << lz;
    EXPECT_EQ(dislocation_velocity_ratio(-zeta), -u);
  }
  EXPECT_NEAR(dislocation_velocity_ratio(1e-10), 1e-10, 1e-20);  // V -> F_eff / B
  EXPECT_GT(dislocation_velocity_ratio(1e6), 0.9999);            // |V| -> c_t
  EXPECT_EQ(dislocation_velocity_ratio(0), 0.0);
}

TEST(SlipSystems, TwelveUnitSystemsWithBurgersInThePlane) {
  const auto& s = fcc_slip_systems();
  for (int d = 0; d < kSlipSystems; ++d) {
    double bn = 0, bb = 0, nn = 0;
    for (int k = 0; k < 3; ++k) bn += s.b[d][k] * s.n[d][k], bb += s.b[d][k] * s.b[d][k], nn += s.n[d][k] * s.n[d][k];
    EXPECT_NEAR(bn, 0, 1e-15);
    EXPECT_NEAR(bb, 1, 1e-15);
    EXPECT_NEAR(nn, 1, 1e-15);
    EXPECT_NEAR(trace(s.M0[d].data()), 0, 1e-15);  // slip is isochoric
  }
  double Q[9], QQt[9], Qt[9];
  random_rotation(7, 123, Q);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Qt[3 * i + j] = Q[3 * j + i];
  matmul(Q, Qt, QQt);
  for (int k = 0; k < 9; ++k) EXPECT_NEAR(QQt[k], k % 4 == 0 ? 1 : 0, 1e-14);
}

namespace {
// Isochoric uniaxial compression of one random grain at a constant rate, Table 1 parameters;
// returns the von Mises stress at the requested plastic strains.
std::vector<double> compress(DislocationParams prm, double rate, std::vector<double> at) {
  MaterialPoint p;
  p.rho = 8930;
  p.T = 300;
  p.G = shear_modulus(140e9, prm.poisson);
  const double rI = prm.rhoI0_per_system ? prm.rhoI0 : prm.rhoI0 / kSlipSystems;
  double Q[9];
  random_rotation(3, 0, Q);
  const auto& s = fcc_slip_systems();
  for (int d = 0; d < kSlipSystems; ++d) {
    p.rhoD[d] = prm.rhoD0, p.rhoI[d] = rI;
    double QM[9], Qt[9];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Qt[3 * i + j] = Q[3 * j + i];
    matmul(Q, s.M0[d].data(), QM);
    matmul(QM, Qt, p.M[d]);
  }
  const double dt = 1e-8;
  std::vector<double> out;
  size_t next = 0;
  for (long step = 1; next < at.size() && step < 10000000; ++step) {
    const double eps = rate * dt * step;
    const double e[9] = {eps / 2, 0, 0, 0, eps / 2, 0, 0, 0, -eps};  // dev of isochoric compression along z
    for (int k = 0; k < 9; ++k) p.e0[k] = p.e[k], p.e[k] = e[k];
    advance_plasticity(prm, dt, p);
    if (von_mises_strain(p.w) >= at[next]) {
      double S[9];
      stress_deviator(p, S);
      out.push_back(von_mises(S));
      ++next;
    }
  }
  return out;
}
}  // namespace

TEST(DislocationModel, ConstantRateRelaxesToASteadyFlowStress) {
  DislocationParams prm;
  const auto s = compress(prm, 1e5, {0.03, 0.15, 0.27});
  ASSERT_EQ(s.size(), 3u);
  std::printf("[ measured ] F_eff, rho_I per system, 1e5/s: %.3f / %.3f / %.3f GPa at plastic strain 0.03/0.15/0.27\n",
              s[0] / 1e9, s[1] / 1e9, s[2] / 1e9);
  EXPECT_GT(s[0], 0.2e9);
  EXPECT_LT(s[2], 2.0e9);
  EXPECT_LT(s[2] / s[1], 1.15);  // steady: little hardening left between 15 % and 27 %
}

TEST(DislocationModel, MultiplicationForceChoiceStaysVisible) {
  DislocationParams eff, full, total;
  full.multiplication_effective_force = false;
  total.rhoI0_per_system = false;
  const auto se = compress(eff, 1e5, {0.15}), sf = compress(full, 1e5, {0.15}), st = compress(total, 1e5, {0.15});
  std::printf("[ measured ] at plastic strain 0.15: F_eff %.3f GPa, full F %.3f GPa, F_eff with rho_I(0) in total %.3f GPa\n",
              se[0] / 1e9, sf[0] / 1e9, st[0] / 1e9);
  EXPECT_GT(sf[0], 1.5 * se[0]);  // full resolved force in (22): runaway hardening (MODEL.md 4)
  EXPECT_LT(st[0], se[0]);        // fewer initial obstacles: softer
}

TEST(DislocationModel, StableWhenTheStepIsFarLongerThanRelaxation) {
  // one 1e-6 s step (thousands of relaxation times at high density) must not blow up and must
  // give nearly the same state as a hundred 1e-8 s steps
  DislocationParams prm;
  auto run = [&](double dt, int n) {
    MaterialPoint p;
    p.rho = 8930, p.T = 300, p.G = shear_modulus(140e9, prm.poisson);
    const auto& s = fcc_slip_systems();
    for (int d = 0; d < kSlipSystems; ++d) {
      p.rhoD[d] = 1e13, p.rhoI[d] = 1e13;
      for (int k = 0; k < 9; ++k) p.M[d][k] = s.M0[d][k];
    }
    for (int k = 0; k < n; ++k) {
      const double eps = 0.01 * (k + 1) / n;
      const double e[9] = {eps / 2, 0, 0, 0, eps / 2, 0, 0, 0, -eps};
      for (int q = 0; q < 9; ++q) p.e0[q] = p.e[q], p.e[q] = e[q];
      advance_plasticity(prm, dt, p);
    }
    double S[9];
    stress_deviator(p, S);
    return von_mises(S);
  };
  const double big = run(1e-6, 1), small = run(1e-8, 100);
  EXPECT_TRUE(std::isfinite(big));
  EXPECT_NEAR(big, small, 0.1 * small);
}
