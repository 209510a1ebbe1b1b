#pragma once
// The j2 model's scene keys: /material/j2/{youngs_modulus_Pa, poisson, yield_Pa, hardening_Pa,
// heating_fraction}; defaults in J2Params.
#include <optional>

#include "annsph/common/json_reader.hpp"
#include "j2.hpp"

namespace annsph::material {

// poisson: /material/poisson when the scene gives it (then /material/j2/poisson must not be given)
J2Params parse_j2(const std::optional<JsonReader>& block, std::optional<double> poisson);

}  // namespace annsph::material
