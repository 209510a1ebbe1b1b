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

TEST(DislocationVelocity, TwelveDrivesSideBySideGiveTheBitsOfEachAlone) {
  // the kernel solves a point's twelve slip systems in one iteration loop; each must get the bits of
  // its own solve, whatever the other systems' drives (zero, tiny, large, far beyond 1e6, NaN)
  const double pick[] = {0.0, -0.0, 1e-300, 3e-9, -0.02, 0.7, 1.0, -2.5, 9.0, 4e3, -2e6, 1e9, 1e40, -1e200};
  constexpr int n = sizeof(pick) / sizeof(pick[0]);
  RealV zeta[kSlipSystems], batch[kSlipSystems];
  for (int d = 0; d < kSlipSystems; ++d) zeta[d] = RealV([&](auto l) { return pick[(5 * d + 3 * l) % n]; });
  dislocation_velocity_ratios<kSlipSystems>(zeta, batch);
  for (int d = 0; d < kSlipSystems; ++d) {
    RealV alone;
    dislocation_velocity_ratios<1>(&zeta[d], &alone);
    for (int l = 0; l < kLanes; ++l) {
      EXPECT_EQ(batch[d][l], alone[l]) << "system " << d << " lane " << l << " zeta " << zeta[d][l];
      EXPECT_LT(std::fabs(batch[d][l]), 1.0);
      EXPECT_EQ(std::signbit(batch[d][l]) && batch[d][l] != 0, zeta[d][l] < 0);
    }
  }
  EXPECT_EQ(dislocation_velocity_ratio(1e300), 1.0 - 1e-16);  // capped, no overflow on the way
  EXPECT_EQ(dislocation_velocity_ratio(-1e300), -(1.0 - 1e-16));
  EXPECT_TRUE(std::isnan(dislocation_velocity_ratio(std::nan(""))));
  RealV z = RealV([](auto l) { return l == 1 ? std::nan("") : 0.5; }), u;
  dislocation_velocity_ratios<1>(&z, &u);
  EXPECT_TRUE(std::isnan(u[1]));  // a NaN drive stays NaN in a vector too
  EXPECT_EQ(u[0], dislocation_velocity_ratio(0.5));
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
// One grain of copper at rest (8930 kg/m^3, 300 K, G from K = 140 GPa) in the random orientation
// of the seed, with the densities rhoD and rhoI on every slip system.
MaterialPoint one_grain(const DislocationParams& prm, std::uint64_t seed, double rhoD, double rhoI) {
  MaterialPoint p;
  p.rho = 8930, p.T = 300, p.G = shear_modulus(140e9, prm.poisson);
  double Q[9], Qt[9];
  random_rotation(seed, 0, Q);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Qt[3 * i + j] = Q[3 * j + i];
  const auto& s = fcc_slip_systems();
  for (int d = 0; d < kSlipSystems; ++d) {
    p.rhoD[d] = rhoD, p.rhoI[d] = rhoI;
    double QM[9];
    matmul(Q, s.M0[d].data(), QM);
    matmul(QM, Qt, p.M[d]);
  }
  return p;
}

// Isochoric uniaxial compression of one random grain at a constant rate, Table 1 parameters;
// returns the von Mises stress at the requested plastic strains.
std::vector<double> compress(DislocationParams prm, double rate, std::vector<double> at, double T = 300) {
  MaterialPoint p = one_grain(prm, 3, prm.rhoD0, prm.rhoI0_per_system ? prm.rhoI0 : prm.rhoI0 / kSlipSystems);
  p.T = T;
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
  EXPECT_GT(sf[0], 1.5 * se[0]);  // full resolved force in (22): runaway hardening (model.md §4.1)
  EXPECT_LT(st[0], se[0]);        // fewer initial obstacles: softer
}

// (18b), model.md §3.3: the factor 1 - T*^m scales the whole threshold; at or below the reference temperature it is
// exactly 1, so a scene that turns it on changes nothing in a rod that does not heat
TEST(DislocationModel, ThermalSofteningScalesTheThreshold) {
  DislocationParams off, on;
  on.softening_reference_K = 300, on.softening_melt_K = 1300, on.softening_exponent = 1;
  const std::vector<double> at = {0.002, 0.05};
  EXPECT_EQ(compress(off, 1e5, at), compress(on, 1e5, at));  // T = 300 K = T_ref: bit for bit
  // at 800 K, T* = 0.5 and the factor is 0.5; at a slow rate the drag adds little to the threshold
  const auto hard = compress(off, 1e2, at, 800), soft = compress(on, 1e2, at, 800);
  ASSERT_EQ(hard.size(), 2u);
  ASSERT_EQ(soft.size(), 2u);
  std::printf("[ measured ] 800 K, 1e2/s: %.4f / %.4f GPa without, %.4f / %.4f GPa with the factor 0.5 (plastic strain "
              "0.002 / 0.05)\n", hard[0] / 1e9, hard[1] / 1e9, soft[0] / 1e9, soft[1] / 1e9);
  EXPECT_NEAR(soft[0] / hard[0], 0.5, 0.03);
  EXPECT_LT(soft[1], hard[1]);
  on.softening_exponent = 2;  // T*^2 = 0.25: a weaker softening at the same temperature
  const auto square = compress(on, 1e2, at, 800);
  EXPECT_NEAR(square[0] / hard[0], 0.75, 0.03);
  on.softening_melt_K = 700;  // above the melting point the threshold is gone
  const auto molten = compress(on, 1e2, {0.002}, 800);
  ASSERT_EQ(molten.size(), 1u);
  EXPECT_LT(molten[0], 0.1 * hard[0]);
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

TEST(DislocationModel, FlowStressDoesNotDependOnTheGlobalStep) {
  // The solver's step carries up to about the yield strain at the impact face (1e5 /s at 4e-8 s); the
  // sub-steps must give the flow stress of a step short enough to resolve yield (model.md §4.3). A step that
  // starts elastic and is taken whole ends unrelaxed above yield (bench/results/material/dislocation_substeps.md).
  auto stress_at = [](double rate, double dt, double strain) {
    DislocationParams prm;
    prm.rhoI0_per_system = false;
    MaterialPoint p = one_grain(prm, 3, prm.rhoD0, prm.rhoI0 / kSlipSystems);
    const long steps = std::lround(strain / (rate * dt));
    for (long k = 1; k <= steps; ++k) {
      const double eps = rate * dt * k;
      const double e[9] = {eps / 2, 0, 0, 0, eps / 2, 0, 0, 0, -eps};
      for (int q = 0; q < 9; ++q) p.e0[q] = p.e[q], p.e[q] = e[q];
      EXPECT_TRUE(advance_plasticity(prm, dt, p).converged);
    }
    double S[9];
    stress_deviator(p, S);
    return von_mises(S);
  };
  for (double rate : {1e4, 1e5, 1e6}) {
    const double coarse = stress_at(rate, 4e-8, 0.08), fine = stress_at(rate, 1e-5 / rate, 0.08);
    std::printf("[ measured ] %.0e /s: von Mises stress at 8 %% strain %.1f MPa with steps of 4e-8 s, %.1f MPa with "
                "steps of 1e-5 strain\n", rate, coarse / 1e6, fine / 1e6);
    EXPECT_NEAR(coarse, fine, 0.01 * fine) << rate << " /s";
  }
}

TEST(DislocationModel, PlasticWorkIsTheElasticEnergyItReleases) {
  // held at a fixed strain beyond yield the point relaxes: the work it reports as heat and stored energy must be
  // the drop of the elastic energy G |e - w|^2 (to round-off, at any sub-step size), or the energy budget gains
  // or loses what the heat misstates
  auto relax = [](double fraction) {
    DislocationParams prm;
    prm.substep_fraction = fraction;
    MaterialPoint p = one_grain(prm, 5, 1e12, prm.rhoI0);
    const double eps = 0.03;
    const double e[9] = {eps / 2, 0, 0, 0, eps / 2, 0, 0, 0, -eps};
    for (int k = 0; k < 9; ++k) p.e0[k] = p.e[k] = e[k];
    auto elastic = [&] {
      double a = 0;
      for (int k = 0; k < 9; ++k) a += (p.e[k] - p.w[k]) * (p.e[k] - p.w[k]);
      return p.G * a;
    };
    const double before = elastic();
    double work = 0, substeps = 0;
    for (int step = 0; step < 20; ++step) {
      const PlasticResult r = advance_plasticity(prm, 1e-8, p);
      work += r.work, substeps += r.substeps;
    }
    const double released = before - elastic();
    EXPECT_GT(released, 0.5 * before);  // it relaxed
    EXPECT_GT(substeps, 100);           // by the sub-steps, not by one step
    return std::pair{(work - released) / released, substeps};
  };
  const auto [coarse, n_coarse] = relax(0.05);
  const auto [fine, n_fine] = relax(0.005);
  std::printf("[ measured ] relaxation at fixed strain: work - released = %.2e / %.2e of it (%.0f / %.0f sub-steps)\n", coarse,
              fine, n_coarse, n_fine);
  EXPECT_LT(std::fabs(coarse), 1e-12);
  EXPECT_LT(std::fabs(fine), 1e-12);
}

namespace {
// Four material points that need very different sub-stepping: at rest, elastic, flowing, and
// flowing fast at a high mobile density.
MaterialPoint lane_case(int c) {
  DislocationParams prm;
  MaterialPoint p;
  p.rho = 8930 + 10 * c, p.T = 300 + 50 * c, p.G = shear_modulus(140e9, prm.poisson), p.divv = -2e3;
  double Q[9];
  random_rotation(11, c, Q);
  const auto& s = fcc_slip_systems();
  for (int d = 0; d < kSlipSystems; ++d) {
    // case 1: elastic but above rho_free, so immobilisation (23) sub-steps it while it does not flow
    p.rhoD[d] = c == 3 ? 1e13 : (c == 1 ? 1e12 : 1e11), p.rhoI[d] = 1e13;
    double QM[9], Qt[9];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Qt[3 * i + j] = Q[3 * j + i];
    matmul(Q, s.M0[d].data(), QM);
    matmul(QM, Qt, p.M[d]);
  }
  return p;
}
constexpr double lane_rate[4] = {0, 1e2, 1e5, 1e6};
}  // namespace

// The solver runs the model kLanes particles at a time (solver/simd/simd.hpp): each lane must follow
// its own sub-steps, match the one-point model, and not depend on its neighbours in the block. Four
// cases, repeated across the lanes when a vector holds more.
namespace {
void expect_lanes_match_the_scalar_point(const DislocationParams& prm) {
  const double dt = 2e-8;
  MaterialPoint one[4];
  MaterialPointT<RealV> block, swapped, elastic;  // swapped: the same points in reverse lane order; elastic: case 1 in every lane
  for (int c = 0; c < 4; ++c) one[c] = lane_case(c);
  auto to_lanes = [&](MaterialPointT<RealV>& b, bool reverse, int only = -1) {
    auto lane = [&](auto member) {
      return RealV([&](auto l) { return member(one[only >= 0 ? only : (reverse ? kLanes - 1 - l : l) % 4]); });
    };
    b.divv = lane([](const MaterialPoint& p) { return p.divv; });
    b.rho = lane([](const MaterialPoint& p) { return p.rho; });
    b.T = lane([](const MaterialPoint& p) { return p.T; });
    b.G = lane([](const MaterialPoint& p) { return p.G; });
    for (int d = 0; d < kSlipSystems; ++d) {
      b.rhoD[d] = lane([d](const MaterialPoint& p) { return p.rhoD[d]; });
      b.rhoI[d] = lane([d](const MaterialPoint& p) { return p.rhoI[d]; });
      for (int k = 0; k < 9; ++k) b.M[d][k] = lane([d, k](const MaterialPoint& p) { return p.M[d][k]; });
    }
  };
  to_lanes(block, false);
  to_lanes(swapped, true);
  to_lanes(elastic, false, 1);
  double substeps_scalar[4] = {0, 0, 0, 0}, substeps_block[4] = {0, 0, 0, 0};
  for (int step = 1; step <= 50; ++step) {
    for (int c = 0; c < 4; ++c) {
      const double eps = lane_rate[c] * dt * step;
      const double e[9] = {eps / 2, 0, 0, 0, eps / 2, 0, 0, 0, -eps};
      for (int k = 0; k < 9; ++k) one[c].e0[k] = one[c].e[k], one[c].e[k] = e[k];
      substeps_scalar[c] += advance_plasticity(prm, dt, one[c]).substeps;
    }
    for (auto* b : {&block, &swapped, &elastic}) {
      const bool rev = b == &swapped;
      for (int k = 0; k < 9; ++k) {
        b->e0[k] = b->e[k];
        b->e[k] = RealV([&](auto l) {
          const int c = b == &elastic ? 1 : (rev ? kLanes - 1 - l : l) % 4;
          const double eps = lane_rate[c] * dt * step;
          return k == 8 ? -eps : (k == 0 || k == 4 ? eps / 2 : 0.0);
        });
      }
    }
    const auto r = advance_plasticity(prm, dt, block);
    advance_plasticity(prm, dt, swapped);
    advance_plasticity(prm, dt, elastic);
    for (int c = 0; c < 4; ++c) substeps_block[c] += r.substeps[c];
  }
  for (int c = 0; c < 4; ++c) {
    EXPECT_EQ(substeps_block[c], substeps_scalar[c]) << "case " << c;
    for (int k = 0; k < 9; ++k) {
      EXPECT_NEAR(block.w[k][c], one[c].w[k], 1e-12 + 1e-10 * std::fabs(one[c].w[k])) << "case " << c;
      EXPECT_EQ(block.w[k][c], swapped.w[k][kLanes - 1 - c]) << "case " << c;  // bit for bit, whatever the lane
    }
    for (int d = 0; d < kSlipSystems; ++d) {
      EXPECT_NEAR(block.rhoD[d][c], one[c].rhoD[d], 1e-10 * one[c].rhoD[d]) << "case " << c;
      EXPECT_EQ(block.rhoD[d][c], swapped.rhoD[d][kLanes - 1 - c]) << "case " << c;
    }
  }
  for (int d = 0; d < kSlipSystems; ++d)  // an elastic lane beside flowing ones: the same bits as among its likes
    EXPECT_EQ(block.rhoD[d][1], elastic.rhoD[d][0]) << d;
  EXPECT_GT(substeps_scalar[1], 50);       // immobilisation sub-steps the elastic lane
  EXPECT_EQ(substeps_scalar[0], 50);       // at rest: one sub-step a step
  EXPECT_GT(substeps_scalar[3], 5 * 50);  // the fast lane sub-steps while the others wait
  EXPECT_GT(std::fabs(one[3].w[8]), 1e-4);
}
}  // namespace

TEST(DislocationModel, VectorLanesMatchTheScalarPointAndEachOther) { expect_lanes_match_the_scalar_point({}); }

// the lanes' temperatures are 300-450 K, so each has its own softening factor (18b)
TEST(DislocationModel, VectorLanesMatchTheScalarPointWithThermalSoftening) {
  DislocationParams prm;
  prm.softening_melt_K = 1356;
  expect_lanes_match_the_scalar_point(prm);
}
