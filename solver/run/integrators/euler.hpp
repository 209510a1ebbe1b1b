#pragma once
// The article's explicit Euler step: rates of the state at the start of the step, then every
// variable advanced with them (positions with the old velocity).
#include "integrator.hpp"

namespace annsph::run {

class ExplicitEuler : public Integrator {
 public:
  StepResult advance(StepContext& c, double dt, double dt_prev, long steps) const override;
};

// The explicit Euler update, with the drift done with the old velocity (explicit) or the new one
// (symplectic.hpp). Both advance stress and density with the velocity of the start of the step,
// which is why neither is stable much beyond CFL 0.2 (the stress-velocity pair is integrated by
// explicit Euler).
enum class Drift { old_velocity, new_velocity };
StepResult euler_step(StepContext& c, double dt, Drift drift);

}  // namespace annsph::run
