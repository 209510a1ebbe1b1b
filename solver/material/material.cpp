#include "material.hpp"

#include "tensor3.hpp"

namespace annsph::material {

void advance_strain_and_rotate(sph::Particles& p, const sph::Tensor& L, double dt, std::size_t i) {
  double Li[9], u[9], w[9];
  for (int k = 0; k < 9; ++k) Li[k] = L[k][i], u[k] = p.u[k][i], w[k] = p.w[k][i];
  corotate_strains(u, w, Li, dt);
  for (int k = 0; k < 9; ++k) p.u[k][i] = u[k], p.w[k][i] = w[k];
}

}  // namespace annsph::material
