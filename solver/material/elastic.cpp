#include "elastic.hpp"

#include "dislocation/dislocation_model.hpp"

namespace annsph::material {

StepStats Elastic::update(sph::Particles& p, const sph::Tensor& L, double dt) {
#pragma omp parallel for schedule(static)
  for (std::size_t i = p.first; i < p.last; ++i) {
    advance_strain_and_rotate(p, L, dt, i);
    const double G = fixed_G_ > 0 ? fixed_G_ : shear_modulus(p.K[i], poisson_);
    const double tr = (p.u[0][i] + p.u[4][i] + p.u[8][i]) / 3;
    for (int k = 0; k < 9; ++k) p.S[k][i] = 2 * G * (p.u[k][i] - (k % 4 == 0 ? tr : 0.0));
    p.wdot_work[i] = 0;
  }
  return {};
}

}  // namespace annsph::material
