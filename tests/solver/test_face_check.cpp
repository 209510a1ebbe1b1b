// measure/face_check.hpp: a face flat on the anvil or in flight passes; a lifted rim or a plane
// wider than the face is reported.
#include <gtest/gtest.h>

#include <cmath>

#include "measure/shot_shape.hpp"
#include "sph/particles.hpp"
#include "sph/rod_geometry.hpp"

namespace m = annsph::measure;
using annsph::sph::Particles;

namespace {

constexpr double kD0 = 8e-3, kL0 = 12e-3, kH = 0.5e-3;

Particles rod() {
  Particles p;
  annsph::sph::place_rod(p, kL0, kD0, kH);
  return p;
}

double radius(const Particles& p, std::size_t i) { return std::hypot(p.x[0][i], p.x[1][i]); }

// A mushroom: radius scaled by 1 + 0.4 exp(-z / 2 mm), widest at the face.
void mushroom(Particles& p) {
  for (std::size_t i = 0; i < p.n; ++i) {
    const double s = 1 + 0.4 * std::exp(-p.x[2][i] / 2e-3);
    p.x[0][i] *= s, p.x[1][i] *= s;
  }
}

}  // namespace

TEST(FaceCheck, AMushroomOnTheAnvilOrInFlightPasses) {
  Particles p = rod();
  mushroom(p);
  const m::ShotShape on = m::measure_shape(p, kL0, kD0, kH);
  EXPECT_TRUE(on.check.ok()) << on.check.problem();
  EXPECT_TRUE(on.check.problem().empty());
  EXPECT_NEAR(on.check.widest_diameter, on.face.caliper, 0.02 * on.face.caliper);
  for (std::size_t i = 0; i < p.n; ++i) p.x[2][i] += 2e-3;  // rebounded, flat, 2 mm off the anvil
  const m::ShotShape flight = m::measure_shape(p, kL0, kD0, kH);
  EXPECT_TRUE(flight.check.ok()) << flight.check.problem();
  EXPECT_NEAR(flight.check.lowest_plane_z - flight.check.lowest_particle_z, 0, 1e-12);
}

namespace {
// The face's rim (beyond 0.3 D0) raised by dz.
m::ShotShape curled(double dz) {
  Particles p = rod();
  mushroom(p);
  for (std::size_t i = 0; i < p.n; ++i)
    if (p.x[2][i] < 0.5 * kH && radius(p, i) > 0.3 * kD0) p.x[2][i] += dz;
  return m::measure_shape(p, kL0, kD0, kH);
}
}  // namespace

TEST(FaceCheck, ARimLiftedOffTheAnvilIsReportedAndARoughFaceIsNot) {
  const m::ShotShape rough = curled(0.05 * kH);
  EXPECT_TRUE(rough.check.ok()) << rough.check.problem();
  const m::ShotShape s = curled(0.6 * kH);
  EXPECT_TRUE(s.check.lifted);
  EXPECT_FALSE(s.check.ok());
  EXPECT_NE(s.check.problem().find("lifted off"), std::string::npos) << s.check.problem();
}

TEST(FaceCheck, APlaneWiderThanTheFaceIsReported) {
  Particles p = rod();
  mushroom(p);
  for (std::size_t i = 0; i < p.n; ++i)
    if (p.x[2][i] > 1.2 * kH && p.x[2][i] < 2.2 * kH) p.x[0][i] *= 1.3, p.x[1][i] *= 1.3;  // a flange above the face
  const m::ShotShape s = m::measure_shape(p, kL0, kD0, kH);
  EXPECT_TRUE(s.check.flanged);
  EXPECT_FALSE(s.check.lifted);
  EXPECT_GT(s.check.widest_z, kH);
  EXPECT_NE(s.check.problem().find("flange"), std::string::npos) << s.check.problem();
}
