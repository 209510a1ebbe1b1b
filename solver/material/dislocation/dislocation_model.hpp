#pragma once
// Dislocation plasticity of one material point (MODEL.md 3-4): Orowan plastic strain rate (10)
// from 12 slip systems with the quasi-stationary velocity (14-15), Taylor hardening (18-19) and
// the mobile/immobile density kinetics (20-24). Integrated over a global step by adaptive
// sub-steps whose size keeps each plastic strain increment a small fraction of the elastic
// strain and each density change a small fraction of the density, so it stays stable and
// accurate when the step is far longer than the plastic relaxation time.
#include "slip_systems.hpp"

namespace annsph::material {

struct DislocationParams {  // Table 1 (MODEL.md 5), SI
  double B0 = 0.45e-5, B1 = 2.5e-8;  // B = B0 + B1 T, Pa s
  double poisson = 0.34;
  double Ys0 = 30e6;                 // Pa
  double A_I = 3;
  double V_I = 2;                    // m/s
  double k_D = 7.8e16;               // 1/J  (= eta / 8 eV)
  double k_A = 5;
  double eta = 0.1;                  // fraction of plastic work stored in dislocations
  double rho_free = 1e11;            // m^-2
  double rhoD0 = 1e11;               // m^-2 per system
  double rhoI0 = 1e13;               // m^-2, per system or in total (see rhoI0_per_system)
  bool rhoI0_per_system = true;
  bool multiplication_effective_force = true;  // F_eff in (22) (MODEL.md reading); false: full F_d
  double atom_mass = 63.546 * 1.66053906660e-27;  // kg, for b(rho) (13)
  double substep_fraction = 0.05;
  int max_substeps = 200000;
};

struct MaterialPoint {
  double rho = 0, T = 0, divv = 0, G = 0;   // kg/m^3, K, 1/s, Pa
  double e0[9] = {0};                       // deviatoric total strain dev(u) at the start of the step
  double e[9] = {0};                        // ... and at its end; sub-steps follow the straight path
  double w[9] = {0};                        // plastic strain, evolves
  double rhoD[kSlipSystems] = {0}, rhoI[kSlipSystems] = {0};
  double M[kSlipSystems][9] = {{0}};        // orientation tensors in the sample frame
};

struct PlasticResult {
  double work = 0;    // J/m^3: integral of S : wdot over the step
  int substeps = 0;
  bool converged = true;  // false: max_substeps reached
};

double burgers_vector(double rho, double atom_mass);  // (13)
double shear_modulus(double K, double poisson);       // (8)

// Stress deviator (7) for the point's strains at the end of the step.
void stress_deviator(const MaterialPoint& p, double* S);

PlasticResult advance_plasticity(const DislocationParams& prm, double dt, MaterialPoint& p);

}  // namespace annsph::material
