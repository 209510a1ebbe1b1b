#include "j2.hpp"

#include <algorithm>
#include <cmath>

#include "simd/simd.hpp"
#include "tensor3.hpp"

namespace annsph::material {

using simd::any, simd::kLanes, simd::load, simd::Mask, simd::RealV, simd::select, simd::store;

template <class Real>
Real j2_radial_return(const J2Params& prm, const Real* e, Real* w, Real& ep, Real* S) {
  using std::sqrt, simd::sqrt;
  const double G = prm.shear_modulus();
  for (int k = 0; k < 9; ++k) S[k] = 2 * G * (e[k] - w[k]);
  const Real seq = sqrt(1.5 * ddot(S, S));  // von Mises stress
  const Real Y = prm.yield + prm.hardening * ep;
  const Mask<Real> plastic = !(seq <= Y);  // a NaN takes the plastic path and spreads, as a particle's own result
  if (!any(plastic)) return Real(0);
  // an elastic lane beside plastic ones gets dep = 0: w, S and ep keep their bits, the work is 0
  const Real s = select(plastic, seq, Real(1));
  const Real dep = select(plastic, (s - Y) / (3 * G + prm.hardening), Real(0));
  const Real scale = 1 - 3 * G * dep / s;
  Real work = 0;
  for (int k = 0; k < 9; ++k) {
    const Real dw = 1.5 * dep * S[k] / s;  // flow along the trial deviator
    w[k] += dw;
    S[k] *= scale;
    work += S[k] * dw;
  }
  ep += dep;
  return work;
}

// kLanes consecutive particles at a time; the last block of a rank's range may be partial.
StepStats J2::update(sph::Particles& p, const sph::Tensor& L, double dt) {
  const std::size_t blocks = (p.last - p.first + kLanes - 1) / kLanes;
#pragma omp parallel for schedule(static)
  for (std::size_t blk = 0; blk < blocks; ++blk) {
    const std::size_t i = p.first + blk * kLanes;
    const int n = static_cast<int>(std::min<std::size_t>(kLanes, p.last - i));
    const auto ld = [&](const sph::Field& f) { return load(f, i, n); };
    RealV u[9], w[9], Li[9], e[9], S[9];
    advance_strain_and_rotate(p, L, dt, i, n, u, w, Li);  // (5), (9)
    const RealV tr = (u[0] + u[4] + u[8]) / 3;
    for (int k = 0; k < 9; ++k) e[k] = k % 4 == 0 ? u[k] - tr : u[k];
    RealV ep = ld(ep_);
    const RealV work = j2_radial_return(prm_, e, w, ep, S);
    for (int k = 0; k < 9; ++k) store(p.w[k], i, n, w[k]), store(p.S[k], i, n, S[k]);
    store(ep_, i, n, ep);
    store(p.wdot_work, i, n, prm_.heating_fraction * work / (ld(p.rho) * dt));
  }
  return {};
}

template double j2_radial_return(const J2Params&, const double*, double*, double&, double*);
template RealV j2_radial_return(const J2Params&, const RealV*, RealV*, RealV&, RealV*);

}  // namespace annsph::material
