#pragma once
// Dislocation plasticity of one material point (model.md §3-§4): Orowan plastic strain rate (10)
// from 12 slip systems with the quasi-stationary velocity (14-15), Taylor hardening (18-19) and
// the mobile/immobile density kinetics (20-24). Integrated over a global step by adaptive
// explicit mid-point sub-steps whose size keeps each plastic and total strain increment a small
// fraction of the elastic strain and each density change a small fraction of the density, so it
// stays stable and accurate when the step is far longer than the plastic relaxation time.
#include "simd/simd.hpp"
#include "slip_systems.hpp"

namespace annsph::material {

// the kernels' number types and branch helpers (solver/simd/simd.hpp)
using simd::any, simd::kLanes, simd::load, simd::Mask, simd::RealV, simd::select, simd::store;

struct DislocationParams {  // Table 1 (model.md §5.1), SI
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
  bool multiplication_effective_force = true;  // F_eff in (22) (model.md §4.1); false: full F_d
  // thermal softening of the threshold (18b), not the article's (model.md §3.3, §11 D16): off while melt is 0
  double softening_melt_K = 0, softening_reference_K = 294, softening_exponent = 1.09;
  double atom_mass = 63.546 * 1.66053906660e-27;  // kg, for b(rho) (13)
  double substep_fraction = 0.05;
  int max_substeps = 200000;
};

// One material point (Real = double), or kLanes of them side by side (Real = RealV, solver/simd/simd.hpp).
// e0, e, w and every M_d are symmetric: the model reads their upper triangles and keeps w symmetric.
template <class Real>
struct MaterialPointT {
  Real rho = 0, T = 0, divv = 0, G = 0;   // kg/m^3, K, 1/s, Pa
  Real e0[9] = {};                        // deviatoric total strain at the start of the step, in its end frame
  Real e[9] = {};                         // ... and at its end; sub-steps follow the straight path
  Real w[9] = {};                         // plastic strain, evolves
  Real rhoD[kSlipSystems] = {}, rhoI[kSlipSystems] = {};
  Real M[kSlipSystems][9] = {};           // orientation tensors in the sample frame
};
using MaterialPoint = MaterialPointT<double>;

template <class Real>
struct PlasticResultT {
  Real work = 0;      // J/m^3: integral of S : wdot over the step (model.md §4.3)
  Real substeps = 0;  // counted as Real so that each lane keeps its own
  Mask<Real> converged = Mask<Real>(true);  // false: max_substeps reached
};
using PlasticResult = PlasticResultT<double>;

template <class Real>
Real burgers_vector(const Real& rho, double atom_mass);  // (13)
template <class Real>
Real shear_modulus(const Real& K, double poisson);       // (8)

// Stress deviator (7) for the point's strains at the end of the step.
template <class Real>
void stress_deviator(const MaterialPointT<Real>& p, Real* S);

// Sub-steps are chosen per lane; a lane that has reached dt waits with a zero sub-step.
template <class Real>
PlasticResultT<Real> advance_plasticity(const DislocationParams& prm, double dt, MaterialPointT<Real>& p);

}  // namespace annsph::material
