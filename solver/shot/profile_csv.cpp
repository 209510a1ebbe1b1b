#include "profile_csv.hpp"

#include <cstdio>

#include "annsph/common/atomic_file.hpp"

namespace annsph::shot {

void write_profile_csv(const std::string& path, const measure::ShotShape& shape) {
  write_text_atomically(path, [&](std::ostream& o) {
    o << "# final profile D(z) per lattice plane (solver/measure/footprint.hpp); SI units\n"
         "z_m,particles,diameter_centre_radius_m,diameter_mean_caliper_m,diameter_hull_area_m\n";
    char b[160];
    for (const auto& r : shape.profile) {
      std::snprintf(b, sizeof b, "%.9e,%zu,%.9e,%.9e,%.9e\n", r.z, r.count, r.d.centre, r.d.caliper, r.d.area);
      o << b;
    }
  });
}

}  // namespace annsph::shot
