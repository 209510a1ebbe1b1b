#include "viscosity_reconstruction.hpp"

namespace annsph::sph {

void store_strain_rate(const Particles& p, const Tensor& L, std::array<Field, 6>& D) {
#pragma omp parallel for schedule(static)
  for (std::size_t i = p.first; i < p.last; ++i) {
    D[0][i] = L[0][i], D[3][i] = L[4][i], D[5][i] = L[8][i];
    D[1][i] = 0.5 * (L[1][i] + L[3][i]);
    D[2][i] = 0.5 * (L[2][i] + L[6][i]);
    D[4][i] = 0.5 * (L[5][i] + L[7][i]);
  }
}

}  // namespace annsph::sph
