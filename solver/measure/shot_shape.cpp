#include "shot_shape.hpp"

#include <stdexcept>

#include "sph/rod_geometry.hpp"

namespace annsph::measure {

ShotShape measure_shape(const sph::Particles& p, double L0, double D0, double h) {
  sph::Particles rod0;
  sph::place_rod(rod0, L0, D0, h);
  if (rod0.n != p.n) throw std::logic_error("measure_shape: the rod does not have the scene's particles");
  const auto face_gauge = FootprintGauge::calibrate(lowest_layer(rod0.x[0], rod0.x[1], rod0.x[2], h), D0);
  const auto profile_gauge = ProfileGauge::calibrate(rod0.x[0], rod0.x[1], rod0.x[2], h, D0);
  ShotShape s{face_gauge.face(lowest_layer(p.x[0], p.x[1], p.x[2], h)), profile_gauge.measure(p.x[0], p.x[1], p.x[2]), {}};
  s.check = check_face(p.x[2], s.profile, s.face, h, D0);
  return s;
}

}  // namespace annsph::measure
