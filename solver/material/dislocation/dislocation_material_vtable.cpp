// The key function of DislocationMaterial (its first virtual function defined out of line): the
// vtable is emitted in this file, which is compiled once, so its entries are the public names of
// initialise(), update(), ... that dispatch to the ISA level chosen at start-up
// (cmake/annsph_isa.cmake). Dimensionless: no physics here.
#include "dislocation_material.hpp"

namespace annsph::material {

std::string DislocationMaterial::name() const { return "dislocation"; }

}  // namespace annsph::material
