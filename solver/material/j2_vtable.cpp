// The key function of J2 (its first virtual function defined out of line): the vtable is emitted
// in this file, which is compiled once, so its entries are the public names of update(), ... that
// dispatch to the ISA level chosen at start-up (cmake/annsph_isa.cmake).
#include "j2.hpp"

namespace annsph::material {

std::string J2::name() const { return "j2"; }

}  // namespace annsph::material
