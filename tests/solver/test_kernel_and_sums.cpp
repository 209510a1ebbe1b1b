#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "sph/kernel.hpp"
#include "sph/kernel_normalisation.hpp"
#include "sph/neighbour_list.hpp"
#include "sph/rates.hpp"
#include "sph/rod_geometry.hpp"

using namespace annsph::sph;

TEST(Kernel, NormalisedAndGradientMatchesDerivative) {
  const double h = 1.3e-3;
  double integral = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double r = 2 * h * (k + 0.5) / n;
    integral += kernel_W(r, h) * 4 * kPi * r * r * (2 * h / n);
  }
  EXPECT_NEAR(integral, 1.0, 1e-8);  // (28) is normalised
  for (double q : {0.1, 0.5, 0.99, 1.01, 1.5, 1.9}) {
    const double r = q * h, dr = 1e-7 * h;
    const double dWdr = (kernel_W(r + dr, h) - kernel_W(r - dr, h)) / (2 * dr);
    EXPECT_NEAR(kernel_f(r, h) * r, dWdr, 1e-6 * std::fabs(dWdr));  // grad W = x f  =>  f r = dW/dr
  }
  EXPECT_EQ(kernel_W(2.01 * h, h), 0.0);
  EXPECT_EQ(kernel_f(2.01 * h, h), 0.0);
}

namespace {
// A BCC block as a fat short rod, uniform density, for testing the sums.
Particles block(double h) {
  Particles p;
  place_rod(p, 12 * h, 16 * h, h);
  p.mass = 8000 * h * h * h / 2;
  p.kernel_scale = 1.0 / bcc_gradient_normalisation();
  for (std::size_t i = 0; i < p.n; ++i) p.rho[i] = 8000, p.c[i] = 4000;
  return p;
}
bool interior(const Particles& p, std::size_t i, double L, double R) {
  const double r = std::hypot(p.x[0][i], p.x[1][i]);
  return r < R - 2.2 * p.h && p.x[2][i] > 2.2 * p.h && p.x[2][i] < L - 2.2 * p.h;
}
}  // namespace

TEST(SphSums, VelocityGradientOfALinearFieldIsExactInside) {
  const double h = 1e-3;
  Particles p = block(h);
  const double A[3][3] = {{0.3, -1.2, 0.5}, {2.0, 0.1, -0.7}, {-0.4, 0.9, -0.2}};  // v_j = A_jk x_k
  for (std::size_t i = 0; i < p.n; ++i)
    for (int j = 0; j < 3; ++j) p.v[j][i] = A[j][0] * p.x[0][i] + A[j][1] * p.x[1][i] + A[j][2] * p.x[2][i];
  NeighbourList nl(0.2 * h);
  nl.build(p);
  Rates r;
  r.resize(p.n);
  compute_rates(p, nl, false, Correction::none, r);
  int checked = 0;
  for (std::size_t i = 0; i < p.n; ++i) {
    if (!interior(p, i, 12 * h, 8 * h)) continue;
    ++checked;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) EXPECT_NEAR(r.L[3 * a + b][i], A[b][a], 1e-9) << "L_" << a << b;  // L_ab = dv_b/dx_a
    EXPECT_NEAR(r.drho[i], -8000 * (A[0][0] + A[1][1] + A[2][2]), 1e-6 * 8000);  // (32) = -rho div v
  }
  EXPECT_GT(checked, 50);
}

TEST(SphSums, RawSumsOnTheArticlesLatticeOverestimateGradientsByThreePercent) {
  const double k = bcc_gradient_normalisation();
  std::printf("[ measured ] BCC (period h) gradient normalisation: %.6f\n", k);
  EXPECT_NEAR(k, 1.0296, 5e-4);  // pins the finding of model.md §6.4
}

TEST(SphSums, RigidRotationHasAntisymmetricGradientAndNoDensityChange) {
  const double h = 1e-3;
  Particles p = block(h);
  const double w = 500;  // rad/s about x
  for (std::size_t i = 0; i < p.n; ++i) p.v[1][i] = -w * p.x[2][i], p.v[2][i] = w * p.x[1][i];
  NeighbourList nl(0.2 * h);
  nl.build(p);
  Rates r;
  r.resize(p.n);
  compute_rates(p, nl, false, Correction::none, r);
  for (std::size_t i = 0; i < p.n; ++i) {
    if (!interior(p, i, 12 * h, 8 * h)) continue;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) EXPECT_NEAR(r.L[3 * a + b][i] + r.L[3 * b + a][i], 0.0, 1e-9);
    EXPECT_NEAR(r.drho[i], 0.0, 1e-6);
  }
}

