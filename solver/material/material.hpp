#pragma once
// A material advances the deviatoric state of every particle over one step: total strain
// (model.md eq. (5)), plastic strain (9, 10), stress deviator (7), and the plastic heating rate
// that enters the energy equation (36). One class per model, one pair of files each.
#include <cstdint>
#include <memory>
#include <string>

#include "../sph/particles.hpp"

namespace annsph::material {

struct StepStats {
  long substeps = 0;       // local plasticity sub-steps summed over particles
  long unconverged = 0;    // particles whose plasticity hit the sub-step cap
};

class Material {
 public:
  virtual ~Material() = default;
  virtual std::string name() const = 0;
  virtual bool deviatoric() const { return true; }
  // share of the plastic work that becomes heat (the rest is stored in the microstructure)
  virtual double heat_fraction() const { return 1.0; }
  virtual void initialise(sph::Particles& p, std::uint64_t seed) = 0;
  // L: velocity gradient of the step. Writes p.u, p.w, p.S and p.wdot_work.
  virtual StepStats update(sph::Particles& p, const sph::Tensor& L, double dt) = 0;
  // Internal variables for checkpoints, in a fixed order.
  virtual std::vector<sph::Field*> state() { return {}; }
  virtual std::vector<std::string> state_names() const { return {}; }
};

// One particle's u += dt [sym L + u R + R^T u] (5) and co-rotated w (9), as the models' vector loops do
// them with corotate_strains (tensor3.hpp); for the tests and the scalar tools.
void advance_strain_and_rotate(sph::Particles& p, const sph::Tensor& L, double dt, std::size_t i);

}  // namespace annsph::material
