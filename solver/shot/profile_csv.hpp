#pragma once
// DIR/profile.csv: the final profile D(z) per lattice plane by every diameter estimator (SI units).
#include <string>

#include "../measure/shot_shape.hpp"

namespace annsph::shot {

void write_profile_csv(const std::string& path, const measure::ShotShape& shape);  // atomically

}  // namespace annsph::shot