TEST(SphSums, CorrectedGradientIsExactUpToTheFreeSurface) {
  const double h = 1e-3;
  Particles p = block(h);
  const double A[3][3] = {{0.3, -1.2, 0.5}, {2.0, 0.1, -0.7}, {-0.4, 0.9, -0.2}};
  for (std::size_t i = 0; i < p.n; ++i)
    for (int j = 0; j < 3; ++j) p.v[j][i] = A[j][0] * p.x[0][i] + A[j][1] * p.x[1][i] + A[j][2] * p.x[2][i];
  NeighbourList nl(0.2 * h);
  nl.build(p);
  Rates raw, cor;
  raw.resize(p.n);
  cor.resize(p.n);
  compute_rates(p, nl, false, Correction::none, raw);
  compute_rates(p, nl, false, Correction::velocity_gradient, cor);
  double worst_raw = 0, worst_cor = 0;
  for (std::size_t i = 0; i < p.n; ++i)  // every particle, surface and edges included
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        worst_raw = std::max(worst_raw, std::fabs(raw.L[3 * a + b][i] - A[b][a]));
        worst_cor = std::max(worst_cor, std::fabs(cor.L[3 * a + b][i] - A[b][a]));
      }
  EXPECT_LT(worst_cor, 1e-9);
  EXPECT_GT(worst_raw, 0.3);  // the raw sum (37) is far off at the surface
}

TEST(SphSums, NeighbourListHoldsEveryPairWithinTheSupport) {
  const double h = 1e-3;
  Particles p = block(h);
  NeighbourList nl(0.3 * h);
  nl.build(p);
  std::size_t brute = 0;
  for (std::size_t i = 0; i < p.n; ++i)
    for (std::size_t j = 0; j < p.n; ++j) {
      if (i == j) continue;
      const double dx = p.x[0][i] - p.x[0][j], dy = p.x[1][i] - p.x[1][j], dz = p.x[2][i] - p.x[2][j];
      brute += dx * dx + dy * dy + dz * dz < (2.3 * h) * (2.3 * h);
    }
  EXPECT_EQ(nl.pairs(), brute);
  // a uniform translation does not trigger a rebuild; relative motion beyond skin/2 does
  for (auto& x : p.x[0]) x += 10 * h;
  EXPECT_FALSE(nl.update(p));
  p.x[1][7] += 0.2 * h;
  EXPECT_TRUE(nl.update(p));
}

// The lists are stored in blocks of owned particles filled by whichever thread gets them: every owned
// particle's list must be exactly its neighbours in ascending order, for any thread count, with only
// part of the particles owned and the rest offered as halo candidates.
TEST(SphSums, NeighbourListsAreExactPerParticleForAnyThreadCountAndOwnedRange) {
  const double h = 1e-3, rc = 2.3 * h;
  Particles p = block(h);
  ASSERT_GT(p.n, 3000u);  // several storage blocks
  p.first = 700, p.last = p.n - 500;
  p.halo.clear();
  for (std::size_t i = 0; i < p.n; ++i)
    if (i < p.first || i >= p.last) p.halo.push_back(static_cast<std::uint32_t>(i));
  const int threads = omp_get_max_threads();
  for (const int t : {1, 2, 3}) {
    omp_set_num_threads(t);
    NeighbourList nl(0.3 * h);
    nl.build(p);
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < p.n; ++i) {
      std::vector<std::uint32_t> brute;
      if (i >= p.first && i < p.last)
        for (std::size_t j = 0; j < p.n; ++j) {
          const double dx = p.x[0][i] - p.x[0][j], dy = p.x[1][i] - p.x[1][j], dz = p.x[2][i] - p.x[2][j];
          if (j != i && dx * dx + dy * dy + dz * dz < rc * rc) brute.push_back(static_cast<std::uint32_t>(j));
        }
      pairs += brute.size();
      ASSERT_EQ(nl.neighbours(i), brute) << "particle " << i << ", " << t << " thread(s)";
    }
    EXPECT_EQ(nl.pairs(), pairs);
    // a rebuild reuses the blocks and gives the same lists
    p.x[2][p.first + 3] += 0.2 * h;
    EXPECT_TRUE(nl.update(p));
    p.x[2][p.first + 3] -= 0.2 * h;
    EXPECT_TRUE(nl.update(p));
    EXPECT_EQ(nl.pairs(), pairs);
  }
  omp_set_num_threads(threads);
}

