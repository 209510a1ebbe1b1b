#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "measure/footprint.hpp"
#include "sph/particles.hpp"
#include "sph/rod_geometry.hpp"

namespace m = annsph::measure;

namespace {

constexpr double kD0 = 8e-3, kL0 = 12e-3;

struct Rod {
  annsph::sph::Field x, y, z;
  double h;
};

Rod lattice_rod(double h) {
  annsph::sph::Particles p;
  annsph::sph::place_rod(p, kL0, kD0, h);
  return {p.x[0], p.x[1], p.x[2], h};
}

// A mushroomed rod: a point at radius r and height z moves to radius r s(z) (1 + b (r/R)^2) with
// s(z) = 1 + a exp(-z / lambda), so the outer material stretches more than the core, as at an
// impact face; the analytic diameter at height z is D0 s(z) (1 + b).
constexpr double kB = 0.08;
double flare(double z) { return (1 + 0.25 * std::exp(-z / 3e-3)) * (1 + kB); }
Rod flared(Rod r) {
  for (std::size_t i = 0; i < r.z.size(); ++i) {
    const double q2 = (r.x[i] * r.x[i] + r.y[i] * r.y[i]) / (0.25 * kD0 * kD0);
    const double f = (1 + 0.25 * std::exp(-r.z[i] / 3e-3)) * (1 + kB * q2);
    r.x[i] *= f, r.y[i] *= f;
  }
  return r;
}

m::FootprintGauge gauge_of(const Rod& r) { return m::FootprintGauge::calibrate(m::lowest_layer(r.x, r.y, r.z, r.h), kD0); }
m::Diameters face(const Rod& r, const m::FootprintGauge& g) { return g.face(m::lowest_layer(r.x, r.y, r.z, r.h)); }

}  // namespace

TEST(Footprint, EllipseMeasuresAreItsPerimeterOverPiAndItsAreaDiameter) {
  // A dense polygon on an ellipse, semi-axes 5 and 3: the three estimators differ by known amounts.
  const double a = 5, b = 3;
  m::Points2 e;
  for (int k = 0; k < 20000; ++k) {
    const double t = 2 * std::numbers::pi * k / 20000;
    e.x.push_back(a * std::cos(t)), e.y.push_back(b * std::sin(t));
  }
  const double h3 = 3 * (a - b) * (a - b) / ((a + b) * (a + b));
  const double perimeter = std::numbers::pi * (a + b) * (1 + h3 / (10 + std::sqrt(4 - h3)));  // Ramanujan
  const m::Diameters d = m::raw_diameters(e);
  EXPECT_NEAR(d.centre, 2 * a, 1e-6);
  EXPECT_NEAR(d.caliper, perimeter / std::numbers::pi, 2e-3);
  EXPECT_NEAR(d.area, 2 * std::sqrt(a * b), 1e-6);
}

TEST(Footprint, UndeformedRodMeasuresD0AndTheSurfaceIsLessThanASpacingOut) {
  for (double h : {0.8e-3, 0.4e-3}) {
    const Rod r = lattice_rod(h);
    const auto g = gauge_of(r);
    const auto d = face(r, g);
    EXPECT_NEAR(d.centre, kD0, 1e-15);
    EXPECT_NEAR(d.caliper, kD0, 1e-15);
    EXPECT_NEAR(d.area, kD0, 1e-15);
    for (double scale : {g.scale.centre, g.scale.caliper, g.scale.area}) {
      EXPECT_GE(scale, 1 - 1e-15);
      EXPECT_LT((scale - 1) * kD0, h);
    }
  }
}

TEST(Footprint, TranslatedAndRotatedRodMeasuresTheSame) {
  const Rod r0 = flared(lattice_rod(0.4e-3));
  const auto g = gauge_of(lattice_rod(0.4e-3));
  const auto d0 = face(r0, g);
  for (double angle : {std::numbers::pi / m::kCaliperDirections, 0.3, 1.1}) {
    Rod r = r0;
    for (std::size_t i = 0; i < r.z.size(); ++i) {
      const double x = r.x[i], y = r.y[i];
      r.x[i] = std::cos(angle) * x - std::sin(angle) * y + 2.5e-3;
      r.y[i] = std::sin(angle) * x + std::cos(angle) * y - 7e-3;
      r.z[i] += 1e-3;
    }
    const auto d = face(r, g);
    EXPECT_NEAR(d.centre, d0.centre, 1e-12 * kD0);
    EXPECT_NEAR(d.area, d0.area, 1e-12 * kD0);
    // The mean caliper samples directions: exact for a rotation by a multiple of the direction step,
    // to the sampling error otherwise.
    EXPECT_NEAR(d.caliper, d0.caliper, (angle == std::numbers::pi / m::kCaliperDirections ? 1e-12 : 2e-4) * kD0);
  }
}

TEST(Footprint, FlaredRodFaceConvergesToTheAnalyticDiameter) {
  // The lowest layer sits at z = h/4, where the analytic shape is D0 s(h/4) wide; the face at the
  // anvil (z = 0) is D0 s(0). Each estimator must be close to the former and converge to the latter
  // at first order in h (the layer's height), so a Richardson step from h to h/2 lands on it.
  double previous_error = INFINITY;
  m::Diameters coarse;
  const double at_anvil = kD0 * flare(0);
  for (double h : {0.8e-3, 0.4e-3, 0.2e-3}) {
    const Rod r = flared(lattice_rod(h));
    const auto d = face(r, gauge_of(lattice_rod(h)));
    const double at_layer = kD0 * flare(h / 4);
    for (double v : {d.centre, d.caliper, d.area}) EXPECT_NEAR(v, at_layer, 0.005 * at_layer) << "h " << h;
    const double error = std::fabs(d.caliper - at_anvil);
    EXPECT_LT(error, previous_error) << "h " << h;
    previous_error = error;
    if (h == 0.2e-3) {
      EXPECT_NEAR(2 * d.caliper - coarse.caliper, at_anvil, 0.002 * at_anvil);
      EXPECT_NEAR(2 * d.area - coarse.area, at_anvil, 0.002 * at_anvil);
    }
    coarse = d;
  }
}

TEST(Footprint, ProfileFollowsTheFlareAlongTheRod) {
  const double h = 0.4e-3;
  const Rod r0 = lattice_rod(h), r = flared(r0);
  const auto gauge = m::ProfileGauge::calibrate(r0.x, r0.y, r0.z, h, kD0);
  ASSERT_EQ(gauge.planes(), static_cast<std::size_t>(std::floor(kL0 / (h / 2) + 1e-9)));
  for (const auto& row : gauge.measure(r0.x, r0.y, r0.z)) {
    EXPECT_NEAR(row.d.centre, kD0, 1e-15);
    EXPECT_NEAR(row.d.caliper, kD0, 1e-15);
    EXPECT_NEAR(row.d.area, kD0, 1e-15);
  }
  const auto rows = gauge.measure(r.x, r.y, r.z);
  for (const auto& row : rows) {
    EXPECT_NEAR(row.d.caliper, kD0 * flare(row.z), 0.005 * kD0) << "z " << row.z;
    EXPECT_NEAR(row.d.area, kD0 * flare(row.z), 0.005 * kD0) << "z " << row.z;
  }
  EXPECT_GT(rows.front().d.caliper, rows.back().d.caliper + 0.2 * kD0);
}
