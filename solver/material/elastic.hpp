#pragma once
// Hooke's law for the deviator (model.md eq. (7)) with G from the EOS bulk modulus (8): no plasticity.
#include "material.hpp"

namespace annsph::material {

struct ElasticParams {
  double poisson = 0.34;  // G from K (model.md eq. (8))
  double fixed_G = 0;     // Pa; > 0: this shear modulus instead
};

class Elastic : public Material {
 public:
  explicit Elastic(ElasticParams prm) : poisson_(prm.poisson), fixed_G_(prm.fixed_G) {}
  // Defined out of line (elastic_vtable.cpp), so the vtable is emitted outside the per-ISA kernel
  // source elastic.cpp and calls through it dispatch.
  std::string name() const override;
  void initialise(sph::Particles&, std::uint64_t) override {}
  StepStats update(sph::Particles& p, const sph::Tensor& L, double dt) override;

 private:
  double poisson_, fixed_G_;
};

}  // namespace annsph::material
