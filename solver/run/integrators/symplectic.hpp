#pragma once
// The symplectic Euler step: as the explicit one (euler.hpp), but positions drift with the new
// velocity. Stress and density still advance with the old one (unstable beyond CFL ~0.2).
#include "integrator.hpp"

namespace annsph::run {

class SymplecticEuler : public Integrator {
 public:
  StepResult advance(StepContext& c, double dt, double dt_prev, long steps) const override;
};

}  // namespace annsph::run
