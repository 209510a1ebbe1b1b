#include "integrator.hpp"

#include "euler.hpp"
#include "leapfrog.hpp"
#include "symplectic.hpp"

namespace annsph::run {

std::unique_ptr<Integrator> make_integrator(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::euler: return std::make_unique<ExplicitEuler>();
    case IntegratorKind::symplectic: return std::make_unique<SymplecticEuler>();
    case IntegratorKind::leapfrog: return std::make_unique<Leapfrog>();
  }
  return nullptr;
}

}  // namespace annsph::run