// A block whose particles have neighbours more than 2^16 indices away takes the list's sorted path instead of the
// bitmap over the keys' range (neighbour_list.cpp): a cluster whose first half has ids 0... and second half ids
// 70000..., among isolated particles far apart. Its lists must be exactly the brute-force ones, in ascending order.
TEST(SphSums, NeighbourListsOfIdsFarApartAreExact) {
  const double h = 1e-3, rc = 2.3 * h;
  constexpr std::size_t kSecond = 70000, kHalf = 1000, kN = kSecond + kHalf;
  Particles p;
  p.resize(kN);
  p.h = h;
  std::vector<std::size_t> cluster;
  for (std::size_t k = 0; k < 2 * kHalf; ++k) {
    const double x[3] = {0.9 * h * static_cast<double>(k % 10), 0.9 * h * static_cast<double>((k / 10) % 10),
                         0.9 * h * static_cast<double>(k / 100)};
    // the halves interleaved in space: k even in the first, odd in the second
    const std::size_t id = k % 2 == 0 ? k / 2 : kSecond + k / 2;
    for (int d = 0; d < 3; ++d) p.x[d][id] = x[d];
    cluster.push_back(id);
  }
  std::size_t isolated = 0;
  for (std::size_t i = kHalf; i < kSecond; ++i, ++isolated) {  // a grid 3h apart beside the cluster
    p.x[0][i] = 0.05 + 3 * h * static_cast<double>(isolated % 40);
    p.x[1][i] = 3 * h * static_cast<double>((isolated / 40) % 40);
    p.x[2][i] = 3 * h * static_cast<double>(isolated / 1600);
  }
  NeighbourList nl(0.3 * h);
  nl.build(p);
  std::size_t pairs = 0;
  for (const std::size_t i : cluster) {
    std::vector<std::uint32_t> brute;
    for (std::size_t j = 0; j < kN; ++j) {
      const double dx = p.x[0][i] - p.x[0][j], dy = p.x[1][i] - p.x[1][j], dz = p.x[2][i] - p.x[2][j];
      if (j != i && dx * dx + dy * dy + dz * dz < rc * rc) brute.push_back(static_cast<std::uint32_t>(j));
    }
    ASSERT_FALSE(brute.empty());
    ASSERT_GT(brute.back(), kSecond - 1) << "particle " << i << ": no neighbour in the far half";
    pairs += brute.size();
    ASSERT_EQ(nl.neighbours(i), brute) << "particle " << i;
  }
  for (std::size_t i = kHalf; i < kSecond; ++i) ASSERT_TRUE(nl.neighbours(i).empty()) << "isolated particle " << i;
  EXPECT_EQ(nl.pairs(), pairs);
}

namespace {
// A disordered block: the lattice jittered, in a shuffled order unless `ordered` (so the windows
// hold one neighbour each, the worst case), with random velocities, pressures and deviators.
Particles disordered_block(double h, bool ordered, unsigned seed) {
  Particles lattice = block(h);
  std::mt19937_64 rng(seed);
  std::vector<std::size_t> order(lattice.n);
  std::iota(order.begin(), order.end(), 0);
  if (!ordered) std::shuffle(order.begin(), order.end(), rng);
  std::uniform_real_distribution<double> u(-1, 1);
  Particles p = lattice;
  for (std::size_t k = 0; k < p.n; ++k) {
    const std::size_t i = order[k];
    for (int d = 0; d < 3; ++d) p.x[d][k] = lattice.x[d][i] + 0.15 * h * u(rng), p.v[d][k] = 50 * u(rng);
    p.rho[k] = 8000 * (1 + 0.05 * u(rng)), p.P[k] = 1e9 * u(rng), p.c[k] = 4000 * (1 + 0.1 * u(rng));
    for (int a = 0; a < 3; ++a)
      for (int b = a; b < 3; ++b) p.S[3 * a + b][k] = p.S[3 * b + a][k] = 1e8 * u(rng);
  }
  return p;
}
}  // namespace

