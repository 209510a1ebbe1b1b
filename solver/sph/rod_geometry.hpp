#pragma once
// The rod as SPH particles on a BCC lattice of period h (model.md §6.1), and the measurement of
// its length and impact-face diameter (model.md §9).
#include <cstddef>
#include <functional>
#include <vector>

#include "particles.hpp"

namespace annsph::sph {

// Axis along z, impact face at z = 0 (the anvil plane), rod in z in (0, L), r < D/2. Lattice
// planes at z = h/4 + k h/2 alternate between corner sites (i h, j h) and body-centre sites
// ((i+1/2) h, (j+1/2) h), so each particle stands for h^3/2 of volume and the outer planes sit
// half a plane spacing inside the surface.
// Global ids run plane by plane, and within a plane in the order (i, j) of the lattice sites.
void place_rod(Particles& p, double length, double diameter, double h);

// The rod's lattice without the particles: the sites of the two kinds of plane and the plane count,
// so that a rank can place a block of global ids alone (the same ids and the same coordinates, bit
// for bit, as place_rod gives them) and nobody has to hold the whole rod.
struct RodLattice {
  RodLattice(double length, double diameter, double h);
  std::size_t planes() const { return nz_; }
  std::size_t total() const { return first_of_plane(nz_); }
  std::size_t first_of_plane(std::size_t k) const;  // global id of plane k's first particle
  // Stores the global ids [first, last) only: p.n = last - first, p.base = first, p.total = total();
  // all of them owned ([0, n)) until the caller says otherwise.
  void place(Particles& p, std::size_t first, std::size_t last) const;

 private:
  double h_;
  std::size_t nz_;
  std::vector<double> sx_[2], sy_[2];  // sites of the corner planes (k even) and the body-centre planes
};

// Measured as extent of the particle centres plus a fixed offset calibrated on the undeformed
// rod, so the undeformed rod measures exactly L0 and D0:
//   length   = (max z - min z) + (L0 - initial extent)
//   diameter = 2 (max radius among particles within h/2 of the lowest plane) + (D0 - initial value)
// Each reads the particles this rank owns, [p.first, p.last); over several ranks, min and max
// reduce a value over the ranks (exact, so the readings are the same on any rank count).
struct RodGauge {
  using Reduce = std::function<double(double)>;
  double dz_offset = 0, dd_offset = 0;
  static RodGauge calibrate(const Particles& p, double L0, double D0, const Reduce& min = {}, const Reduce& max = {});
  double length(const Particles& p, const Reduce& min = {}, const Reduce& max = {}) const;
  double face_diameter(const Particles& p, const Reduce& min = {}, const Reduce& max = {}) const;
};

}  // namespace annsph::sph
