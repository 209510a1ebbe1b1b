#include "leapfrog.hpp"

namespace annsph::run {

void leapfrog_kick(StepContext& c, double dt, double dt_prev, long steps) {
  PhaseTimer t(c.times.integrate);
  sph::Particles& p = c.p;
  const sph::Rates& r = c.rates;
  // v_{n+1/2} = v_{n-1/2} + a_n (dt_{n-1} + dt_n)/2; the first step starts from v_0 (half kick)
  const double kick = steps == 0 ? 0.5 * dt : 0.5 * (dt_prev + dt);
  const Anvil anvil = c.anvil;
  double* const lost = c.rates.anvil_v2.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = p.first; i < p.last; ++i) {
    const double vz_arrival = p.v[2][i], vt2_arrival = p.v[0][i] * p.v[0][i] + p.v[1][i] * p.v[1][i];
    for (int d = 0; d < 3; ++d) p.v[d][i] += r.dv[d][i] * kick;
    lost[i] = 0;
    anvil.land_velocity(p.x[2][i], p.v[2][i], vz_arrival, dt, lost[i], p.v[0][i], p.v[1][i], vt2_arrival);
  }
}

void leapfrog_drift(StepContext& c, double dt) {
  PhaseTimer t(c.times.integrate);
  sph::Particles& p = c.p;
  const sph::Rates& r = c.rates;
  const Anvil anvil = c.anvil;
#pragma omp parallel for schedule(static)
  for (std::size_t i = p.first; i < p.last; ++i) {
    for (int d = 0; d < 3; ++d) p.x[d][i] += p.v[d][i] * dt;
    p.rho[i] += r.drho[i] * dt;                  // (32)
    p.E[i] += (r.dE[i] + p.wdot_work[i]) * dt;   // (36)
    anvil.clamp(p.x[2][i]);                      // round-off only: the kick put it on the anvil
  }
}

StepResult Leapfrog::advance(StepContext& c, double dt, double dt_prev, long steps) const {
  sph::Particles& p = c.p;
  {
    PhaseTimer t(c.times.sph);
    c.exchange(c.force_fields);
    sph::compute_forces(p, c.neighbours, c.material.deviatoric(), c.correction, c.rates);
  }
  StepResult out;
  leapfrog_kick(c, dt, dt_prev, steps);
  {
    PhaseTimer t(c.times.sph);
    c.exchange({&p.v[0], &p.v[1], &p.v[2]});  // the halo's half-step velocities
    sph::compute_kinematics(p, c.neighbours, c.correction, 0.5 * dt, c.rates);
  }
  {
    PhaseTimer t(c.times.material);
    out.material = c.material.update(p, c.rates.L, dt);
  }
  leapfrog_drift(c, dt);
  return out;
}

}  // namespace annsph::run