// The vectorised windows (neighbour_list.hpp, rates.cpp) against the sums (32)-(37) written out
// pair by pair over the same list.
TEST(SphSums, WindowedPairSumsEqualThePlainSumOverTheList) {
  const double h = 1e-3;
  for (const bool ordered : {true, false}) {
    const Particles p = disordered_block(h, ordered, 7);
    NeighbourList nl(0.2 * h);
    nl.build(p);
    if (ordered) EXPECT_GT(static_cast<double>(nl.pairs()) / nl.windows(), 2.0);
    else EXPECT_LT(static_cast<double>(nl.pairs()) / nl.windows(), 1.2);
    Rates r;
    r.resize(p.n);
    compute_rates(p, nl, true, Correction::none, r);
    const double m = p.mass;
    double worst_a = 0, worst_rho = 0, worst_E = 0, worst_L = 0;
    for (std::size_t i = 0; i < p.n; ++i) {
      double a[3] = {0, 0, 0}, drho = 0, dE = 0, L[9] = {0};
      for (const std::uint32_t j : nl.neighbours(i)) {
        double dx[3], dv[3];
        for (int d = 0; d < 3; ++d) dx[d] = p.x[d][i] - p.x[d][j], dv[d] = p.v[d][i] - p.v[d][j];
        const double rr = std::sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2]);
        const double f = rr < 2 * h ? kernel_f(rr, h) * p.kernel_scale : 0.0;
        const double vx = dv[0] * dx[0] + dv[1] * dx[1] + dv[2] * dx[2];
        const double theta = vx < 0 ? -h * vx / (rr * rr + 0.01 * h * h) : 0.0;
        const double Theta = theta * (p.c[i] + p.c[j] + 4 * theta) / (p.rho[i] + p.rho[j]);
        for (int r_ = 0; r_ < 3; ++r_)
          for (int c = 0; c < 3; ++c) {
            const double sig = p.S[3 * r_ + c][i] + p.S[3 * r_ + c][j] - (r_ == c ? p.P[i] + p.P[j] : 0.0);
            a[r_] += m * f * (sig / (p.rho[i] * p.rho[j]) - (r_ == c ? Theta : 0.0)) * dx[c];
            L[3 * r_ + c] -= m / p.rho[j] * f * dx[r_] * dv[c];
          }
        drho += m * vx * f;
        dE += 0.5 * m * f * ((p.P[i] + p.P[j]) / (p.rho[i] * p.rho[j]) + Theta) * vx;
      }
      for (int d = 0; d < 3; ++d) worst_a = std::max(worst_a, std::fabs(r.dv[d][i] - a[d]));
      worst_rho = std::max(worst_rho, std::fabs(r.drho[i] - drho));
      worst_E = std::max(worst_E, std::fabs(r.dE[i] - dE));
      for (int k = 0; k < 9; ++k) worst_L = std::max(worst_L, std::fabs(r.L[k][i] - L[k]));
    }
    // scales: a ~ P / (rho h) ~ 1e8 m/s^2, drho ~ rho v / h ~ 4e8, dE ~ P v / (rho h) ~ 6e9, L ~ v / h ~ 5e4
    EXPECT_LT(worst_a, 1e-12 * 1e8 * 100) << "ordered " << ordered;
    EXPECT_LT(worst_rho, 1e-12 * 4e8 * 100) << "ordered " << ordered;
    EXPECT_LT(worst_E, 1e-12 * 6e9 * 100) << "ordered " << ordered;
    EXPECT_LT(worst_L, 1e-12 * 5e4 * 100) << "ordered " << ordered;
  }
}

