#include <gtest/gtest.h>

#include <cmath>

#include "material/elastic.hpp"
#include "material/j2.hpp"
#include "material/tensor3.hpp"
#include "simd/simd.hpp"

using namespace annsph;
using namespace annsph::material;

TEST(Objectivity, RigidRotationRotatesStrainWithoutChangingIt) {
  // one particle with a prestrain, spun about an oblique axis through many small steps:
  // u must stay Q u0 Q^T (same invariants), so S changes only by the rotation (model.md eqs. (5), (9))
  sph::Particles p;
  p.resize(1);
  const double u0[9] = {1e-3, 2e-4, 0, 2e-4, -5e-4, 1e-4, 0, 1e-4, 3e-4};
  for (int k = 0; k < 9; ++k) p.u[k][0] = u0[k];
  const double om[3] = {300.0, -200.0, 100.0};  // rad/s
  // velocity field v = Om x x: v_j = eps_jkl om_k x_l, L_ij = d v_j / d x_i
  double W[9] = {0, -om[2], om[1], om[2], 0, -om[0], -om[1], om[0], 0};  // v = W x
  sph::Tensor L;
  for (int k = 0; k < 9; ++k) L[k].assign(1, 0.0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) L[3 * i + j][0] = W[3 * j + i];
  const double dt = 1e-7;
  const int n = 20000;  // total angle ~0.75 rad
  for (int s = 0; s < n; ++s) advance_strain_and_rotate(p, L, dt, 0);
  // exact: u = Q u0 Q^T with Q = exp(W t)
  const double th = std::sqrt(om[0] * om[0] + om[1] * om[1] + om[2] * om[2]) * dt * n;
  double A[9], A2[9], Q[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (int k = 0; k < 9; ++k) A[k] = W[k] * dt * n;
  matmul(A, A, A2);
  for (int k = 0; k < 9; ++k) Q[k] += std::sin(th) / th * A[k] + (1 - std::cos(th)) / (th * th) * A2[k];
  double QU[9], QT[9], ex[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) QT[3 * i + j] = Q[3 * j + i];
  matmul(Q, u0, QU);
  matmul(QU, QT, ex);
  // forward Euler on a rotation: error O(n theta^2) ~ 3e-5 here; a non-objective update would be O(1)
  for (int k = 0; k < 9; ++k) EXPECT_NEAR(p.u[k][0], ex[k], 1e-4 * 1e-3) << k;
  double uu[9];
  for (int k = 0; k < 9; ++k) uu[k] = p.u[k][0];
  EXPECT_NEAR(ddot(uu, uu), ddot(u0, u0), 1e-4 * ddot(u0, u0));
  EXPECT_NEAR(trace(uu), trace(u0), 1e-12);
}

TEST(J2, ReturnWorkIsTheFlowStressTimesThePlasticStrain) {
  // the plastic flow happens on the yield surface: its work is the returned (flow) stress times the plastic strain
  // increment, not the trial stress, an artefact of the split that would count the step's elastic loading as heat
  J2Params prm;
  const double e[9] = {-0.004, 0.002, 0, 0.002, -0.002, 0.001, 0, 0.001, 0.006};
  double w[9] = {0}, ep = 0, S[9];
  const double work = j2_radial_return(prm, e, w, ep, S);
  ASSERT_GT(ep, 0);
  EXPECT_NEAR(von_mises(S), prm.yield + prm.hardening * ep, 1e-9 * prm.yield);
  EXPECT_NEAR(work, von_mises(S) * ep, 1e-12 * work);
}

TEST(J2, UniaxialStrainFollowsTheAnalyticElasticPlasticPath) {
  J2Params prm;
  prm.yield = 0.4e9;
  prm.hardening = 0.1e9;
  const double G = prm.shear_modulus(), Y = prm.yield, H = prm.hardening;
  double w[9] = {0}, ep = 0, S[9];
  const int n = 4000;
  const double eps_max = 0.05;
  for (int s = 1; s <= n; ++s) {
    const double eps = eps_max * s / n;  // u = diag(0, 0, eps): uniaxial strain
    const double e[9] = {-eps / 3, 0, 0, 0, -eps / 3, 0, 0, 0, 2 * eps / 3};
    j2_radial_return(prm, e, w, ep, S);
    const double seq = von_mises(S);
    const double analytic = 2 * G * eps <= Y ? 2 * G * eps : (Y + 2 * H * eps / 3) / (1 + H / (3 * G));
    EXPECT_NEAR(seq, analytic, 1e-6 * analytic) << "eps " << eps;
    EXPECT_NEAR(S[8] - S[0], seq, 1e-6 * seq);  // axial minus lateral deviator = flow stress
  }
  EXPECT_NEAR(ep, (2 * G * eps_max - von_mises(S)) / (3 * G), 1e-9);
}

// The solver runs the return kLanes particles at a time (solver/simd/simd.hpp): each lane must give
// what the one-particle return gives, and not depend on its neighbours in the block (four cases, repeated
// across the lanes when a vector holds more).
TEST(J2, VectorLanesMatchTheScalarReturnAndEachOther) {
  using simd::RealV;
  J2Params prm;
  // per lane: at rest, elastic, yielding on the way, far beyond yield; each loaded along its own path
  const double rate[4] = {0, 0.02, 0.5, 4};
  double w1[4][9] = {}, ep1[4] = {}, S1[4][9];
  RealV w[9], ws[9], we[9], ep = 0, eps_ = 0, epe = 0, S[9], Ss[9], Se[9];  // block, swapped lanes, lane 1 everywhere
  for (int k = 0; k < 9; ++k) w[k] = ws[k] = we[k] = 0;
  double work1[4] = {}, workv[4] = {};
  auto strain = [&](int c, int step, int k) {
    const double a = rate[c] * 1e-4 * step;
    const double e[9] = {-a, 0.3 * a, 0, 0.3 * a, -0.5 * a, 0.2 * a * c, 0, 0.2 * a * c, 1.5 * a};
    return e[k];
  };
  for (int step = 1; step <= 200; ++step) {
    for (int c = 0; c < 4; ++c) {
      double e[9];
      for (int k = 0; k < 9; ++k) e[k] = strain(c, step, k);
      work1[c] += j2_radial_return(prm, e, w1[c], ep1[c], S1[c]);
    }
    RealV e[9], es[9], ee[9];
    for (int k = 0; k < 9; ++k) {
      e[k] = RealV([&](auto l) { return strain(l % 4, step, k); });
      es[k] = RealV([&](auto l) { return strain((simd::kLanes - 1 - l) % 4, step, k); });
      ee[k] = RealV([&](auto) { return strain(1, step, k); });
    }
    const RealV wv = j2_radial_return(prm, e, w, ep, S);
    for (int c = 0; c < 4; ++c) workv[c] += wv[c];
    j2_radial_return(prm, es, ws, eps_, Ss);
    j2_radial_return(prm, ee, we, epe, Se);
  }
  for (int c = 0; c < 4; ++c) {
    EXPECT_NEAR(ep[c], ep1[c], 1e-14) << "lane " << c;
    EXPECT_NEAR(workv[c], work1[c], 1e-12 * (1 + std::fabs(work1[c]))) << "lane " << c;
    EXPECT_EQ(ep[c], eps_[simd::kLanes - 1 - c]) << "lane " << c;  // bit for bit, whatever the lane
    for (int k = 0; k < 9; ++k) {
      EXPECT_NEAR(S[k][c], S1[c][k], 1e-12 * prm.yield) << "lane " << c;
      EXPECT_NEAR(w[k][c], w1[c][k], 1e-14) << "lane " << c;
      EXPECT_EQ(S[k][c], Ss[k][simd::kLanes - 1 - c]) << "lane " << c;
      EXPECT_EQ(w[k][c], ws[k][simd::kLanes - 1 - c]) << "lane " << c;
    }
  }
  for (int k = 0; k < 9; ++k) EXPECT_EQ(S[k][1], Se[k][0]) << k;  // an elastic lane beside flowing ones
  EXPECT_EQ(ep1[0], 0);
  EXPECT_EQ(ep1[1], 0);  // lane 1 stays elastic: 2G |e| stays below the yield stress
  EXPECT_GT(ep1[2], 0);
  EXPECT_GT(ep1[3], 5 * ep1[2]);
}

// The solver's loop over a rank's range [first, last): a full block and a partial one, the halo on
// either side untouched, each particle what the one-particle update gives it.
TEST(J2, UpdateOfARankRangeMatchesTheOneParticleReturnAndLeavesTheHaloAlone) {
  J2Params prm;
  J2 j2(prm);
  sph::Particles p;
  p.resize(8);
  j2.initialise(p, 0);
  p.first = 1, p.last = 6;  // four particles in one block, one in the next; 0, 6 and 7 are halo
  sph::Tensor L;
  for (auto& f : L) f.assign(p.n, 0.0);
  for (std::size_t i = 0; i < p.n; ++i) {
    p.rho[i] = 8930;
    const double a = 1e3 * (static_cast<double>(i) - 2.5);  // 1/s: elastic, yielding and flowing particles
    const double Li[9] = {-a, 0.3 * a, 0, 0.1 * a, -a, 0.2 * a, 0, -0.2 * a, 2 * a};
    for (int k = 0; k < 9; ++k) L[k][i] = Li[k], p.u[k][i] = 1e-4 * Li[k] / (1 + std::fabs(a)), p.S[k][i] = -7;
    p.wdot_work[i] = -7;
  }
  const double dt = 5e-8;
  struct One {
    double u[9], w[9] = {}, S[9], ep = 0, work = 0;
  } one[8];
  for (std::size_t i = 0; i < p.n; ++i)
    for (int k = 0; k < 9; ++k) one[i].u[k] = p.u[k][i];
  for (int step = 0; step < 30; ++step) {
    j2.update(p, L, dt);
    for (std::size_t i = p.first; i < p.last; ++i) {
      double Li[9], e[9];
      for (int k = 0; k < 9; ++k) Li[k] = L[k][i];
      corotate_strains(one[i].u, one[i].w, Li, dt);
      const double tr = (one[i].u[0] + one[i].u[4] + one[i].u[8]) / 3;
      for (int k = 0; k < 9; ++k) e[k] = k % 4 == 0 ? one[i].u[k] - tr : one[i].u[k];
      one[i].work = j2_radial_return(prm, e, one[i].w, one[i].ep, one[i].S);
    }
  }
  for (std::size_t i = 0; i < p.n; ++i) {
    const bool owned = i >= p.first && i < p.last;
    for (int k = 0; k < 9; ++k) {
      if (!owned) {
        EXPECT_EQ(p.S[k][i], -7) << "halo particle " << i;
        EXPECT_EQ(p.w[k][i], 0) << "halo particle " << i;
        continue;
      }
      EXPECT_NEAR(p.S[k][i], one[i].S[k], 1e-9 * prm.yield) << "particle " << i << " component " << k;
      EXPECT_NEAR(p.w[k][i], one[i].w[k], 1e-15) << "particle " << i;
      EXPECT_NEAR(p.u[k][i], one[i].u[k], 1e-15) << "particle " << i;
    }
    if (!owned) {
      EXPECT_EQ(p.wdot_work[i], -7);
      EXPECT_EQ(j2.equivalent_plastic_strain()[i], 0);
      continue;
    }
    EXPECT_NEAR(j2.equivalent_plastic_strain()[i], one[i].ep, 1e-15) << "particle " << i;
    EXPECT_NEAR(p.wdot_work[i], prm.heating_fraction * one[i].work / (p.rho[i] * dt), 1e-9 * (1 + std::fabs(p.wdot_work[i])));
  }
  EXPECT_EQ(one[2].ep, 0);  // particle 2 (rate -500 /s) stays elastic
  EXPECT_GT(one[5].ep, 0);  // particle 5 (rate 2.5e3 /s) flows
}

TEST(J2, ANaNStrainGivesANaNStateWhateverItsNeighbours) {
  // a NaN must reach check_state through the particle's own state, not vanish in a block of elastic lanes
  using simd::RealV;
  J2Params prm;
  const double nan = std::nan("");
  for (double neighbour : {0.0, 0.05}) {  // the other lanes elastic, or plastic
    RealV e[9], w[9], S[9], ep = 0;
    for (int k = 0; k < 9; ++k) {
      e[k] = RealV([&](auto l) { return l == 2 ? nan : (k == 8 ? neighbour : 0.0); });
      w[k] = 0;
    }
    const RealV work = j2_radial_return(prm, e, w, ep, S);
    EXPECT_TRUE(std::isnan(work[2])) << "neighbours " << neighbour;
    EXPECT_TRUE(std::isnan(ep[2])) << "neighbours " << neighbour;
    EXPECT_TRUE(std::isnan(w[0][2])) << "neighbours " << neighbour;
    EXPECT_FALSE(std::isnan(ep[0])) << "neighbours " << neighbour;
  }
  double e[9] = {}, w[9] = {}, S[9], ep = 0;
  e[8] = nan;
  EXPECT_TRUE(std::isnan(j2_radial_return(prm, e, w, ep, S)));
  EXPECT_TRUE(std::isnan(ep));
}
