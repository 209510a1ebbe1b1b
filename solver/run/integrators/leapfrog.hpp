#pragma once
// Central difference (leapfrog): p.v holds the velocity of the half step. Kick with the forces of
// the current state, then evaluate (32), (36), (37) with that new velocity on the mid-step
// geometry and advance density, energy and stress with them, then drift. The stress-velocity
// pair is then integrated like a symplectic oscillator: stable up to CFL ~ 0.5 for the bulk
// wave, at the price of a second pass over the neighbours.
#include "integrator.hpp"

namespace annsph::run {

// The kick (with the anvil's velocity form) and the drift, shared with the total-Lagrangian step
void leapfrog_kick(StepContext& c, double dt, double dt_prev, long steps);
void leapfrog_drift(StepContext& c, double dt);

class Leapfrog : public Integrator {
 public:
  StepResult advance(StepContext& c, double dt, double dt_prev, long steps) const override;
};

}  // namespace annsph::run