namespace {
// random strain rates for (34c), D symmetric (xx xy xz yy yz zz), of the size of the random velocities' gradients
void random_strain_rates(Particles& p, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (auto& d : p.strain_rate) d.assign(p.n, 0.0);
  for (std::size_t i = 0; i < p.n; ++i)
    for (int k = 0; k < 6; ++k) p.strain_rate[k][i] = 5e4 * u(rng);
  p.av_reconstruct = true;
}
double slope_along(const Particles& p, std::size_t i, const double x[3]) {
  const auto& D = p.strain_rate;
  return D[0][i] * x[0] * x[0] + D[3][i] * x[1] * x[1] + D[5][i] * x[2] * x[2] +
         2 * (D[1][i] * x[0] * x[1] + D[2][i] * x[0] * x[2] + D[4][i] * x[1] * x[2]);
}
}  // namespace

// A block's lanes each sum their own particle's pairs in ascending partner order (sph/pair_lanes.hpp), so a
// particle's rates must not depend on which block or lane it falls in: owning the rod from particle s on shifts every
// particle's lane, and the rates of the particles owned both times must agree bit for bit, with and without the
// moment sums, the mirror's images and the reconstructed viscosity, on one thread and three.
TEST(SphSums, RatesDoNotDependOnTheBlockOrLaneOfAParticle) {
  const double h = 1e-3;
  const int threads = omp_get_max_threads();
  for (const bool ordered : {true, false}) {
    Particles p0 = disordered_block(h, ordered, 17);
    random_strain_rates(p0, 19);
    for (const bool mirror : {false, true})
      for (const Correction corr : {Correction::none, Correction::velocity_gradient, Correction::consistent}) {
        SCOPED_TRACE("ordered " + std::to_string(ordered) + ", mirror " + std::to_string(mirror) + ", correction " +
                     std::to_string(static_cast<int>(corr)));
        Particles p = p0;
        p.mirror_anvil = mirror;
        p.av_reconstruct = corr != Correction::consistent;
        // the halo's gradient correction A comes from its owner (the solver exchanges it): here from the reference
        const auto rates_from = [&](std::size_t first, int t, const Rates* owner) {
          omp_set_num_threads(t);
          p.first = first;
          p.halo.clear();
          for (std::size_t i = 0; i < first; ++i) p.halo.push_back(static_cast<std::uint32_t>(i));
          NeighbourList nl(0.2 * h);
          nl.build(p);
          Rates r;
          r.resize(p.n, corr != Correction::none);
          compute_kinematics(p, nl, corr, 1e-6, r);
          if (owner && corr != Correction::none)
            for (int k = 0; k < 9; ++k)
              for (std::size_t i = 0; i < first; ++i) r.A[k][i] = owner->A[k][i];
          compute_forces(p, nl, true, corr, r);
          return r;
        };
        const Rates ref = rates_from(0, 1, nullptr);
        for (const std::size_t first : {1, 3, 6})
          for (const int t : {1, 3}) {
            const Rates r = rates_from(first, t, &ref);
            std::size_t differ = 0;
            for (std::size_t i = first; i < p.n; ++i) {
              bool same = r.drho[i] == ref.drho[i] && r.dE[i] == ref.dE[i];
              for (int d = 0; d < 3; ++d) same = same && r.dv[d][i] == ref.dv[d][i];
              for (int k = 0; k < 9; ++k) same = same && r.L[k][i] == ref.L[k][i];
              differ += !same;
            }
            EXPECT_EQ(differ, 0u) << "owned from " << first << ", " << t << " thread(s)";
          }
      }
  }
  omp_set_num_threads(threads);
}

