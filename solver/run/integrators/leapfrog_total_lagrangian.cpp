#include "leapfrog_total_lagrangian.hpp"

#include "leapfrog.hpp"

namespace annsph::run {
namespace {

std::vector<sph::Field*> fields_of(sph::Tensor& a, sph::Tensor* b = nullptr) {
  std::vector<sph::Field*> f;
  for (auto& c : a) f.push_back(&c);
  if (b)
    for (auto& c : *b) f.push_back(&c);
  return f;
}

}  // namespace

StepResult LeapfrogTotalLagrangian::advance(StepContext& c, double dt, double dt_prev, long steps) const {
  sph::Particles& p = c.p;
  sph::Rates& r = c.rates;
  {
    PhaseTimer t(c.times.sph);
    if (!reference_ || reference_build_ != c.neighbours.builds()) {
      reference_ = sph::reference_pairs(p, c.neighbours, c.neighbours.build_positions());
      reference_build_ = c.neighbours.builds();
    }
    const sph::ReferencePairs& rp = *reference_;
    c.exchange(c.force_fields);
    sph::tl_deformation(p, rp, 0.0, r.tl_F, nullptr);
    sph::tl_stress(p, r.tl_F, rp, c.material.deviatoric(), r.tl_T);
    std::vector<sph::Field*> halo = fields_of(r.tl_F, &r.tl_T);
    if (p.hourglass_viscous) {
      sph::tl_plastic_flags(p, r);
      halo.push_back(&r.tl_plastic);
    }
    c.exchange(halo);
    sph::tl_forces(p, rp, r.tl_F, r.tl_T, r);
  }
  StepResult out;
  leapfrog_kick(c, dt, dt_prev, steps);
  {
    PhaseTimer t(c.times.sph);
    c.exchange({&p.v[0], &p.v[1], &p.v[2]});
    sph::tl_deformation(p, *reference_, 0.5 * dt, r.tl_F, &r.tl_Fdot);
    c.exchange(fields_of(r.tl_F));
    sph::tl_kinematics(p, *reference_, r.tl_F, r.tl_Fdot, 0.5 * dt, r);
    sph::tl_store_stretch(r.tl_F, p);
  }
  {
    PhaseTimer t(c.times.material);
    out.material = c.material.update(p, r.L, dt);
  }
  leapfrog_drift(c, dt);
  return out;
}

}  // namespace annsph::run
