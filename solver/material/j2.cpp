#include "j2.hpp"

#include <cmath>

#include "tensor3.hpp"

namespace annsph::material {

double j2_radial_return(const J2Params& prm, const double* e, double* w, double& ep, double* S) {
  const double G = prm.shear_modulus();
  for (int k = 0; k < 9; ++k) S[k] = 2 * G * (e[k] - w[k]);
  const double seq = von_mises(S);
  const double Y = prm.yield + prm.hardening * ep;
  if (seq <= Y) return 0.0;
  const double dep = (seq - Y) / (3 * G + prm.hardening);
  const double scale = 1 - 3 * G * dep / seq;
  double work = 0;
  for (int k = 0; k < 9; ++k) {
    const double dw = 1.5 * dep * S[k] / seq;  // flow along the trial deviator
    w[k] += dw;
    S[k] *= scale;
    work += S[k] * dw;
  }
  ep += dep;
  return work;
}

StepStats J2::update(sph::Particles& p, const sph::Tensor& L, double dt) {
#pragma omp parallel for schedule(static)
  for (std::size_t i = p.first; i < p.last; ++i) {
    advance_strain_and_rotate(p, L, dt, i);
    double e[9], w[9], S[9];
    const double tr = (p.u[0][i] + p.u[4][i] + p.u[8][i]) / 3;
    for (int k = 0; k < 9; ++k) e[k] = p.u[k][i] - (k % 4 == 0 ? tr : 0.0), w[k] = p.w[k][i];
    const double work = j2_radial_return(prm_, e, w, ep_[i], S);
    for (int k = 0; k < 9; ++k) p.w[k][i] = w[k], p.S[k][i] = S[k];
    p.wdot_work[i] = prm_.heating_fraction * work / (p.rho[i] * dt);
  }
  return {};
}

}  // namespace annsph::material
