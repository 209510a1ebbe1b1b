#include "dislocation_material.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "../tensor3.hpp"

namespace annsph::material {

void DislocationMaterial::initialise(sph::Particles& p, std::uint64_t seed) {
  const double rI = prm_.rhoI0_per_system ? prm_.rhoI0 : prm_.rhoI0 / kSlipSystems;
  for (int d = 0; d < kSlipSystems; ++d) {
    rhoD_[d].assign(p.n, prm_.rhoD0);
    rhoI_[d].assign(p.n, rI);
  }
  for (auto& q : Q_) q.assign(p.n, 0.0);
  for (std::size_t i = 0; i < p.n; ++i) {
    double Q[9];
    random_rotation(seed, p.global(i), Q);  // by global id: the same orientation on any rank
    for (int k = 0; k < 9; ++k) Q_[k][i] = Q[k];
  }
}

namespace {
// Q <- exp(-R dt) Q, with R = (L - L^T)/2 (Rodrigues): keeps Q orthogonal (model.md eq. (12)).
template <class Real>
void rotate_orientation(const Real* L, double dt, Real* Q) {
  using std::cos, std::sin, std::sqrt, simd::cos, simd::sin, simd::sqrt;
  const Real wx = 0.5 * (L[5] - L[7]), wy = 0.5 * (L[6] - L[2]), wz = 0.5 * (L[1] - L[3]);
  // R = [[0, wz, -wy], [-wz, 0, wx], [wy, -wx, 0]]; A = -R dt
  const Real zero = 0;
  const Real A[9] = {zero, -wz * dt, wy * dt, wz * dt, zero, -wx * dt, -wy * dt, wx * dt, zero};
  const Real th = sqrt(wx * wx + wy * wy + wz * wz) * dt;
  Real A2[9];
  matmul(A, A, A2);
  const Mask<Real> finite = th > 1e-8;
  const Real ths = select(finite, th, Real(1));  // the series below where th is tiny, and no 0/0
  const Real s = select(finite, sin(ths) / ths, 1 - th * th / 6);
  const Real c = select(finite, (1 - cos(ths)) / (ths * ths), 0.5 - th * th / 24);
  Real E[9];
  for (int k = 0; k < 9; ++k) E[k] = (k % 4 == 0 ? 1.0 : 0.0) + s * A[k] + c * A2[k];
  Real out[9];
  matmul(E, Q, out);
  for (int k = 0; k < 9; ++k) Q[k] = out[k];
}
}  // namespace

// kLanes consecutive particles at a time (solver/simd/simd.hpp); the last block of a rank's range
// may be partial. A block's lanes take their own number of plasticity sub-steps.
StepStats DislocationMaterial::update(sph::Particles& p, const sph::Tensor& L, double dt) {
  const SlipSystems& sys = fcc_slip_systems();
  const std::size_t blocks = (p.last - p.first + kLanes - 1) / kLanes;
  long substeps = 0, unconverged = 0;
  // A block reads and writes some 90 arrays, a cache line or half of one in each: more streams than a hardware
  // prefetcher follows, so unaided its loads wait on memory. The lines kAhead blocks on are asked for in advance.
  constexpr std::size_t kAhead = 4;
  std::vector<const double*> streams;
  for (int k = 0; k < 9; ++k)
    for (const sph::Field* f : std::initializer_list<const sph::Field*>{&p.u[k], &p.w[k], &L[k], &Q_[k], &p.S[k]})
      streams.push_back(f->data());
  for (const sph::Field* f : std::initializer_list<const sph::Field*>{&p.rho, &p.T, &p.K, &p.wdot_work})
    streams.push_back(f->data());
  for (int d = 0; d < kSlipSystems; ++d) streams.push_back(rhoD_[d].data()), streams.push_back(rhoI_[d].data());
#pragma omp parallel reduction(+ : substeps, unconverged)
  {
  MaterialPointT<RealV> mp;  // one per thread: it is large (1.3 kB a lane)
#pragma omp for schedule(dynamic, 64)
  for (std::size_t blk = 0; blk < blocks; ++blk) {
    const std::size_t i = p.first + blk * kLanes;
    const int n = static_cast<int>(std::min<std::size_t>(kLanes, p.last - i));
    if (blk + kAhead < blocks)
      for (const double* f : streams) __builtin_prefetch(f + i + kAhead * kLanes, 1);
    const auto ld = [&](const sph::Field& f) { return load(f, i, n); };
    RealV u[9], w[9], Li[9], Q[9];
    advance_strain_and_rotate(p, L, dt, i, n, u, w, Li);  // (5), (9)
    for (int k = 0; k < 9; ++k) Q[k] = ld(Q_[k]);
    {
      // the step's strain path starts from the start strain in the rotated frame, the frame w is now in:
      // u less this step's stretch increment dt D
      RealV u0[9];
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) u0[3 * a + c] = u[3 * a + c] - dt * 0.5 * (Li[3 * a + c] + Li[3 * c + a]);
      const RealV tr0 = (u0[0] + u0[4] + u0[8]) / 3;
      for (int k = 0; k < 9; ++k) mp.e0[k] = k % 4 == 0 ? u0[k] - tr0 : u0[k];
    }
    rotate_orientation(Li, dt, Q);
    for (int k = 0; k < 9; ++k) store(Q_[k], i, n, Q[k]);
    mp.rho = ld(p.rho);
    mp.T = ld(p.T);
    mp.divv = Li[0] + Li[4] + Li[8];
    mp.G = shear_modulus(ld(p.K), prm_.poisson);
    const RealV tr = (u[0] + u[4] + u[8]) / 3;
    for (int k = 0; k < 9; ++k) mp.e[k] = k % 4 == 0 ? u[k] - tr : u[k], mp.w[k] = w[k];
    for (int d = 0; d < kSlipSystems; ++d) {
      mp.rhoD[d] = ld(rhoD_[d]);
      mp.rhoI[d] = ld(rhoI_[d]);
      // M_d = Q M0_d Q^T = ((Q b)(Q n) + (Q n)(Q b)) / 2: two rotated vectors instead of two 3x3 products
      RealV qb[3], qn[3];
      for (int a = 0; a < 3; ++a) {
        qb[a] = Q[3 * a] * sys.b[d][0] + Q[3 * a + 1] * sys.b[d][1] + Q[3 * a + 2] * sys.b[d][2];
        qn[a] = Q[3 * a] * sys.n[d][0] + Q[3 * a + 1] * sys.n[d][1] + Q[3 * a + 2] * sys.n[d][2];
      }
      for (int a = 0; a < 3; ++a)
        for (int b = a; b < 3; ++b) mp.M[d][3 * a + b] = mp.M[d][3 * b + a] = 0.5 * (qb[a] * qn[b] + qn[a] * qb[b]);
    }
    const PlasticResultT<RealV> r = advance_plasticity(prm_, dt, mp);
    for (int l = 0; l < n; ++l) substeps += static_cast<long>(r.substeps[l]), unconverged += !r.converged[l];
    RealV S[9];
    stress_deviator(mp, S);
    for (int k = 0; k < 9; ++k) store(p.w[k], i, n, mp.w[k]), store(p.S[k], i, n, S[k]);
    for (int d = 0; d < kSlipSystems; ++d) store(rhoD_[d], i, n, mp.rhoD[d]), store(rhoI_[d], i, n, mp.rhoI[d]);
    store(p.wdot_work, i, n, (1 - prm_.eta) * r.work / (mp.rho * dt));  // (36), heating part
  }
  }
  return {substeps, unconverged};
}

std::vector<sph::Field*> DislocationMaterial::state() {
  std::vector<sph::Field*> s;
  for (auto& f : rhoD_) s.push_back(&f);
  for (auto& f : rhoI_) s.push_back(&f);
  for (auto& f : Q_) s.push_back(&f);
  return s;
}

std::vector<std::string> DislocationMaterial::state_names() const {
  std::vector<std::string> n;
  for (int d = 0; d < kSlipSystems; ++d) n.push_back("rhoD_" + std::to_string(d));
  for (int d = 0; d < kSlipSystems; ++d) n.push_back("rhoI_" + std::to_string(d));
  for (int k = 0; k < 9; ++k) n.push_back("Q_" + std::to_string(k));
  return n;
}

}  // namespace annsph::material
