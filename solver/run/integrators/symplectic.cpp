#include "symplectic.hpp"

#include "euler.hpp"

namespace annsph::run {

StepResult SymplecticEuler::advance(StepContext& c, double dt, double, long) const {
  return euler_step(c, dt, Drift::new_velocity);
}

}  // namespace annsph::run
