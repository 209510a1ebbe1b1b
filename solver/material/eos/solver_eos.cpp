#include "solver_eos.hpp"

#include <cmath>

#include "annsph/eos/inverse.hpp"

namespace annsph::material {

long LinearEos::evaluate(sph::Particles& p) {
#pragma omp parallel for schedule(static)
  for (std::size_t i = p.first; i < p.last; ++i) {
    const double x = p.rho[i] / rho0_;
    p.P[i] = K0_ * (x - 1);
    p.K[i] = K0_ * x;
    p.T[i] = T0_ + p.E[i] / cv_;
    p.c[i] = std::sqrt(p.K[i] / p.rho[i]);
  }
  return 0;
}

long AnnSolverEos::evaluate(sph::Particles& p) {
  long outside = 0;
  const std::size_t chunk = 4096;  // batched calls per thread, SoA
#pragma omp parallel for schedule(static) reduction(+ : outside)
  for (std::size_t s = p.first; s < p.last; s += chunk) {  // results do not depend on the batch (ann_net.cpp)
    const std::size_t m = std::min(chunk, p.last - s);
    outside += eos_.evaluate({p.rho.data() + s, m}, {p.E.data() + s, m},
                             {{p.P.data() + s, m}, {p.T.data() + s, m}, {p.K.data() + s, m}});
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = p.first; i < p.last; ++i) p.c[i] = std::sqrt(std::max(p.K[i], 0.0) / p.rho[i]);
  return outside;
}

InitialState AnnSolverEos::zero_pressure_state(double T0) const {
  const eos::InverseResult r = eos::solve_rho_E_given_P_T(eos_, 0.0, T0);
  return {r.rho, r.E};
}

}  // namespace annsph::material
