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
// density of the step (J/m^3) and writes S.
double j2_radial_return(const J2Params& prm, const double* e, double* w, double& ep, double* S);

class J2 : public Material {
 public:
  explicit J2(J2Params prm) : prm_(prm) {}
  double heat_fraction() const override { return prm_.heating_fraction; }
  std::string name() const override { return "j2"; }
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
