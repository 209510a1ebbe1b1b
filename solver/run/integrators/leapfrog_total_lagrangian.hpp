#pragma once
// The central-difference step of Leapfrog (leapfrog.hpp) on the total-Lagrangian sums (sph/total_lagrangian.hpp,
// model.md §6.10): forces from F and the stress at x_n, kick, anvil, then F, dF/dt and the rates on the mid-step
// geometry with the half-step velocity, material update, drift. The reference configuration is the neighbour list's
// build positions, which the simulation keeps for this formulation (it never rebuilds the list).
#include <optional>

#include "../../sph/total_lagrangian.hpp"
#include "integrator.hpp"

namespace annsph::run {

class LeapfrogTotalLagrangian : public Integrator {
 public:
  StepResult advance(StepContext& c, double dt, double dt_prev, long steps) const override;

 private:
  // the reference pairs, from the list: built at the first step, and again when the list was rebuilt (at the same
  // build positions, after particles changed ranks or a restart), which renumbers the local indices
  mutable std::optional<sph::ReferencePairs> reference_;
  mutable long reference_build_ = -1;
};

}  // namespace annsph::run
