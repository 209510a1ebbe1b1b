#include "dislocation_model.hpp"

#include <algorithm>
#include <cmath>

#include "../tensor3.hpp"
#include "velocity.hpp"

namespace annsph::material {

double burgers_vector(double rho, double m1) { return std::cbrt(4 * m1 / rho) / std::sqrt(2.0); }

double shear_modulus(double K, double mu) { return 1.5 * K * (1 - 2 * mu) / (1 + mu); }

void stress_deviator(const MaterialPoint& p, double* S) {
  for (int k = 0; k < 9; ++k) S[k] = 2 * p.G * (p.e[k] - p.w[k]);
}

PlasticResult advance_plasticity(const DislocationParams& prm, double dt, MaterialPoint& p) {
  PlasticResult res;
  const double b = burgers_vector(p.rho, prm.atom_mass);
  const double ct = std::sqrt(p.G / p.rho);
  const double B = prm.B0 + prm.B1 * p.T;
  double t = 0;
  double e_end[9];
  for (int k = 0; k < 9; ++k) e_end[k] = p.e[k];
  // total strain grows linearly over the step; each sub-step sees the strain at its end
  auto strain_at = [&](double time, double* out) {
    const double a = time / dt;
    for (int k = 0; k < 9; ++k) out[k] = p.e0[k] + a * (e_end[k] - p.e0[k]);
  };
  while (t < dt) {
    if (res.substeps >= prm.max_substeps) {
      res.converged = false;
      break;
    }
    // the sub-step is chosen with the strain at its start, then applied with the strain at its end
    strain_at(t, p.e);
    double S[9];
    stress_deviator(p, S);
    double rhoI_total = 0;
    for (int d = 0; d < kSlipSystems; ++d) rhoI_total += p.rhoI[d];
    const double Ys = prm.Ys0 + prm.A_I * p.G * b * std::sqrt(rhoI_total);  // (18), (19)
    const double threshold = 0.5 * b * Ys;
    double wdot[9] = {0}, dD[kSlipSystems], dI[kSlipSystems];
    for (int d = 0; d < kSlipSystems; ++d) {
      const double F = b * ddot(p.M[d], S);  // (17)
      const double Feff = std::fabs(F) > threshold ? F - std::copysign(threshold, F) : 0.0;  // (15)
      const double V = ct * dislocation_velocity_ratio(Feff / (ct * B));                      // (14)
      const double rD = p.rhoD[d], rI = p.rhoI[d];
      for (int k = 0; k < 9; ++k) wdot[k] += b * p.M[d][k] * rD * V;  // (10)
      const double Fmult = prm.multiplication_effective_force ? Feff : F;
      const double QD = prm.k_D * b * rD * std::fabs(Fmult * V);               // (22): F and V share a sign
      const double QI = rD > prm.rho_free ? prm.V_I * (rD - prm.rho_free) * std::sqrt(rI) : 0.0;  // (23)
      const double QA = 2 * prm.k_A * b * std::fabs(V) * rD * rD;             // (24)
      const double QAI = prm.k_A * b * std::fabs(V) * rD * rI;                // (24)
      dD[d] = QD - QI - QA - QAI - rD * p.divv;                               // (20)
      dI[d] = QI - QAI - rI * p.divv;                                         // (21)
    }
    // sub-step: plastic strain increment <= fraction of the elastic strain; densities change
    // by at most the same fraction
    double h = dt - t;
    double ee = 0, wr = 0;
    for (int k = 0; k < 9; ++k) ee += (p.e[k] - p.w[k]) * (p.e[k] - p.w[k]), wr += wdot[k] * wdot[k];
    ee = std::sqrt(ee), wr = std::sqrt(wr);
    const double f = prm.substep_fraction;
    if (wr > 0) h = std::min(h, f * std::max(ee, 1e-12) / wr);
    for (int d = 0; d < kSlipSystems; ++d) {
      if (dD[d] != 0) h = std::min(h, f * std::max(p.rhoD[d], 1.0) / std::fabs(dD[d]));
      if (dI[d] != 0) h = std::min(h, f * std::max(p.rhoI[d], 1.0) / std::fabs(dI[d]));
    }
    h = std::max(h, 1e-6 * dt);
    if (t + h > dt * (1 - 1e-12)) h = dt - t;
    strain_at(t + h, p.e);
    stress_deviator(p, S);
    res.work += ddot(S, wdot) * h;
    for (int k = 0; k < 9; ++k) p.w[k] += wdot[k] * h;
    for (int d = 0; d < kSlipSystems; ++d) {
      p.rhoD[d] = std::max(p.rhoD[d] + dD[d] * h, 0.0);
      p.rhoI[d] = std::max(p.rhoI[d] + dI[d] * h, 0.0);
    }
    t += h;
    ++res.substeps;
  }
  for (int k = 0; k < 9; ++k) p.e[k] = e_end[k];
  return res;
}

}  // namespace annsph::material
