// measure/face_check.hpp: a face flat on the anvil or in flight passes; a lifted rim, a plane wider than
// the face, or a face far wider than the rod just above it is reported.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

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
  for (std::size_t i = 0; i < p.n; ++i) p.x[2][i] += 2e-3;  // rebounded, level, 2 mm off the anvil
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

// The limits themselves (kLiftLimit = h/8, kFlangeLimit = 1.05) are what these pin: each case sits on one
// side of one limit, measured.
TEST(FaceCheck, ARimLiftedOffTheAnvilIsReportedAndARoughFaceIsNot) {
  const m::ShotShape rough = curled(0.1 * kH);
  const double rough_lift = (rough.check.lowest_plane_z - rough.check.lowest_particle_z) / kH;
  EXPECT_TRUE(rough.check.ok()) << rough.check.problem();
  EXPECT_GT(rough_lift, 0.06);  // lifted, but less than h/8
  const m::ShotShape s = curled(0.2 * kH);
  const double lift = (s.check.lowest_plane_z - s.check.lowest_particle_z) / kH;
  EXPECT_LT(lift, 0.25);  // more than h/8, less than the h/4 a looser limit would have
  EXPECT_TRUE(s.check.lifted) << lift;
  std::printf("[ measured ] lowest plane lift %.3f h (passes) and %.3f h (reported)\n", rough_lift, lift);
  EXPECT_FALSE(s.check.flanged);
  EXPECT_FALSE(s.check.ok());
  EXPECT_NE(s.check.problem().find("lifted off"), std::string::npos) << s.check.problem();
}

namespace {
// The planes between 1.2 h and 2.2 h (a flange above the face) widened by the factor f.
m::ShotShape flange(double f) {
  Particles p = rod();
  mushroom(p);
  for (std::size_t i = 0; i < p.n; ++i)
    if (p.x[2][i] > 1.2 * kH && p.x[2][i] < 2.2 * kH) p.x[0][i] *= f, p.x[1][i] *= f;
  return m::measure_shape(p, kL0, kD0, kH);
}
}  // namespace

TEST(FaceCheck, APlaneWiderThanTheFaceIsReported) {
  const m::ShotShape narrow = flange(1.09);
  EXPECT_TRUE(narrow.check.ok()) << narrow.check.problem();
  EXPECT_GT(narrow.check.widest_diameter / narrow.check.face_caliper, 1.01);  // wider, but by less than 5 %
  const m::ShotShape s = flange(1.15);
  const double ratio = s.check.widest_diameter / s.check.face_caliper;
  EXPECT_LT(ratio, 1.1) << "a looser limit would pass it";
  EXPECT_TRUE(s.check.flanged) << ratio;
  std::printf("[ measured ] widest plane / face %.3f (passes) and %.3f (reported)\n", narrow.check.widest_diameter / narrow.check.face_caliper, ratio);
  EXPECT_FALSE(s.check.lifted);
  EXPECT_GT(s.check.widest_z, kH);
  EXPECT_NE(s.check.problem().find("flange"), std::string::npos) << s.check.problem();
}

namespace {
// The face (the lowest two planes) widened by the factor f over the mushroom, flat on the anvil: the way a held
// face jets.
m::ShotShape disc(double f) {
  Particles p = rod();
  mushroom(p);
  for (std::size_t i = 0; i < p.n; ++i)
    if (p.x[2][i] < 0.6 * kH) p.x[0][i] *= f, p.x[1][i] *= f;
  return m::measure_shape(p, kL0, kD0, kH);
}
}  // namespace

TEST(FaceCheck, AFaceFarWiderThanTheRodJustAboveItIsReported) {
  const m::ShotShape steep = disc(1.35);  // a steep mushroom: face / plane D0/4 above about 1.6
  const double steep_ratio = steep.check.face_caliper / steep.check.above_diameter;
  EXPECT_TRUE(steep.check.ok()) << steep.check.problem();
  EXPECT_GT(steep_ratio, 1.5);
  const m::ShotShape s = disc(1.6);
  const double ratio = s.check.face_caliper / s.check.above_diameter;
  EXPECT_LT(ratio, 2.0) << "a looser limit would pass it";
  EXPECT_TRUE(s.check.flared) << ratio;
  std::printf("[ measured ] face / plane D0/4 above %.3f (passes) and %.3f (reported)\n", steep_ratio, ratio);
  EXPECT_NEAR(s.check.above_z - s.check.lowest_plane_z, 0.25 * kD0, kH);
  EXPECT_FALSE(s.check.lifted);
  EXPECT_FALSE(s.check.flanged);
  EXPECT_FALSE(s.check.ok());
  EXPECT_NE(s.check.problem().find("jetted"), std::string::npos) << s.check.problem();
}

TEST(FaceCheck, NothingMeasuredIsNotOkAndAOneParticleFaceIsNoFlange) {
  const m::FaceCheck none = m::check_face({}, {}, m::Diameters{}, kH, kD0);
  EXPECT_FALSE(none.checked);
  EXPECT_FALSE(none.ok());
  EXPECT_NE(none.problem().find("not checked"), std::string::npos);
  // one particle left on the anvil below a rebounded rod: a lift, and no width to compare
  Particles p = rod();
  for (std::size_t i = 1; i < p.n; ++i) p.x[2][i] += 2e-3;
  const m::ShotShape s = m::measure_shape(p, kL0, kD0, kH);
  EXPECT_TRUE(s.check.lifted);
  EXPECT_FALSE(s.check.flanged);
  EXPECT_EQ(s.check.problem().find("inf"), std::string::npos) << s.check.problem();
}
