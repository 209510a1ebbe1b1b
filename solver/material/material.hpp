#pragma once
// A material advances the deviatoric state of every particle over one step: total strain
// (model.md eq. (5)), plastic strain (9, 10), stress deviator (7), and the plastic heating rate
// that enters the energy equation (36). One class per model, one pair of files each.
#include <cstdint>
#include <memory>
#include <string>

#include "../simd/simd.hpp"
#include "../sph/particles.hpp"
#include "tensor3.hpp"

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

// One particle's u += dt [sym L + u R + R^T u] (5) and co-rotated w (9), stored in p; for the tests and the
// scalar tools.
void advance_strain_and_rotate(sph::Particles& p, const sph::Tensor& L, double dt, std::size_t i);

// The same for the particles [i, i + n) of a model's vector loop (n <= kLanes): u is stored in p; the step's
// L and the co-rotated w, which the model flows and stores, are returned with u.
inline void advance_strain_and_rotate(sph::Particles& p, const sph::Tensor& L, double dt, std::size_t i, int n,
                                      simd::RealV* u, simd::RealV* w, simd::RealV* Li) {
  for (int k = 0; k < 9; ++k) u[k] = simd::load(p.u[k], i, n), w[k] = simd::load(p.w[k], i, n), Li[k] = simd::load(L[k], i, n);
  corotate_strains(u, w, Li, dt);
  for (int k = 0; k < 9; ++k) simd::store(p.u[k], i, n, u[k]);
}

}  // namespace annsph::material
