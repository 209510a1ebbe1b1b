// The total-Lagrangian sums (solver/sph/total_lagrangian.hpp, docs/model.md §6.10, eqs. (42)-(45)).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>

#include "material/tensor3.hpp"
#include "sph/kernel_normalisation.hpp"
#include "sph/neighbour_list.hpp"
#include "sph/rod_geometry.hpp"
#include "sph/total_lagrangian.hpp"

using namespace annsph::sph;

namespace {

// A BCC block as a short fat rod, its list built at the lattice (the reference configuration).
struct Block {
  Particles p;
  NeighbourList nl{0.2e-3};
  Rates r;
  ReferencePairs rp;
  explicit Block(double h = 1e-3) {
    place_rod(p, 8 * h, 10 * h, h);
    p.mass = 8000 * h * h * h / 2;  // rho0 = 8000
    p.kernel_scale = 1.0 / bcc_gradient_normalisation();
    for (std::size_t i = 0; i < p.n; ++i) p.rho[i] = 8000, p.c[i] = 4000;
    nl.build(p);
    r.resize(p.n);
    rp = reference_pairs(p, nl, X());
  }
  const Vec3Field& X() const { return nl.build_positions(); }
  // x = A X + b and v = B X + c
  void linear(const double A[9], const double B[9]) {
    for (std::size_t i = 0; i < p.n; ++i)
      for (int k = 0; k < 3; ++k) {
        p.x[k][i] = 1e-4 * k, p.v[k][i] = 3.0 - k;
        for (int l = 0; l < 3; ++l) p.x[k][i] += A[3 * k + l] * X()[l][i], p.v[k][i] += B[3 * k + l] * X()[l][i];
      }
  }
  void zero_viscosity() { p.av_alpha = p.av_beta = 0; }
};

constexpr double kA[9] = {1.10, 0.05, -0.02, -0.03, 0.93, 0.04, 0.02, -0.06, 0.88};  // a stretch with shear
constexpr double kB[9] = {300, -120, 50, 200, 10, -70, -40, 90, -20};                // 1/s

}  // namespace

TEST(TotalLagrangian, DeformationGradientOfALinearMotionIsExactAtEveryParticle) {
  Block b;
  b.linear(kA, kB);
  b.r.tl_F = {}, b.r.tl_Fdot = {};
  tl_deformation(b.p, b.rp, 0.0, b.r.tl_F, &b.r.tl_Fdot);
  // l = B A^-1 (dv_a/dx_b); our L is its transpose
  double Ai[9];
  ASSERT_TRUE(annsph::material::inverse(kA, Ai, 1e-12));
  double l[9];
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) l[3 * a + c] = kB[3 * a] * Ai[c] + kB[3 * a + 1] * Ai[3 + c] + kB[3 * a + 2] * Ai[6 + c];
  b.zero_viscosity();
  tl_kinematics(b.p, b.rp, b.r.tl_F, b.r.tl_Fdot, 0.0, b.r);
  for (std::size_t i = 0; i < b.p.n; ++i) {  // the surface too: the shape matrix corrects every particle
    for (int k = 0; k < 9; ++k) {
      ASSERT_NEAR(b.r.tl_F[k][i], kA[k], 1e-12) << "F_" << k << " of particle " << i;
      ASSERT_NEAR(b.r.tl_Fdot[k][i], kB[k], 1e-9) << "dF/dt_" << k << " of particle " << i;
    }
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(b.r.L[3 * a + c][i], l[3 * c + a], 1e-9) << "L_" << a << c;  // (43)
    ASSERT_NEAR(b.r.drho[i], -8000 * (l[0] + l[4] + l[8]), 1e-6);
  }
}

TEST(TotalLagrangian, ARigidRotationIsARotationAndCarriesNoForce) {
  Block b;
  const double c = std::cos(0.7), s = std::sin(0.7);
  const double R[9] = {c, -s, 0, s, c, 0, 0, 0, 1}, zero[9] = {};
  b.linear(R, zero);
  b.p.hourglass = 5;
  tl_deformation(b.p, b.rp, 0.0, b.r.tl_F, nullptr);
  tl_stress(b.p, b.r.tl_F, b.rp, true, b.r.tl_T);  // P = 0, S = 0
  tl_forces(b.p, b.rp, b.r.tl_F, b.r.tl_T, b.r);
  for (std::size_t i = 0; i < b.p.n; ++i) {
    for (int k = 0; k < 9; ++k) ASSERT_NEAR(b.r.tl_F[k][i], R[k], 1e-12);
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(b.r.dv[k][i], 0.0, 1e-3) << "particle " << i;  // m/s^2: round-off of ~1e9
  }
}

