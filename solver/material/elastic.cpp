#include "elastic.hpp"

#include <algorithm>

#include "dislocation/dislocation_model.hpp"
#include "simd/simd.hpp"
#include "tensor3.hpp"

namespace annsph::material {

// kLanes consecutive particles at a time; the last block of a rank's range may be partial.
StepStats Elastic::update(sph::Particles& p, const sph::Tensor& L, double dt) {
  const std::size_t blocks = (p.last - p.first + kLanes - 1) / kLanes;
#pragma omp parallel for schedule(static)
  for (std::size_t blk = 0; blk < blocks; ++blk) {
    const std::size_t i = p.first + blk * kLanes;
    const int n = static_cast<int>(std::min<std::size_t>(kLanes, p.last - i));
    const auto ld = [&](const sph::Field& f) { return load(f, i, n); };
    RealV u[9], w[9], Li[9];
    advance_strain_and_rotate(p, L, dt, i, n, u, w, Li);  // (5), (9)
    const RealV G = fixed_G_ > 0 ? RealV(fixed_G_) : shear_modulus(ld(p.K), poisson_);  // (8)
    const RealV tr = (u[0] + u[4] + u[8]) / 3;
    for (int k = 0; k < 9; ++k) {
      store(p.w[k], i, n, w[k]);
      store(p.S[k], i, n, 2 * G * (k % 4 == 0 ? u[k] - tr : u[k]));  // (7)
    }
    store(p.wdot_work, i, n, RealV(0));
  }
  return {};
}

}  // namespace annsph::material
