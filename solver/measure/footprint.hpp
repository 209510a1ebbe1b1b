#pragma once
// Diameters of a deformed rod measured from its particle centres (model.md §9). The particle
// centres of a lattice sit inside the material's surface, and how far inside depends on the
// direction and on the lattice, so no single centre-based number is the diameter. Several
// estimators are offered side by side, each with an additive surface offset calibrated on the
// undeformed rod (which then measures exactly D0), so that one can see which of them converges
// with the particle spacing:
//   centre radius   2 max |x - c| over the layer, c on the rod's axis (the mean x, y of the whole
//                   rod: a layer's own centroid moves with whatever part of it touches the anvil);
//   caliper         the width max(x.n) - min(x.n), averaged over directions n evenly spaced in
//                   [0, pi), i.e. the mean caliper (Feret) diameter; for a convex shape it equals
//                   perimeter / pi;
//   area            the diameter of the circle with the area of the layer's convex hull.
// The rod's axis is z and the anvil plane z = 0; everything is invariant under translations and
// rotations about the axis.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace annsph::measure {

// Points in the plane normal to the axis, relative to the rod's axis.
struct Points2 {
  std::vector<double> x, y;
  std::size_t size() const { return x.size(); }
};

struct Diameters {
  double centre = 0, caliper = 0, area = 0;  // m
};

inline constexpr int kCaliperDirections = 72;

// The rod's axis: the mean x and y of all its particles.
std::array<double, 2> axis_of(std::span<const double> x, std::span<const double> y);

// The particles of the lattice plane nearest the anvil, relative to the rod's axis: z below min z + h/4, half the plane
// spacing (a threshold on a plane itself would split it by round-off).
Points2 lowest_layer(std::span<const double> x, std::span<const double> y, std::span<const double> z,
                     double h);

double max_centre_radius(const Points2& p);
double mean_caliper_width(const Points2& p, int directions = kCaliperDirections);
// Andrew's monotone chain; written here because the only Debian library with a convex hull (CGAL)
// is far too heavy a dependency for 30 lines.
double convex_hull_area(const Points2& p);

// The three raw (centre-based, no offset) diameters of a layer.
Diameters raw_diameters(const Points2& p);

// Factors calibrated on the undeformed rod: raw x scale = D0 for every estimator.
struct FootprintGauge {
  Diameters scale{1, 1, 1};
  static FootprintGauge calibrate(const Points2& undeformed_face, double D0);
  Diameters face(const Points2& layer) const;
};

// The profile D(z), per material lattice plane: the plane of each particle is fixed from the
// undeformed rod (planes h/2 apart from h/4), and each plane keeps its own factors, because
// corner-site and body-centre planes sit at different distances inside the surface. Lagrangian
// planes rather than fixed z slabs, so a compressed face region (planes closer than h/2) is not
// mixed. Per plane: the mean z of its particles and the three diameters.
struct ProfileRow {
  double z = 0;  // m, mean particle height of the plane
  std::size_t count = 0;
  Diameters d;
};
class ProfileGauge {
 public:
  // x, y, z of the undeformed rod, in the particle order later measurements use.
  static ProfileGauge calibrate(std::span<const double> x, std::span<const double> y, std::span<const double> z,
                                double h, double D0);
  std::vector<ProfileRow> measure(std::span<const double> x, std::span<const double> y,
                                  std::span<const double> z) const;
  std::size_t planes() const { return scales_.size(); }

 private:
  std::vector<std::uint32_t> plane_;  // per particle
  std::vector<std::size_t> count_;    // per plane
  std::vector<Diameters> scales_;     // per plane
};

}  // namespace annsph::measure
