#include "footprint.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace annsph::measure {

std::array<double, 2> axis_of(std::span<const double> x, std::span<const double> y) {
  if (x.empty()) return {0, 0};
  const double n = static_cast<double>(x.size());
  return {std::accumulate(x.begin(), x.end(), 0.0) / n, std::accumulate(y.begin(), y.end(), 0.0) / n};
}

Points2 lowest_layer(std::span<const double> x, std::span<const double> y, std::span<const double> z, double h) {
  Points2 out;
  if (z.empty()) return out;
  const auto c = axis_of(x, y);
  const double zmin = *std::min_element(z.begin(), z.end());
  for (std::size_t i = 0; i < z.size(); ++i)
    if (z[i] < zmin + 0.25 * h) out.x.push_back(x[i] - c[0]), out.y.push_back(y[i] - c[1]);
  return out;
}

double max_centre_radius(const Points2& p) {
  double r2 = 0;
  for (std::size_t i = 0; i < p.size(); ++i) r2 = std::max(r2, p.x[i] * p.x[i] + p.y[i] * p.y[i]);
  return std::sqrt(r2);
}

double mean_caliper_width(const Points2& p, int directions) {
  if (p.size() == 0 || directions < 1) return 0;
  double sum = 0;
  for (int k = 0; k < directions; ++k) {
    const double a = std::numbers::pi * k / directions, nx = std::cos(a), ny = std::sin(a);
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double s = p.x[i] * nx + p.y[i] * ny;
      lo = std::min(lo, s), hi = std::max(hi, s);
    }
    sum += hi - lo;
  }
  return sum / directions;
}

double convex_hull_area(const Points2& p) {
  const std::size_t n = p.size();
  if (n < 3) return 0;
  std::vector<std::size_t> idx(n);
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
    return p.x[a] < p.x[b] || (p.x[a] == p.x[b] && p.y[a] < p.y[b]);
  });
  auto cross = [&](std::size_t o, std::size_t a, std::size_t b) {
    return (p.x[a] - p.x[o]) * (p.y[b] - p.y[o]) - (p.y[a] - p.y[o]) * (p.x[b] - p.x[o]);
  };
  std::vector<std::size_t> hull(2 * n);
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], idx[i]) <= 0) --k;
    hull[k++] = idx[i];
  }
  for (std::size_t i = n - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], idx[i]) <= 0) --k;
    hull[k++] = idx[i];
  }
  hull.resize(k - 1);
  double a2 = 0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const std::size_t j = (i + 1) % hull.size();
    a2 += p.x[hull[i]] * p.y[hull[j]] - p.x[hull[j]] * p.y[hull[i]];
  }
  return 0.5 * std::fabs(a2);
}

Diameters raw_diameters(const Points2& p) {
  return {2 * max_centre_radius(p), mean_caliper_width(p), 2 * std::sqrt(convex_hull_area(p) / std::numbers::pi)};
}

FootprintGauge FootprintGauge::calibrate(const Points2& undeformed_face, double D0) {
  const Diameters r = raw_diameters(undeformed_face);
  return {{D0 / r.centre, D0 / r.caliper, D0 / r.area}};
}

Diameters FootprintGauge::face(const Points2& layer) const {
  const Diameters r = raw_diameters(layer);
  return {r.centre * scale.centre, r.caliper * scale.caliper, r.area * scale.area};
}

namespace {
std::vector<Points2> split_by_plane(std::span<const double> x, std::span<const double> y,
                                    const std::vector<std::uint32_t>& plane, const std::vector<std::size_t>& count) {
  const auto c = axis_of(x, y);
  std::vector<Points2> layers(count.size());
  for (std::size_t k = 0; k < count.size(); ++k) layers[k].x.reserve(count[k]), layers[k].y.reserve(count[k]);
  for (std::size_t i = 0; i < plane.size(); ++i) layers[plane[i]].x.push_back(x[i] - c[0]), layers[plane[i]].y.push_back(y[i] - c[1]);
  return layers;
}
}  // namespace

ProfileGauge ProfileGauge::calibrate(std::span<const double> x, std::span<const double> y, std::span<const double> z,
                                     double h, double D0) {
  ProfileGauge g;
  if (z.empty()) return g;
  const double zmin = *std::min_element(z.begin(), z.end());
  g.plane_.resize(z.size());
  for (std::size_t i = 0; i < z.size(); ++i) {
    const auto k = static_cast<std::uint32_t>(std::lround((z[i] - zmin) / (0.5 * h)));
    g.plane_[i] = k;
    if (k >= g.count_.size()) g.count_.resize(k + 1, 0);
    ++g.count_[k];
  }
  for (const Points2& layer : split_by_plane(x, y, g.plane_, g.count_))
    g.scales_.push_back(FootprintGauge::calibrate(layer, D0).scale);
  return g;
}

std::vector<ProfileRow> ProfileGauge::measure(std::span<const double> x, std::span<const double> y,
                                              std::span<const double> z) const {
  std::vector<double> zsum(count_.size(), 0.0);
  for (std::size_t i = 0; i < plane_.size(); ++i) zsum[plane_[i]] += z[i];
  const std::vector<Points2> layers = split_by_plane(x, y, plane_, count_);
  std::vector<ProfileRow> rows;
  for (std::size_t k = 0; k < layers.size(); ++k) {
    if (count_[k] < 3) continue;
    rows.push_back({zsum[k] / static_cast<double>(count_[k]), count_[k], FootprintGauge{scales_[k]}.face(layers[k])});
  }
  return rows;
}

}  // namespace annsph::measure
