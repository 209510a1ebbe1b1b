#include "integrator.hpp"

#include "euler.hpp"
#include "leapfrog.hpp"
#include "leapfrog_total_lagrangian.hpp"
#include "symplectic.hpp"

namespace annsph::run {

std::unique_ptr<Integrator> make_integrator(IntegratorKind kind, bool total_lagrangian) {
  if (total_lagrangian) return kind == IntegratorKind::leapfrog ? std::make_unique<LeapfrogTotalLagrangian>() : nullptr;
  switch (kind) {
    case IntegratorKind::euler: return std::make_unique<ExplicitEuler>();
    case IntegratorKind::symplectic: return std::make_unique<SymplecticEuler>();
    case IntegratorKind::leapfrog: return std::make_unique<Leapfrog>();
  }
  return nullptr;
}

}  // namespace annsph::run
