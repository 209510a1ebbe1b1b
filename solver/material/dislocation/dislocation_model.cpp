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

namespace {
// eq. (7): S = 2G (e - w)
template <class Real>
void deviator(const Real& G, const Real* e, const Real* w, Real* S) {
  for (int k = 0; k < 9; ++k) S[k] = 2 * G * (e[k] - w[k]);
}
}  // namespace

template <class Real>
void stress_deviator(const MaterialPointT<Real>& p, Real* S) {
  deviator(p.G, p.e, p.w, S);
}

namespace {
// S : M for two symmetric tensors, from their upper triangles (S and every M_d are symmetric; the stress
// deviator and the slip rates are the kernel's hottest products)
template <class Real>
Real ddot_symmetric(const Real* a, const Real* b) {
  return a[0] * b[0] + a[4] * b[4] + a[8] * b[8] + 2 * (a[1] * b[1] + a[2] * b[2] + a[5] * b[5]);
}
constexpr int kUpper[6] = {0, 1, 2, 4, 5, 8};

// wdot is summed over the systems; dD and dI are written system by system (zeroing them cost a memset
// of 1.5 kB per vector evaluation)
template <class Real>
struct Rates {
  Real wdot[9] = {}, dD[kSlipSystems], dI[kSlipSystems];
};

// soft: the thermal softening factor (18b), 1 without it
template <class Real>
Real slip_threshold(const DislocationParams& prm, const Real& G, const Real& b, const Real& soft, const Real* rhoI) {
  using std::sqrt, simd::sqrt;
  Real total = rhoI[0];
  for (int d = 1; d < kSlipSystems; ++d) total += rhoI[d];
  return 0.5 * b * soft * (prm.Ys0 + prm.A_I * G * b * sqrt(total));  // (15), (18), (18b), (19)
}

// (18b): 1 - T*^m, T* = (T - T_ref) / (T_melt - T_ref) clamped to [0, 1]; exactly 1 when off or at T <= T_ref
template <class Real>
Real thermal_softening(const DislocationParams& prm, const Real& T) {
  using std::exp, std::log, std::max, std::min, simd::exp, simd::log, simd::max, simd::min;
  if (prm.softening_melt_K <= 0) return Real(1);
  const Real Ts = min(max((T - prm.softening_reference_K) / (prm.softening_melt_K - prm.softening_reference_K),
                          Real(0)), Real(1));
  // T*^m as exp(m log T*), with log(0) kept finite: the select restores exactly 1 below T_ref
  const Real power = exp(prm.softening_exponent * log(max(Ts, Real(1e-300))));
  return select(Ts > 0, Real(1) - power, Real(1));
}

// (10), (14)-(17), (20)-(24) at the strain e, plastic strain w and densities rD, rI
template <class Real>
Rates<Real> slip_rates(const DislocationParams& prm, const MaterialPointT<Real>& p, const Real& b, const Real& ct,
                       const Real& B, const Real& soft, const Real* e, const Real* w, const Real* rD, const Real* rI) {
  using std::copysign, std::fabs, std::sqrt;
  using simd::copysign, simd::fabs, simd::sqrt;
  Rates<Real> r;
  Real S[9];
  deviator(p.G, e, w, S);
  const Real threshold = slip_threshold(prm, p.G, b, soft, rI);
  Real F[kSlipSystems], Feff[kSlipSystems], zeta[kSlipSystems], u[kSlipSystems];
  for (int d = 0; d < kSlipSystems; ++d) {
    F[d] = b * ddot_symmetric(p.M[d], S);                                                     // (17)
    Feff[d] = select(fabs(F[d]) > threshold, F[d] - copysign(threshold, F[d]), Real(0));  // (15)
    zeta[d] = Feff[d] / (ct * B);
  }
  dislocation_velocity_ratios<kSlipSystems>(zeta, u);  // (14)
  for (int d = 0; d < kSlipSystems; ++d) {
    const Real V = ct * u[d];
    const Real bDV = b * rD[d] * V;
    for (int k : kUpper) r.wdot[k] += bDV * p.M[d][k];  // (10)
    const Real Fmult = prm.multiplication_effective_force ? Feff[d] : F[d];
    const Real QD = prm.k_D * b * rD[d] * fabs(Fmult * V);  // (22): F and V share a sign
    const Real QI = select(rD[d] > prm.rho_free, prm.V_I * (rD[d] - prm.rho_free) * sqrt(rI[d]), Real(0));  // (23)
    const Real QA = 2 * prm.k_A * b * fabs(V) * rD[d] * rD[d];  // (24)
    const Real QAI = prm.k_A * b * fabs(V) * rD[d] * rI[d];     // (24)
    r.dD[d] = QD - QI - QA - QAI - rD[d] * p.divv;              // (20)
    r.dI[d] = QI - QAI - rI[d] * p.divv;                        // (21)
  }
  r.wdot[3] = r.wdot[1], r.wdot[6] = r.wdot[2], r.wdot[7] = r.wdot[5];
  return r;
}

// true where no slip system reaches the threshold at the strain e
template <class Real>
Mask<Real> below_threshold(const DislocationParams& prm, const MaterialPointT<Real>& p, const Real& b, const Real& soft,
                           const Real* e) {
  using std::fabs, simd::fabs;
  Real S[9];
  deviator(p.G, e, p.w, S);
  const Real threshold = slip_threshold(prm, p.G, b, soft, p.rhoI);
  Mask<Real> below(true);
  for (int d = 0; d < kSlipSystems; ++d) below = below && !(fabs(b * ddot_symmetric(p.M[d], S)) > threshold);
  return below;
}
}  // namespace

