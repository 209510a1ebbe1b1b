#pragma once
// The scene's /material block: the model and its parameters. Each model reads its own keys
// (j2_config.hpp, dislocation/dislocation_config.hpp; the elastic model has only the Poisson
// ratio); /material/poisson reaches every model that uses one, and a block for a model other
// than the chosen one is an error (it would be silently ignored).
#include <memory>
#include <optional>

#include "annsph/common/json_reader.hpp"
#include "dislocation/dislocation_model.hpp"
#include "elastic.hpp"
#include "j2.hpp"
#include "material.hpp"

namespace annsph::material {

enum class MaterialModel { dislocation, j2, elastic };

struct MaterialConfig {
  MaterialModel model = MaterialModel::dislocation;
  DislocationParams dislocation;
  J2Params j2;
  ElasticParams elastic;
};

MaterialConfig parse_material(const JsonReader& block);
const char* name(MaterialModel m);
std::unique_ptr<Material> make_material(const MaterialConfig& c);

}  // namespace annsph::material
