// The key function of Elastic (its first virtual function defined out of line): the vtable is
// emitted in this file, which is compiled once, so its entries are the public names of update(),
// ... that dispatch to the ISA level chosen at start-up (cmake/annsph_isa.cmake).
#include "elastic.hpp"

namespace annsph::material {

std::string Elastic::name() const { return "elastic"; }

}  // namespace annsph::material
