#include "rod_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace annsph::sph {

RodLattice::RodLattice(double L, double D, double h) : h_(h) {
  const double R = D / 2;
  nz_ = static_cast<std::size_t>(std::floor(L / (h / 2) + 1e-9));
  const int ni = static_cast<int>(std::ceil(R / h)) + 1;
  for (int kind = 0; kind < 2; ++kind) {
    const double off = kind ? 0.5 * h : 0.0;
    for (int i = -ni; i <= ni; ++i)
      for (int j = -ni; j <= ni; ++j) {
        const double x = (i + off / h) * h, y = (j + off / h) * h;
        // inclusive, as the article (63,125 particles for 8 x 40 mm at h = 0.4 mm)
        if (x * x + y * y <= R * R * (1 + 1e-12)) sx_[kind].push_back(x), sy_[kind].push_back(y);
      }
  }
}

std::size_t RodLattice::first_of_plane(std::size_t k) const {
  return (k + 1) / 2 * sx_[0].size() + k / 2 * sx_[1].size();
}

void RodLattice::place(Particles& p, std::size_t first, std::size_t last) const {
  last = std::min(last, total());
  first = std::min(first, last);
  p.resize(last - first);
  p.total = total();
  p.base = first;
  p.h = h_;
  std::size_t k = 0;
  while (k < nz_ && first_of_plane(k + 1) <= first) ++k;
  for (std::size_t id = first; id < last; ++k) {
    const double z = h_ / 4 + static_cast<double>(k) * h_ / 2;
    const auto& xs = sx_[k % 2];
    const auto& ys = sy_[k % 2];
    for (std::size_t s = id - first_of_plane(k); s < xs.size() && id < last; ++s, ++id) {
      const std::size_t i = id - first;
      p.x[0][i] = xs[s], p.x[1][i] = ys[s], p.x[2][i] = z;
    }
  }
}

void place_rod(Particles& p, double L, double D, double h) {
  const RodLattice lattice(L, D, h);
  lattice.place(p, 0, lattice.total());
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
