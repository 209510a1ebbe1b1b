#include "euler.hpp"

namespace annsph::run {

StepResult ExplicitEuler::advance(StepContext& c, double dt, double, long) const {
  return euler_step(c, dt, Drift::old_velocity);
}

StepResult euler_step(StepContext& c, double dt, Drift drift) {
  sph::Particles& p = c.p;
  const sph::Rates& r = c.rates;
  {
    PhaseTimer t(c.times.sph);
    c.exchange(c.force_fields);
    sph::compute_rates(p, c.neighbours, c.material.deviatoric(), c.correction, c.rates);
  }
  StepResult out;
  {
    PhaseTimer t(c.times.material);
    out.material = c.material.update(p, r.L, dt);
  }
  PhaseTimer t(c.times.integrate);
  const bool euler = drift == Drift::old_velocity;
  const Anvil anvil = c.anvil;
  double* const lost = c.rates.anvil_v2.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = p.first; i < p.last; ++i) {
    const double vz_arrival = p.v[2][i], vt2_arrival = p.v[0][i] * p.v[0][i] + p.v[1][i] * p.v[1][i];
    for (int d = 0; d < 3; ++d) {
      const double v_old = p.v[d][i];
      p.v[d][i] += r.dv[d][i] * dt;
      p.x[d][i] += (euler ? v_old : p.v[d][i]) * dt;  // explicit Euler (article) or symplectic
    }
    p.rho[i] += r.drho[i] * dt;                  // (32)
    p.E[i] += (r.dE[i] + p.wdot_work[i]) * dt;   // (36)
    lost[i] = 0;
    anvil.land_position(p.x[2][i], p.v[2][i], vz_arrival, lost[i], p.v[0][i], p.v[1][i], vt2_arrival);
  }
  return out;
}

}  // namespace annsph::run
