#pragma once
// A time integrator advances the particles this rank owns over one step of a given size: it calls
// the SPH sums (sph/rates.hpp) and the material update (material/), and applies the anvil, writing
// each particle's v^2 the anvil took into rates.anvil_v2 (summed exactly by the caller). One file
// per integrator in this folder; Simulation (run/simulation.hpp) chooses one by the scene's kind and
// does what every step shares (step size, EOS, neighbours, energy accounts, failure checks).
#include <functional>
#include <memory>
#include <vector>

#include "../../material/material.hpp"
#include "../../sph/neighbour_list.hpp"
#include "../../sph/particles.hpp"
#include "../../sph/rates.hpp"
#include "../phase_times.hpp"
#include "anvil.hpp"
#include "integrator_kind.hpp"

namespace annsph::run {

struct StepContext {
  sph::Particles& p;
  sph::Rates& rates;
  const sph::NeighbourList& neighbours;
  material::Material& material;
  sph::Correction correction;
  Anvil anvil;
  // mirrors the given fields of the halo particles (parallel/halo.hpp); a no-op on one rank
  std::function<void(const std::vector<sph::Field*>&)> exchange;
  std::vector<sph::Field*> force_fields;  // what the force pass reads from the halo
  PhaseTimes& times;
};

struct StepResult {
  material::StepStats material;
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  // dt: this step, dt_prev: the previous one (0 before the first), steps: steps done so far.
  virtual StepResult advance(StepContext& c, double dt, double dt_prev, long steps) const = 0;
};

// total_lagrangian: the sums of sph/total_lagrangian.hpp, with the leapfrog step only (nullptr otherwise)
std::unique_ptr<Integrator> make_integrator(IntegratorKind kind, bool total_lagrangian = false);

}  // namespace annsph::run
