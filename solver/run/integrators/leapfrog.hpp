#pragma once
// Central difference (leapfrog): p.v holds the velocity of the half step. Kick with the forces of
// the current state, then evaluate (32), (36), (37) with that new velocity on the mid-step
// geometry and advance density, energy and stress with them, then drift. The stress-velocity
// pair is then integrated like a symplectic oscillator: stable up to CFL ~ 0.5 for the bulk
// wave, at the price of a second pass over the neighbours.
#include "integrator.hpp"

namespace annsph::run {

class Leapfrog : public Integrator {
 public:
  StepResult advance(StepContext& c, double dt, double dt_prev, long steps) const override;
};

}  // namespace annsph::run
