#pragma once
// The article's material: per particle a random lattice orientation (one rotation, rotated by
// the material spin, model.md eq. (12)) and 12 mobile + 12 immobile dislocation densities.
#include <array>

#include "../material.hpp"
#include "dislocation_model.hpp"

namespace annsph::material {

class DislocationMaterial : public Material {
 public:
  explicit DislocationMaterial(DislocationParams prm) : prm_(prm) {}
  double heat_fraction() const override { return 1 - prm_.eta; }
  // Defined out of line (dislocation_material_vtable.cpp) as the class's first such virtual, so
  // the vtable is emitted outside the per-ISA kernel sources and calls through it dispatch.
  std::string name() const override;
  void initialise(sph::Particles& p, std::uint64_t seed) override;
  StepStats update(sph::Particles& p, const sph::Tensor& L, double dt) override;
  std::vector<sph::Field*> state() override;
  std::vector<std::string> state_names() const override;
  const sph::Field& mobile_density(int d) const { return rhoD_[d]; }
  const sph::Field& immobile_density(int d) const { return rhoI_[d]; }
  const std::array<sph::Field, 9>& orientation() const { return Q_; }

 private:
  DislocationParams prm_;
  std::array<sph::Field, kSlipSystems> rhoD_, rhoI_;
  std::array<sph::Field, 9> Q_;
};

}  // namespace annsph::material