// The mirror anvil (model.md §6.7) is the rod's reflection in the plane z = 0: its sums must equal those of the
// rod and its reflection as real particles (x_z, v_z, and the stress's xz and yz components change sign), for
// every correction and for the mid-step geometry of the leapfrog step (there with the reconstructed viscosity (34c)),
// on a disordered block with random fields.
TEST(SphSums, MirrorAnvilEqualsTheRodAndItsReflection) {
  const double h = 1e-3;
  Particles p0 = disordered_block(h, true, 11);
  random_strain_rates(p0, 13);  // for (34c), which the images reconstruct with R D R
  p0.av_reconstruct = false;
  Particles both;  // the reflection first (any order gives the same sums), then the rod
  both.resize(2 * p0.n);
  both.mass = p0.mass, both.h = p0.h, both.kernel_scale = p0.kernel_scale;
  const auto flips = [](int k) { return k == 2 || k == 5 || k == 6 || k == 7; };  // xz, yz, zx, zy
  for (std::size_t k = 0; k < 2 * p0.n; ++k) {
    const bool image = k < p0.n;
    const std::size_t i = image ? k : k - p0.n;
    for (int d = 0; d < 3; ++d) {
      const double s = image && d == 2 ? -1 : 1;
      both.x[d][k] = s * p0.x[d][i], both.v[d][k] = s * p0.v[d][i];
    }
    both.rho[k] = p0.rho[i], both.P[k] = p0.P[i], both.c[k] = p0.c[i];
    for (int q = 0; q < 9; ++q) both.S[q][k] = (image && flips(q) ? -1 : 1) * p0.S[q][i];
    for (auto& d : both.strain_rate) d.resize(both.n);
    for (int q = 0; q < 6; ++q) both.strain_rate[q][k] = (image && (q == 2 || q == 4) ? -1 : 1) * p0.strain_rate[q][i];
  }
  Particles mirrored = p0;
  mirrored.mirror_anvil = true;
  int near_plane = 0;
  for (std::size_t i = 0; i < p0.n; ++i) near_plane += p0.x[2][i] < 2 * h;
  ASSERT_GT(near_plane, 100);
  for (const Correction corr : {Correction::none, Correction::velocity_gradient, Correction::consistent})
    for (const double shift : {0.0, 2e-6}) {
      SCOPED_TRACE("correction " + std::to_string(static_cast<int>(corr)) + ", shift " + std::to_string(shift));
      // the scene's viscosity coefficients (their own instance of the sums) once, (34) as printed otherwise
      const bool custom = corr == Correction::velocity_gradient;
      // and the reconstructed viscosity (34c) in the mid-step geometry
      const bool rec = shift != 0;
      for (Particles* q : {&mirrored, &both})
        q->av_alpha = custom ? 0.5 : 1, q->av_beta = custom ? 1.5 : 2, q->av_reconstruct = rec;
      Particles plain = p0;
      plain.av_alpha = mirrored.av_alpha, plain.av_beta = mirrored.av_beta, plain.av_reconstruct = rec;
      NeighbourList nl_m(0.2 * h), nl_b(0.2 * h);
      nl_m.build(mirrored);
      nl_b.build(both);
      Rates rm, rb, r_plain;
      rm.resize(p0.n, corr != Correction::none);
      rb.resize(both.n, corr != Correction::none);
      r_plain.resize(p0.n, corr != Correction::none);
      // the kinematic pass first: the consistent force reads its A
      compute_kinematics(mirrored, nl_m, corr, shift, rm);
      compute_kinematics(both, nl_b, corr, shift, rb);
      compute_forces(mirrored, nl_m, true, corr, rm);
      compute_forces(both, nl_b, true, corr, rb);
      compute_kinematics(plain, nl_m, corr, shift, r_plain);
      compute_forces(plain, nl_m, true, corr, r_plain);
      double worst_a = 0, worst_rho = 0, worst_E = 0, worst_L = 0, moved = 0;
      for (std::size_t i = 0; i < p0.n; ++i) {
        const std::size_t k = p0.n + i;
        for (int d = 0; d < 3; ++d) worst_a = std::max(worst_a, std::fabs(rm.dv[d][i] - rb.dv[d][k]));
        worst_rho = std::max(worst_rho, std::fabs(rm.drho[i] - rb.drho[k]));
        worst_E = std::max(worst_E, std::fabs(rm.dE[i] - rb.dE[k]));
        for (int q = 0; q < 9; ++q) worst_L = std::max(worst_L, std::fabs(rm.L[q][i] - rb.L[q][k]));
        moved = std::max(moved, std::fabs(rm.drho[i] - r_plain.drho[i]));
        // out of the images' reach: untouched (to the rounding of another instance); with the consistent correction
        // a neighbour's A carries the images one support further
        if (p0.x[2][i] > (corr == Correction::consistent ? 4.5 : 2.3) * h) {
          EXPECT_NEAR(rm.drho[i], r_plain.drho[i], 1e-12 * 4e8);
          EXPECT_NEAR(rm.dE[i], r_plain.dE[i], 1e-12 * 6e9);
          for (int d = 0; d < 3; ++d) EXPECT_NEAR(rm.dv[d][i], r_plain.dv[d][i], 1e-12 * 1e8);
          for (int q = 0; q < 9; ++q) EXPECT_NEAR(rm.L[q][i], r_plain.L[q][i], 1e-12 * 5e4);
        }
      }
      // scales as in the test above; and the images do change the particles near the plane
      EXPECT_LT(worst_a, 1e-12 * 1e8 * 100);
      EXPECT_LT(worst_rho, 1e-12 * 4e8 * 100);
      EXPECT_LT(worst_E, 1e-12 * 6e9 * 100);
      EXPECT_LT(worst_L, 1e-12 * 5e4 * 100);
      EXPECT_GT(moved, 1e-3 * 4e8);
    }
}


