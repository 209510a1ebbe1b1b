#pragma once
// The deformed rod's shape at the end of a shot: the face diameter three ways and the profile
// D(z) (footprint.hpp), calibrated on the undeformed rod of the same scene, which is rebuilt here
// rather than stored so that a restarted run measures exactly as an unbroken one.
#include <vector>

#include "face_check.hpp"
#include "footprint.hpp"
#include "sph/particles.hpp"

namespace annsph::measure {

struct ShotShape {
  Diameters face;                   // m
  std::vector<ProfileRow> profile;  // bottom to top
  FaceCheck check;                  // whether face measures a footprint
};

// p: the whole rod (every particle's position current), in the order place_rod built it.
ShotShape measure_shape(const sph::Particles& p, double L0, double D0, double h);

}  // namespace annsph::measure
