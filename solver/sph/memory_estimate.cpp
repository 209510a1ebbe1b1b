#include "memory_estimate.hpp"

#include <unistd.h>

#include <algorithm>
#include <numbers>

namespace annsph::sph {

double rod_particle_count(double length_m, double diameter_m, double spacing_m) {
  const double volume = std::numbers::pi / 4 * diameter_m * diameter_m * length_m;
  return 2 * volume / (spacing_m * spacing_m * spacing_m);
}

double shot_memory_bytes(double particles) {
  constexpr double kPerParticle = 1600, kBase = 64e6;
  return kBase + kPerParticle * particles;
}

double shot_memory_bytes(double length_m, double diameter_m, double spacing_m, int ranks) {
  const double n = rod_particle_count(length_m, diameter_m, spacing_m);
  if (ranks <= 1) return shot_memory_bytes(n);
  const double planes = std::max(1.0, length_m / (spacing_m / 2));
  const double halo = std::min(n, 10 * n / planes);
  return ranks * shot_memory_bytes(n / ranks + halo);
}

double machine_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && size > 0 ? static_cast<double>(pages) * static_cast<double>(size) : 0.0;
}

}  // namespace annsph::sph
