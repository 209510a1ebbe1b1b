#include "dislocation_model.hpp"

#include <algorithm>
#include <cmath>

#include "../tensor3.hpp"
#include "velocity.hpp"

namespace annsph::material {

template <class Real>
Real burgers_vector(const Real& rho, double m1) {
  using std::cbrt, simd::cbrt;
  return cbrt(4 * m1 / rho) / std::sqrt(2.0);
}

template <class Real>
Real shear_modulus(const Real& K, double mu) {
  return 1.5 * K * (1 - 2 * mu) / (1 + mu);
}

template <class Real>
void stress_deviator(const MaterialPointT<Real>& p, Real* S) {
  for (int k = 0; k < 9; ++k) S[k] = 2 * p.G * (p.e[k] - p.w[k]);
}

template <class Real>
PlasticResultT<Real> advance_plasticity(const DislocationParams& prm, double dt, MaterialPointT<Real>& p) {
  using std::copysign, std::fabs, std::max, std::min, std::sqrt;
  using simd::copysign, simd::fabs, simd::max, simd::min, simd::sqrt;
  PlasticResultT<Real> res;
  const Real b = burgers_vector(p.rho, prm.atom_mass);
  const Real ct = sqrt(p.G / p.rho);
  const Real B = prm.B0 + prm.B1 * p.T;
  Real t = 0;
  Real e_end[9];
  for (int k = 0; k < 9; ++k) e_end[k] = p.e[k];
  // total strain grows linearly over the step; each sub-step sees the strain at its end
  auto strain_at = [&](const Real& time, Real* out) {
    const Real a = time / dt;
    for (int k = 0; k < 9; ++k) out[k] = p.e0[k] + a * (e_end[k] - p.e0[k]);
  };
  Mask<Real> active = t < dt;
  while (any(active)) {
    const Mask<Real> capped = active && res.substeps >= prm.max_substeps;
    res.converged = res.converged && !capped;
    active = active && !capped;
    if (!any(active)) break;
    // the sub-step is chosen with the strain at its start, then applied with the strain at its end
    strain_at(t, p.e);
    Real S[9];
    stress_deviator(p, S);
    Real rhoI_total = p.rhoI[0];
    for (int d = 1; d < kSlipSystems; ++d) rhoI_total += p.rhoI[d];
    const Real Ys = prm.Ys0 + prm.A_I * p.G * b * sqrt(rhoI_total);  // (18), (19)
    const Real threshold = 0.5 * b * Ys;
    Real wdot[9] = {}, dD[kSlipSystems], dI[kSlipSystems];
    for (int d = 0; d < kSlipSystems; ++d) {
      const Real F = b * ddot(p.M[d], S);  // (17)
      const Real Feff = select(fabs(F) > threshold, F - copysign(threshold, F), Real(0));  // (15)
      const Real V = ct * dislocation_velocity_ratio(Real(Feff / (ct * B)));               // (14)
      const Real rD = p.rhoD[d], rI = p.rhoI[d];
      const Real bDV = b * rD * V;
      for (int k = 0; k < 9; ++k) wdot[k] += bDV * p.M[d][k];  // (10)
      const Real Fmult = prm.multiplication_effective_force ? Feff : F;
      const Real QD = prm.k_D * b * rD * fabs(Fmult * V);  // (22): F and V share a sign
      const Real QI = select(rD > prm.rho_free, prm.V_I * (rD - prm.rho_free) * sqrt(rI), Real(0));  // (23)
      const Real QA = 2 * prm.k_A * b * fabs(V) * rD * rD;  // (24)
      const Real QAI = prm.k_A * b * fabs(V) * rD * rI;     // (24)
      dD[d] = QD - QI - QA - QAI - rD * p.divv;             // (20)
      dI[d] = QI - QAI - rI * p.divv;                       // (21)
    }
    // sub-step: plastic strain increment <= fraction of the elastic strain; densities change
    // by at most the same fraction
    Real h = dt - t;
    Real ee = 0, wr = 0;
    for (int k = 0; k < 9; ++k) ee += (p.e[k] - p.w[k]) * (p.e[k] - p.w[k]), wr += wdot[k] * wdot[k];
    ee = sqrt(ee), wr = sqrt(wr);
    const double f = prm.substep_fraction;
    h = select(wr > 0, min(h, f * max(ee, Real(1e-12)) / wr), h);
    for (int d = 0; d < kSlipSystems; ++d) {
      h = select(dD[d] != 0, min(h, f * max(p.rhoD[d], Real(1)) / fabs(dD[d])), h);
      h = select(dI[d] != 0, min(h, f * max(p.rhoI[d], Real(1)) / fabs(dI[d])), h);
    }
    h = max(h, Real(1e-6 * dt));
    h = select(t + h > dt * (1 - 1e-12), dt - t, h);  // 0 in lanes that have reached dt
    h = select(active, h, Real(0));                    // and in lanes stopped at the sub-step cap
    strain_at(t + h, p.e);
    stress_deviator(p, S);
    res.work += ddot(S, wdot) * h;
    for (int k = 0; k < 9; ++k) p.w[k] += wdot[k] * h;
    for (int d = 0; d < kSlipSystems; ++d) {
      p.rhoD[d] = max(p.rhoD[d] + dD[d] * h, Real(0));
      p.rhoI[d] = max(p.rhoI[d] + dI[d] * h, Real(0));
    }
    t += h;
    res.substeps += select(active, Real(1), Real(0));
    active = active && t < dt;
  }
  for (int k = 0; k < 9; ++k) p.e[k] = e_end[k];
  return res;
}

template double burgers_vector(const double&, double);
template RealV burgers_vector(const RealV&, double);
template double shear_modulus(const double&, double);
template RealV shear_modulus(const RealV&, double);
template void stress_deviator(const MaterialPointT<double>&, double*);
template void stress_deviator(const MaterialPointT<RealV>&, RealV*);
template PlasticResultT<double> advance_plasticity(const DislocationParams&, double, MaterialPointT<double>&);
template PlasticResultT<RealV> advance_plasticity(const DislocationParams&, double, MaterialPointT<RealV>&);

}  // namespace annsph::material