TEST(TotalLagrangian, TheHourglassForceActsOnlyOnTheMotionFNotFollows) {
  Block b;
  b.zero_viscosity();
  b.p.hourglass = 2;
  const double zero[9] = {};
  b.linear(kA, zero);
  const auto forces = [&] {
    tl_deformation(b.p, b.rp, 0.0, b.r.tl_F, nullptr);
    for (auto& t : b.r.tl_T) t.assign(b.p.n, 0.0);  // no stress: the hourglass force alone
    tl_forces(b.p, b.rp, b.r.tl_F, b.r.tl_T, b.r);
  };
  forces();
  double amax = 0;
  for (std::size_t i = 0; i < b.p.n; ++i)
    for (int k = 0; k < 3; ++k) amax = std::max(amax, std::fabs(b.r.dv[k][i]));
  EXPECT_LT(amax, 1e-3);  // a linear motion: F predicts every separation
  // a zig-zag on top: neighbouring planes (z) displaced in opposite directions along x, which F cannot see
  std::vector<double> u(b.p.n);
  for (std::size_t i = 0; i < b.p.n; ++i) {
    const long plane = std::lround((b.X()[2][i] - 0.25e-3) / 0.5e-3);
    u[i] = (plane % 2 ? 1 : -1) * 2e-6;
    b.p.x[0][i] += u[i];
  }
  forces();
  double work = 0;
  for (std::size_t i = 0; i < b.p.n; ++i) work += b.r.dv[0][i] * u[i];
  EXPECT_LT(work, 0);  // the force opposes the mode
}

// (45b) in plastic pairs: nothing on a linear motion, nothing while the mode shrinks, a force that takes energy while
// it grows; in elastic pairs (45) as before
TEST(TotalLagrangian, TheViscousHourglassFormDampsOnlyAGrowingModeInPlasticPairs) {
  Block b;
  b.zero_viscosity();
  b.p.hourglass = 2;
  b.p.hourglass_viscous = true;
  for (auto& w : b.p.w) w.assign(b.p.n, 0.0);
  const auto forces = [&] {
    tl_plastic_flags(b.p, b.r);
    tl_deformation(b.p, b.rp, 0.0, b.r.tl_F, nullptr);
    for (auto& t : b.r.tl_T) t.assign(b.p.n, 0.0);  // no stress: the hourglass force alone
    tl_forces(b.p, b.rp, b.r.tl_F, b.r.tl_T, b.r);
  };
  const auto largest = [&] {
    double amax = 0;
    for (std::size_t i = 0; i < b.p.n; ++i)
      for (int k = 0; k < 3; ++k) amax = std::max(amax, std::fabs(b.r.dv[k][i]));
    return amax;
  };
  // a zig-zag on a linear motion, as in the stiffness form's test, the mode's velocity along it
  b.linear(kA, kB);
  std::vector<double> u(b.p.n);
  for (std::size_t i = 0; i < b.p.n; ++i) {
    const long plane = std::lround((b.X()[2][i] - 0.25e-3) / 0.5e-3);
    u[i] = (plane % 2 ? 1 : -1) * 2e-6;
    b.p.x[0][i] += u[i];
  }
  forces();  // elastic everywhere: the stiffness form
  const Rates stiffness = b.r;
  b.p.hourglass_viscous = false;
  forces();
  for (std::size_t i = 0; i < b.p.n; ++i)
    for (int k = 0; k < 3; ++k) ASSERT_EQ(b.r.dv[k][i], stiffness.dv[k][i]);
  b.p.hourglass_viscous = true;
  for (std::size_t i = 0; i < b.p.n; ++i) b.p.w[0][i] = 0.01, b.p.w[4][i] = -0.01;  // plastic everywhere
  const auto mode_power = [&](double sign) {
    for (std::size_t i = 0; i < b.p.n; ++i) b.p.v[0][i] = u[i] / 2e-6 * sign * 5.0;  // the mode's velocity alone
    for (std::size_t i = 0; i < b.p.n; ++i) b.p.v[1][i] = b.p.v[2][i] = 0;
    forces();
    double power = 0;
    for (std::size_t i = 0; i < b.p.n; ++i)
      for (int k = 0; k < 3; ++k) power += b.p.mass * b.r.dv[k][i] * b.p.v[k][i];
    return power;
  };
  const double growing = mode_power(1), shrinking = mode_power(-1);
  EXPECT_LT(growing, 0);  // it takes the growing mode's energy
  EXPECT_LT(std::fabs(shrinking), 1e-3 * std::fabs(growing));  // and leaves a shrinking one to the stress
  // a linear motion: F predicts every separation, no force whatever the velocity
  b.linear(kA, kB);
  forces();
  EXPECT_LT(largest(), 1e-6);
}

