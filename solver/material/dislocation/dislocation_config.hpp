#pragma once
// The dislocation model's scene keys: /material/dislocation/{...} (defaults: Table 1, in
// DislocationParams) and the shared /material/poisson.
#include <optional>

#include "annsph/common/json_reader.hpp"
#include "dislocation_model.hpp"

namespace annsph::material {

DislocationParams parse_dislocation(const std::optional<JsonReader>& block, std::optional<double> poisson);

}  // namespace annsph::material