// (34c) written out pair by pair: the approach speed at the midpoint, the harmonic mean of the two slopes removed
// where they agree in sign, kept between x_ab . v_ab and 0; the heating is that viscosity's work on the pair's own
// velocities. The fused pass and the split passes both.
TEST(SphSums, ReconstructedViscosityEqualsThePairSumWrittenOut) {
  const double h = 1e-3;
  Particles p = disordered_block(h, false, 5);
  random_strain_rates(p, 9);
  NeighbourList nl(0.2 * h);
  nl.build(p);
  Rates fused, split;
  fused.resize(p.n);
  split.resize(p.n);
  compute_rates(p, nl, true, Correction::none, fused);
  compute_kinematics(p, nl, Correction::none, 0.0, split);
  compute_forces(p, nl, true, Correction::none, split);
  const double m = p.mass;
  double worst_a = 0, worst_E = 0, reduced = 0, pairs = 0;
  for (std::size_t i = 0; i < p.n; ++i) {
    double a[3] = {0, 0, 0}, dE = 0;
    for (const std::uint32_t j : nl.neighbours(i)) {
      double dx[3], dv[3];
      for (int d = 0; d < 3; ++d) dx[d] = p.x[d][i] - p.x[d][j], dv[d] = p.v[d][i] - p.v[d][j];
      const double rr = std::sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2]);
      if (rr >= 2 * h) continue;
      const double f = kernel_f(rr, h) * p.kernel_scale;
      const double vx = dv[0] * dx[0] + dv[1] * dx[1] + dv[2] * dx[2];
      const double sa = slope_along(p, i, dx), sb = slope_along(p, j, dx);
      const double mean = sa * sb > 0 ? 2 * sa * sb / (sa + sb) : 0.0;
      const double va = std::min(0.0, std::max(vx, vx - mean));
      reduced += va > vx, pairs += vx < 0;
      const double theta = va < 0 ? -h * va / (rr * rr + 0.01 * h * h) : 0.0;
      const double Theta = theta * (p.c[i] + p.c[j] + 4 * theta) / (p.rho[i] + p.rho[j]);
      for (int r_ = 0; r_ < 3; ++r_)
        for (int c = 0; c < 3; ++c) {
          const double sig = p.S[3 * r_ + c][i] + p.S[3 * r_ + c][j] - (r_ == c ? p.P[i] + p.P[j] : 0.0);
          a[r_] += m * f * (sig / (p.rho[i] * p.rho[j]) - (r_ == c ? Theta : 0.0)) * dx[c];
        }
      dE += 0.5 * m * f * ((p.P[i] + p.P[j]) / (p.rho[i] * p.rho[j]) + Theta) * vx;
    }
    for (const Rates* r : {&fused, &split}) {
      for (int d = 0; d < 3; ++d) worst_a = std::max(worst_a, std::fabs(r->dv[d][i] - a[d]));
      worst_E = std::max(worst_E, std::fabs(r->dE[i] - dE));
    }
  }
  EXPECT_LT(worst_a, 1e-12 * 1e8 * 100);
  EXPECT_LT(worst_E, 1e-12 * 6e9 * 100);
  EXPECT_GT(reduced, 0.2 * pairs);  // the random slopes take viscosity from many of the approaching pairs
}

