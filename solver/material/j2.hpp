#pragma once
// Von Mises plasticity with linear isotropic hardening by radial return: the classic
// verification model of the Taylor-bar literature. Constant shear modulus.
#include "material.hpp"

namespace annsph::material {

struct J2Params {
  double youngs_modulus = 117e9;   // Pa
  double poisson = 0.35;
  double yield = 0.4e9;            // Pa
  double hardening = 0.1e9;        // Pa, d(yield)/d(equivalent plastic strain)
  double heating_fraction = 0.9;   // of plastic work that heats
  double shear_modulus() const { return youngs_modulus / (2 * (1 + poisson)); }  // Pa
};

// One radial return on the deviatoric strain e = dev(u) with plastic strain w (both updated in
// place, w gaining the increment) and equivalent plastic strain ep. Returns the plastic work
// density of the step (J/m^3) and writes S. Real: double (one particle), or RealV for kLanes
// particles side by side (solver/simd/simd.hpp); a lane gives the bits it gives alone.
template <class Real>
Real j2_radial_return(const J2Params& prm, const Real* e, Real* w, Real& ep, Real* S);

class J2 : public Material {
 public:
  explicit J2(J2Params prm) : prm_(prm) {}
  // Defined out of line (j2_vtable.cpp) as the class's first such virtual, so the vtable is
  // emitted outside the per-ISA kernel source j2.cpp and calls through it dispatch.
  std::string name() const override;
  double heat_fraction() const override { return prm_.heating_fraction; }
  void initialise(sph::Particles& p, std::uint64_t) override { ep_.assign(p.n, 0.0); }
  StepStats update(sph::Particles& p, const sph::Tensor& L, double dt) override;
  std::vector<sph::Field*> state() override { return {&ep_}; }
  std::vector<std::string> state_names() const override { return {"equivalent_plastic_strain"}; }
  const sph::Field& equivalent_plastic_strain() const { return ep_; }

 private:
  J2Params prm_;
  sph::Field ep_;
};

}  // namespace annsph::material
