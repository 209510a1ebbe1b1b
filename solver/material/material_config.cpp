#include "material_config.hpp"

#include <string>

#include "dislocation/dislocation_config.hpp"
#include "dislocation/dislocation_material.hpp"
#include "j2_config.hpp"

namespace annsph::material {

const char* name(MaterialModel m) {
  switch (m) {
    case MaterialModel::dislocation: return "dislocation";
    case MaterialModel::j2: return "j2";
    case MaterialModel::elastic: return "elastic";
  }
  return "";
}

MaterialConfig parse_material(const JsonReader& m) {
  m.reject_unknown({"model", "poisson", "dislocation", "j2"});
  MaterialConfig c;
  const std::string model = m.one_of("model", {"dislocation", "j2", "elastic"});
  c.model = model == "dislocation" ? MaterialModel::dislocation : model == "j2" ? MaterialModel::j2 : MaterialModel::elastic;
  for (const char* block : {"dislocation", "j2"})
    if (m.has(block) && model != block) m.fail(block, std::string("no such block with /material/model ") + model);
  std::optional<double> poisson;
  if (m.has("poisson")) poisson = m.in_range("poisson", 0.0, 0.4999);
  c.dislocation = parse_dislocation(m.optional_child("dislocation"), poisson);
  c.j2 = parse_j2(m.optional_child("j2"), poisson);
  if (poisson) c.elastic.poisson = *poisson;
  return c;
}

std::unique_ptr<Material> make_material(const MaterialConfig& c) {
  switch (c.model) {
    case MaterialModel::dislocation: return std::make_unique<DislocationMaterial>(c.dislocation);
    case MaterialModel::j2: return std::make_unique<J2>(c.j2);
    case MaterialModel::elastic: return std::make_unique<Elastic>(c.elastic);
  }
  return nullptr;
}

}  // namespace annsph::material