// A linear velocity field with its exact strain rate: (34c) removes the viscosity of every pair, at the surface
// too (where (34) acts in full), so the forces and heating are those of no viscosity.
TEST(SphSums, ReconstructedViscosityLeavesALinearFlowUnresisted) {
  const double h = 1e-3;
  Particles p = block(h);
  const double A[3][3] = {{-3e4, 1e4, 0}, {2e4, 1e4, -1e4}, {0, 5e3, 2e4}};  // v_j = A_jk x_k, tr A = 0
  for (std::size_t i = 0; i < p.n; ++i)
    for (int j = 0; j < 3; ++j) p.v[j][i] = A[j][0] * p.x[0][i] + A[j][1] * p.x[1][i] + A[j][2] * p.x[2][i];
  for (auto& d : p.strain_rate) d.assign(p.n, 0.0);
  const int sym[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
  for (std::size_t i = 0; i < p.n; ++i)
    for (int k = 0; k < 6; ++k) p.strain_rate[k][i] = 0.5 * (A[sym[k][0]][sym[k][1]] + A[sym[k][1]][sym[k][0]]);
  NeighbourList nl(0.2 * h);
  nl.build(p);
  Particles inviscid = p;
  inviscid.av_alpha = inviscid.av_beta = 0;
  Rates plain, rec, none;
  for (Rates* r : {&plain, &rec, &none}) r->resize(p.n);
  compute_rates(p, nl, false, Correction::none, plain);
  compute_rates(inviscid, nl, false, Correction::none, none);
  p.av_reconstruct = true;
  compute_rates(p, nl, false, Correction::none, rec);
  double worst = 0, viscous = 0, heat = 0;
  for (std::size_t i = 0; i < p.n; ++i) {
    for (int d = 0; d < 3; ++d) {
      worst = std::max(worst, std::fabs(rec.dv[d][i] - none.dv[d][i]));
      viscous = std::max(viscous, std::fabs(plain.dv[d][i] - none.dv[d][i]));
    }
    heat = std::max(heat, std::fabs(rec.dE[i] - none.dE[i]));
  }
  // (34)'s viscous acceleration here is about rho c h |A| / (rho h) ~ 1e8 m/s^2
  EXPECT_GT(viscous, 1e7);
  EXPECT_LT(worst, 1e-9 * viscous);
  EXPECT_LT(heat, 1e-3);  // J/kg/s, against (34)'s ~1e10
}

// The reconstruction only takes viscosity away: with no pressure or stress, each particle's energy rate is its
// viscous heating, which must stay non-negative whatever the strain rates say (random ones here).
TEST(SphSums, ReconstructedViscousHeatingIsNeverNegative) {
  const double h = 1e-3;
  Particles p = disordered_block(h, true, 21);
  for (std::size_t i = 0; i < p.n; ++i) {
    p.P[i] = 0;
    for (int q = 0; q < 9; ++q) p.S[q][i] = 0;
  }
  random_strain_rates(p, 23);
  NeighbourList nl(0.2 * h);
  nl.build(p);
  Rates r;
  r.resize(p.n);
  compute_rates(p, nl, false, Correction::none, r);
  double lowest = 0, highest = 0;
  for (std::size_t i = 0; i < p.n; ++i) lowest = std::min(lowest, r.dE[i]), highest = std::max(highest, r.dE[i]);
  EXPECT_GE(lowest, 0.0);
  EXPECT_GT(highest, 1e6);
}

TEST(RodGeometry, BccCountMassAndGauge) {
  Particles p;
  place_rod(p, 0.040, 0.008, 4e-4);
  // each particle stands for h^3/2: count close to the rod volume over that (article: 63,125)
  const double expect = kPi * 0.004 * 0.004 * 0.040 / (4e-4 * 4e-4 * 4e-4 / 2);
  EXPECT_NEAR(static_cast<double>(p.n), expect, 0.01 * expect);
  const RodGauge g = RodGauge::calibrate(p, 0.040, 0.008);
  EXPECT_DOUBLE_EQ(g.length(p), 0.040);
  EXPECT_DOUBLE_EQ(g.face_diameter(p), 0.008);
  EXPECT_NEAR(g.dz_offset, 4e-4 / 2, 1e-12);  // half a plane spacing at each end
}
