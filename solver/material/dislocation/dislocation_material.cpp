#include "dislocation_material.hpp"

#include <cmath>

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
    random_rotation(seed, i, Q);
    for (int k = 0; k < 9; ++k) Q_[k][i] = Q[k];
  }
}

namespace {
// Q <- exp(-R dt) Q, with R = (L - L^T)/2 (Rodrigues): keeps Q orthogonal (MODEL.md 12).
void rotate_orientation(const double* L, double dt, double* Q) {
  const double wx = 0.5 * (L[5] - L[7]), wy = 0.5 * (L[6] - L[2]), wz = 0.5 * (L[1] - L[3]);
  // R = [[0, wz, -wy], [-wz, 0, wx], [wy, -wx, 0]]; A = -R dt
  double A[9] = {0, -wz * dt, wy * dt, wz * dt, 0, -wx * dt, -wy * dt, wx * dt, 0};
  const double th = std::sqrt(wx * wx + wy * wy + wz * wz) * dt;
  double E[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, A2[9];
  matmul(A, A, A2);
  const double s = th > 1e-8 ? std::sin(th) / th : 1 - th * th / 6;
  const double c = th > 1e-8 ? (1 - std::cos(th)) / (th * th) : 0.5 - th * th / 24;
  for (int k = 0; k < 9; ++k) E[k] += s * A[k] + c * A2[k];
  double out[9];
  matmul(E, Q, out);
  for (int k = 0; k < 9; ++k) Q[k] = out[k];
}
}  // namespace

StepStats DislocationMaterial::update(sph::Particles& p, const sph::Tensor& L, double dt) {
  const SlipSystems& sys = fcc_slip_systems();
  long substeps = 0, unconverged = 0;
#pragma omp parallel reduction(+ : substeps, unconverged)
  {
  MaterialPoint mp;  // one per thread: its constructor zeroes 1.3 kB, 3 % of a step when done per particle
#pragma omp for schedule(dynamic, 256)
  for (std::size_t i = p.first; i < p.last; ++i) {
    {
      const double tr0 = (p.u[0][i] + p.u[4][i] + p.u[8][i]) / 3;
      for (int k = 0; k < 9; ++k) mp.e0[k] = p.u[k][i] - (k % 4 == 0 ? tr0 : 0.0);
    }
    advance_strain_and_rotate(p, L, dt, i);
    double Li[9], Q[9];
    for (int k = 0; k < 9; ++k) Li[k] = L[k][i], Q[k] = Q_[k][i];
    rotate_orientation(Li, dt, Q);
    for (int k = 0; k < 9; ++k) Q_[k][i] = Q[k];
    mp.rho = p.rho[i];
    mp.T = p.T[i];
    mp.divv = Li[0] + Li[4] + Li[8];
    mp.G = shear_modulus(p.K[i], prm_.poisson);
    const double tr = (p.u[0][i] + p.u[4][i] + p.u[8][i]) / 3;
    for (int k = 0; k < 9; ++k) mp.e[k] = p.u[k][i] - (k % 4 == 0 ? tr : 0.0), mp.w[k] = p.w[k][i];
    for (int d = 0; d < kSlipSystems; ++d) {
      mp.rhoD[d] = rhoD_[d][i];
      mp.rhoI[d] = rhoI_[d][i];
      // M_d = Q M0_d Q^T = ((Q b)(Q n) + (Q n)(Q b)) / 2: two rotated vectors instead of two 3x3 products
      double qb[3], qn[3];
      for (int a = 0; a < 3; ++a) {
        qb[a] = Q[3 * a] * sys.b[d][0] + Q[3 * a + 1] * sys.b[d][1] + Q[3 * a + 2] * sys.b[d][2];
        qn[a] = Q[3 * a] * sys.n[d][0] + Q[3 * a + 1] * sys.n[d][1] + Q[3 * a + 2] * sys.n[d][2];
      }
      for (int a = 0; a < 3; ++a)
        for (int b = a; b < 3; ++b) mp.M[d][3 * a + b] = mp.M[d][3 * b + a] = 0.5 * (qb[a] * qn[b] + qn[a] * qb[b]);
    }
    const PlasticResult r = advance_plasticity(prm_, dt, mp);
    substeps += r.substeps;
    unconverged += !r.converged;
    for (int k = 0; k < 9; ++k) p.w[k][i] = mp.w[k];
    double S[9];
    stress_deviator(mp, S);
    for (int k = 0; k < 9; ++k) p.S[k][i] = S[k];
    for (int d = 0; d < kSlipSystems; ++d) rhoD_[d][i] = mp.rhoD[d], rhoI_[d][i] = mp.rhoI[d];
    p.wdot_work[i] = (1 - prm_.eta) * r.work / (p.rho[i] * dt);  // (36), heating part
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
