#include "rod_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace annsph::sph {

void place_rod(Particles& p, double L, double D, double h) {
  const double R = D / 2;
  std::vector<double> xs, ys, zs;
  const int nz = static_cast<int>(std::floor(L / (h / 2) + 1e-9));
  const int ni = static_cast<int>(std::ceil(R / h)) + 1;
  for (int k = 0; k < nz; ++k) {
    const double z = h / 4 + k * h / 2, off = (k % 2) ? 0.5 * h : 0.0;
    for (int i = -ni; i <= ni; ++i)
      for (int j = -ni; j <= ni; ++j) {
        const double x = (i + off / h) * h, y = (j + off / h) * h;
        // inclusive, as the article (63,125 particles for 8 x 40 mm at h = 0.4 mm)
        if (x * x + y * y <= R * R * (1 + 1e-12)) xs.push_back(x), ys.push_back(y), zs.push_back(z);
      }
  }
  p.resize(xs.size());
  p.x[0] = xs;
  p.x[1] = ys;
  p.x[2] = zs;
  p.h = h;
}

namespace {
double over(const RodGauge::Reduce& r, double v) { return r ? r(v) : v; }
double extent_z(const Particles& p, const RodGauge::Reduce& min, const RodGauge::Reduce& max) {
  const auto [lo, hi] = std::minmax_element(p.x[2].begin() + p.first, p.x[2].begin() + p.last);
  return over(max, *hi) - over(min, *lo);
}
double face_radius(const Particles& p, const RodGauge::Reduce& min, const RodGauge::Reduce& max) {
  const double zmin = over(min, *std::min_element(p.x[2].begin() + p.first, p.x[2].begin() + p.last));
  double r2 = 0;
  for (std::size_t i = p.first; i < p.last; ++i)
    if (p.x[2][i] < zmin + 0.5 * p.h) r2 = std::max(r2, p.x[0][i] * p.x[0][i] + p.x[1][i] * p.x[1][i]);
  return std::sqrt(over(max, r2));
}
}  // namespace

RodGauge RodGauge::calibrate(const Particles& p, double L0, double D0, const Reduce& min, const Reduce& max) {
  return {L0 - extent_z(p, min, max), D0 - 2 * face_radius(p, min, max)};
}
double RodGauge::length(const Particles& p, const Reduce& min, const Reduce& max) const {
  return extent_z(p, min, max) + dz_offset;
}
double RodGauge::face_diameter(const Particles& p, const Reduce& min, const Reduce& max) const {
  return 2 * face_radius(p, min, max) + dd_offset;
}

}  // namespace annsph::sph
