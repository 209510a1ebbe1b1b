#include "material.hpp"

#include "tensor3.hpp"

namespace annsph::material {

void advance_strain_and_rotate(sph::Particles& p, const sph::Tensor& L, double dt, std::size_t i) {
  double Li[9], u[9], w[9], ru[9], rw[9];
  for (int k = 0; k < 9; ++k) Li[k] = L[k][i], u[k] = p.u[k][i], w[k] = p.w[k][i];
  corotation_rate(u, Li, ru);
  corotation_rate(w, Li, rw);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const int k = 3 * a + b;
      p.u[k][i] = u[k] + dt * (0.5 * (Li[k] + Li[3 * b + a]) + ru[k]);
      p.w[k][i] = w[k] + dt * rw[k];
    }
}

}  // namespace annsph::material