template <class Real>
PlasticResultT<Real> advance_plasticity(const DislocationParams& prm, double dt, MaterialPointT<Real>& p) {
  using std::fabs, std::max, std::min, std::sqrt;
  using simd::fabs, simd::max, simd::min, simd::sqrt;
  PlasticResultT<Real> res;
  const Real b = burgers_vector(p.rho, prm.atom_mass);
  const Real ct = sqrt(p.G / p.rho);
  const Real B = prm.B0 + prm.B1 * p.T;
  const Real soft = thermal_softening(prm, p.T);
  const double f = prm.substep_fraction;
  Real t = 0;
  Real e_end[9];
  for (int k = 0; k < 9; ++k) e_end[k] = p.e[k];
  // total strain grows linearly over the step (model.md §4.3)
  auto strain_at = [&](const Real& time, Real* out) {
    const Real a = time / dt;
    for (int k = 0; k < 9; ++k) out[k] = p.e0[k] + a * (e_end[k] - p.e0[k]);
  };
  // |F_d| is convex along the straight strain path: below the threshold at both ends, no system flows on the way and
  // the strain needs no sub-steps; otherwise no sub-step may move the strain by more than the fraction f of the
  // elastic strain (floored at the yield strain), or a step that starts elastic jumps past the yield point unrelaxed
  Real e[9];
  strain_at(Real(0), e);
  const Mask<Real> elastic = below_threshold(prm, p, b, soft, e) && below_threshold(prm, p, b, soft, e_end);
  Real erate = 0;
  for (int k = 0; k < 9; ++k) erate += (e_end[k] - p.e0[k]) * (e_end[k] - p.e0[k]);
  erate = sqrt(erate) / dt;
  // the largest h (up to the given one) whose increments at rates r stay within the fractions
  const auto limit = [&](const Rates<Real>& r, const Real& ee, Real h) {
    Real wr = 0;
    for (int k = 0; k < 9; ++k) wr += r.wdot[k] * r.wdot[k];
    wr = sqrt(wr);
    h = select(wr > 0, min(h, f * ee / wr), h);
    for (int d = 0; d < kSlipSystems; ++d) {
      h = select(r.dD[d] != 0, min(h, f * max(p.rhoD[d], Real(1)) / fabs(r.dD[d])), h);
      h = select(r.dI[d] != 0, min(h, f * max(p.rhoI[d], Real(1)) / fabs(r.dI[d])), h);
    }
    return h;
  };
  Mask<Real> active = t < dt;
  while (any(active)) {
    const Mask<Real> capped = active && res.substeps >= prm.max_substeps;
    res.converged = res.converged && !capped;
    active = active && !capped;
    if (!any(active)) break;
    // explicit mid-point: the rates at the sub-step's start choose its size h and predict the half step, whose
    // rates advance it; where those would move more than the fractions allow, h shrinks to their limit and the
    // half step is predicted again (once: the second prediction is from the same start rates)
    strain_at(t, e);
    const Rates<Real> r0 = slip_rates(prm, p, b, ct, B, soft, e, p.w, p.rhoD, p.rhoI);
    Real ee = 0;
    for (int k = 0; k < 9; ++k) ee += (e[k] - p.w[k]) * (e[k] - p.w[k]);
    ee = max(sqrt(ee), Real(1e-12));
    const Real yield_strain = slip_threshold(prm, p.G, b, soft, p.rhoI) / (std::sqrt(2.0) * p.G * b);
    Real h = limit(r0, ee, dt - t);
    h = select(!elastic && erate > 0, min(h, f * max(ee, yield_strain) / erate), h);
    Rates<Real> r = r0;
    Real em[9], wh[9];
    for (int pass = 0; pass < 2; ++pass) {
      h = max(h, Real(1e-6 * dt));
      h = select(t + h > dt * (1 - 1e-12), dt - t, h);  // 0 in lanes that have reached dt
      h = select(active, h, Real(0));                    // and in lanes stopped at the sub-step cap
      Real rDh[kSlipSystems], rIh[kSlipSystems];
      for (int k = 0; k < 9; ++k) wh[k] = p.w[k] + 0.5 * h * r0.wdot[k];
      for (int d = 0; d < kSlipSystems; ++d)
        rDh[d] = max(p.rhoD[d] + 0.5 * h * r0.dD[d], Real(0)), rIh[d] = max(p.rhoI[d] + 0.5 * h * r0.dI[d], Real(0));
      strain_at(t + 0.5 * h, em);
      // a step that stays below the threshold only moves the densities: its lanes keep the start's rates (whether
      // or not their block-mates flow, so a particle's result does not depend on its lane)
      r = r0;
      if (any(active && !elastic)) {
        const Rates<Real> rm = slip_rates(prm, p, b, ct, B, soft, em, wh, rDh, rIh);
        for (int k = 0; k < 9; ++k) r.wdot[k] = select(elastic, r0.wdot[k], rm.wdot[k]);
        for (int d = 0; d < kSlipSystems; ++d)
          r.dD[d] = select(elastic, r0.dD[d], rm.dD[d]), r.dI[d] = select(elastic, r0.dI[d], rm.dI[d]);
      }
      const Real hm = limit(r, ee, h);
      if (pass == 1 || !any(hm < h)) break;
      h = hm;
    }
    // the work at the mid-point stress 2G (e(t + h/2) - w - wdot h / 2): at a fixed strain exactly the elastic
    // energy G |e - w|^2 the increment releases, and in a steady flow the stress that drives it (model.md §4.3)
    Real work = 0;
    for (int k = 0; k < 9; ++k) work += 2 * p.G * (em[k] - p.w[k] - 0.5 * h * r.wdot[k]) * r.wdot[k];
    res.work += work * h;
    for (int k = 0; k < 9; ++k) p.w[k] += r.wdot[k] * h;
    for (int d = 0; d < kSlipSystems; ++d) {
      p.rhoD[d] = max(p.rhoD[d] + r.dD[d] * h, Real(0));
      p.rhoI[d] = max(p.rhoI[d] + r.dI[d] * h, Real(0));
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
