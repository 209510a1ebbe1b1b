#pragma once
// Hooke's law for the deviator (MODEL.md 7) with G from the EOS bulk modulus (8): no plasticity.
#include "material.hpp"

namespace annsph::material {

class Elastic : public Material {
 public:
  explicit Elastic(double poisson, double fixed_G = 0) : poisson_(poisson), fixed_G_(fixed_G) {}
  std::string name() const override { return "elastic"; }
  void initialise(sph::Particles&, std::uint64_t) override {}
  StepStats update(sph::Particles& p, const sph::Tensor& L, double dt) override;

 private:
  double poisson_, fixed_G_;
};

}  // namespace annsph::material
