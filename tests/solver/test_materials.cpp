#include <gtest/gtest.h>

#include <cmath>

#include "material/elastic.hpp"
#include "material/j2.hpp"
#include "material/tensor3.hpp"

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