TEST(TotalLagrangian, PairForcesCancelTheirPowerIsTheStressPowerAndTheDampingHeats) {
  Block b;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (std::size_t i = 0; i < b.p.n; ++i) {
    for (int k = 0; k < 3; ++k) b.p.x[k][i] += 0.05e-3 * u(rng), b.p.v[k][i] = 50 * u(rng);
    b.p.rho[i] = 8000 * (1 + 0.05 * u(rng)), b.p.P[i] = 1e9 * u(rng), b.p.c[i] = 4000 * (1 + 0.1 * u(rng));
    for (int a = 0; a < 3; ++a)
      for (int c = a; c < 3; ++c) b.p.S[3 * a + c][i] = b.p.S[3 * c + a][i] = 1e8 * u(rng);
  }
  const auto run = [&](double alpha, double hourglass) {
    b.p.av_alpha = alpha, b.p.av_beta = 2 * alpha, b.p.hourglass = hourglass;
    tl_deformation(b.p, b.rp, 0.0, b.r.tl_F, &b.r.tl_Fdot);
    tl_stress(b.p, b.r.tl_F, b.rp, true, b.r.tl_T);
    tl_forces(b.p, b.rp, b.r.tl_F, b.r.tl_T, b.r);
    tl_kinematics(b.p, b.rp, b.r.tl_F, b.r.tl_Fdot, 0.0, b.r);
  };
  // sum_a V0 (J sigma F^-T)_a : dF_a/dt, from T = J sigma F^-T M^-T and M^-T
  const auto stress_power = [&] {
    const double V0 = 0.5e-9;
    double s = 0;
    for (std::size_t i = 0; i < b.p.n; ++i) {
      double Mi[9], P1[9];
      for (int k = 0; k < 3; ++k)  // M^-T's inverse, transposed back: P1 = T M^T
        for (int l = 0; l < 3; ++l) Mi[3 * k + l] = b.rp.shape[3 * k + l][i];
      double inv[9];
      annsph::material::inverse(Mi, inv, 0.0);
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) {
          P1[3 * a + c] = 0;
          for (int k = 0; k < 3; ++k) P1[3 * a + c] += b.r.tl_T[3 * a + k][i] * inv[3 * k + c];
        }
      for (int k = 0; k < 9; ++k) s += V0 * P1[k] * b.r.tl_Fdot[k][i];
    }
    return s;
  };
  const auto totals = [&](double& force, double& scale, double& power, double& heat) {
    double f[3] = {0, 0, 0};
    force = scale = power = heat = 0;
    for (std::size_t i = 0; i < b.p.n; ++i) {
      for (int k = 0; k < 3; ++k) {
        const double fk = b.p.mass * b.r.dv[k][i];
        f[k] += fk, scale += std::fabs(fk), power += fk * b.p.v[k][i];
      }
      heat += b.p.mass * b.r.dE[i];
    }
    force = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  };
  double force, scale, power, heat;
  run(0, 0);
  totals(force, scale, power, heat);
  EXPECT_LT(force, 1e-12 * scale);                                     // (44)'s pair terms cancel
  EXPECT_NEAR(power, -stress_power(), 1e-10 * std::fabs(power));       // (44) is the derivative of the stored energy
  const double power_stress = power, heat_stress = heat;
  run(1, 3);
  totals(force, scale, power, heat);
  EXPECT_LT(force, 1e-12 * scale);  // viscosity and hourglass: pair forces too
  const double damping_work = power - power_stress, damping_heat = heat - heat_stress;
  EXPECT_GT(std::fabs(damping_work), 1e-3 * std::fabs(power_stress));
  EXPECT_NEAR(damping_heat, -damping_work, 1e-9 * std::fabs(damping_work));  // the heat is the work they take
  // the same bits on one thread and on two
  const Rates two = b.r;
  omp_set_num_threads(1);
  run(1, 3);
  omp_set_num_threads(2);
  for (std::size_t i = 0; i < b.p.n; ++i) {
    for (int k = 0; k < 3; ++k) ASSERT_EQ(b.r.dv[k][i], two.dv[k][i]);
    ASSERT_EQ(b.r.dE[i], two.dE[i]);
  }
}

TEST(TotalLagrangian, TheStepFollowsTheSmallestPrincipalStretch) {
  Particles p;
  p.resize(3);
  const double c = std::cos(0.4), s = std::sin(0.4), c2 = std::cos(1.1), s2 = std::sin(1.1);
  const double Q1[9] = {c, -s, 0, s, c, 0, 0, 0, 1}, Q2[9] = {1, 0, 0, 0, c2, -s2, 0, s2, c2};
  const double stretches[3][3] = {{2.0, 0.5, 1.2}, {0.3, 0.3, 3.0}, {1, 1, 1}};  // F = Q1 diag Q2
  Tensor F;
  for (auto& f : F) f.assign(3, 0.0);
  for (std::size_t i = 0; i < 3; ++i)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        for (int k = 0; k < 3; ++k) F[3 * a + b][i] += Q1[3 * a + k] * stretches[i][k] * Q2[3 * k + b];
  p.stretch.assign(3, 1.0);
  for (std::size_t i = 0; i < 3; ++i) p.c[i] = 4000;
  tl_store_stretch(F, p);
  EXPECT_NEAR(p.stretch[0], 0.5, 1e-12);
  EXPECT_NEAR(p.stretch[1], 0.3, 1e-7);  // a double eigenvalue: the closed form's acos loses half the digits
  EXPECT_NEAR(p.stretch[2], 1.0, 1e-12);
  EXPECT_NEAR(tl_max_wave_rate(p), 4000 / 0.3, 1e-2);
}
