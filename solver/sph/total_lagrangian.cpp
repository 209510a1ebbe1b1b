#include "total_lagrangian.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "../material/tensor3.hpp"
#include "kernel.hpp"

namespace annsph::sph {
namespace {

using material::determinant;
using material::inverse;
using material::matmul;

inline void load(const Tensor& t, std::size_t i, double a[9]) {
  for (int k = 0; k < 9; ++k) a[k] = t[k][i];
}

// the smallest singular value of F: the square root of C = F^T F's smallest eigenvalue (closed form for a symmetric
// 3x3 matrix, O. K. Smith 1961)
double smallest_stretch(const double F[9]) {
  double C[9];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) C[3 * a + b] = F[a] * F[b] + F[3 + a] * F[3 + b] + F[6 + a] * F[6 + b];
  const double q = (C[0] + C[4] + C[8]) / 3;
  const double p1 = C[1] * C[1] + C[2] * C[2] + C[5] * C[5];
  const double p2 = (C[0] - q) * (C[0] - q) + (C[4] - q) * (C[4] - q) + (C[8] - q) * (C[8] - q) + 2 * p1;
  double lambda = q;
  if (p2 > 1e-30 * q * q) {
    const double pp = std::sqrt(p2 / 6);
    double B[9];
    for (int k = 0; k < 9; ++k) B[k] = (C[k] - (k % 4 == 0 ? q : 0.0)) / pp;
    const double r = std::clamp(determinant(B) / 2, -1.0, 1.0);
    const double phi = std::acos(r) / 3;
    lambda = q + 2 * pp * std::cos(phi + 2 * kPi / 3);  // the smallest of the three
  }
  return std::sqrt(std::max(lambda, 0.0));
}

double reference_volume(const Particles& p) { return 0.5 * p.h * p.h * p.h; }  // the BCC lattice's (model.md §6.1)

// The pair's viscous (34) and hourglass (45) force on i from j, at the current separation dx = x_i - x_j, with
// dX = X_i - X_j, R = |dX|; Fi, Fj the two deformation gradients. Returns the force (N) in fv.
struct PairDamping {
  double m, h, V0, eps2, fs, alpha, beta, hg;  // fs: the kernel normalisation (34) uses
  const double* plastic;                       // (45b)'s flags (Rates::tl_plastic), null for (45) everywhere
  bool on() const { return alpha > 0 || beta > 0 || hg > 0; }
  // pair k of rp, dx and dv at the pass's geometry
  void operator()(const Particles& p, const ReferencePairs& rp, std::size_t i, std::size_t k, const double dx[3],
                  const double dv[3], const double Fi[9], const double Fj[9], double fv[3]) const {
    const std::size_t j = rp.j[k];
    const double R = rp.R[k], dX[3] = {rp.dX[0][k], rp.dX[1][k], rp.dX[2][k]};
    const double r2 = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2], r = std::sqrt(r2);
    const double va = dv[0] * dx[0] + dv[1] * dx[1] + dv[2] * dx[2];
    fv[0] = fv[1] = fv[2] = 0;
    const double theta = r > 0 ? -h * va / (r2 + eps2) : 0.0;
    // (34)'s force for the pair's Theta, with the reference kernel's gradient magnitude |f(R)| R along dx / r
    const auto viscous = [&](double Theta) {
      const double f = fs * rp.f[k] * R / r;
      for (int c = 0; c < 3; ++c) fv[c] -= m * m * f * Theta * dx[c];
    };
    if (va < 0 && r > 0) viscous(theta * (alpha * (p.c[i] + p.c[j]) + 2 * beta * theta) / (p.rho[i] + p.rho[j]));
    if (hg > 0 && r > 0) {
      // (45): the separation the two particles' F predict, (F_i + F_j) X_ji / 2, against the one they have (x_ji)
      double delta = 0, err2 = 0;
      for (int c = 0; c < 3; ++c) {
        const double predicted = -0.5 * ((Fi[3 * c] + Fj[3 * c]) * dX[0] + (Fi[3 * c + 1] + Fj[3 * c + 1]) * dX[1] +
                                         (Fi[3 * c + 2] + Fj[3 * c + 2]) * dX[2]);
        delta += (predicted + dx[c]) * -dx[c];
        err2 += (predicted + dx[c]) * (predicted + dx[c]);
      }
      delta /= r;
      if (plastic && (plastic[i] > 0 || plastic[j] > 0)) {
        // (45b): a stiffness scaled by the bulk modulus would resist the plastic flow itself; a viscosity on the
        // error's growth damps the mode and leaves the flow to the stress
        const double eps = std::sqrt(err2) / R;  // no floor (LAMMPS' 0.05): zero on a linear motion
        if (va * delta < 0) viscous(eps * hg * theta * (p.c[i] + p.c[j]) / (p.rho[i] + p.rho[j]));
        return;
      }
      const double K = 0.5 * (p.rho[i] * p.c[i] * p.c[i] + p.rho[j] * p.c[j] * p.c[j]);
      const double mag = hg * K * V0 * V0 * rp.W[k] * delta / (R * R);
      for (int c = 0; c < 3; ++c) fv[c] += mag * dx[c] / r;  // delta > 0: closer than F predicts, pushed apart
    }
  }
};

PairDamping damping(const Particles& p, const Rates& r) {
  const double h = p.h;
  return {p.mass,      h,          reference_volume(p), 0.01 * h * h, p.kernel_scale, p.av_alpha, p.av_beta,
          p.hourglass, p.hourglass_viscous ? r.tl_plastic.data() : nullptr};
}

}  // namespace

ReferencePairs reference_pairs(const Particles& p, const NeighbourList& nl, const Vec3Field& X) {
  ReferencePairs rp;
  rp.first = p.first;
  const std::size_t own = p.last - p.first;
  const double h = p.h, rmax2 = 4 * h * h, fp = kernel_f_prefactor(h), V0 = reference_volume(p);
  rp.offset.assign(own + 1, 0);
  for (std::size_t k = 0; k < own; ++k) {  // the pairs, in list order
    const std::size_t i = p.first + k;
    for (const std::uint32_t j : nl.neighbours(i)) {
      const double d[3] = {X[0][i] - X[0][j], X[1][i] - X[1][j], X[2][i] - X[2][j]};
      const double R2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      if (!(R2 < rmax2)) continue;
      const double R = std::sqrt(R2);
      rp.j.push_back(j);
      for (int c = 0; c < 3; ++c) rp.dX[c].push_back(d[c]);
      rp.R.push_back(R), rp.f.push_back(fp * kernel_f_shape(R / h)), rp.W.push_back(kernel_W(R, h));
    }
    rp.offset[k + 1] = rp.j.size();
  }
  for (auto& s : rp.shape) s.assign(p.n, 0.0);
  for (auto& c : rp.g) c.assign(rp.j.size(), 0.0);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < own; ++k) {
    const std::size_t i = p.first + k;
    double M[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    for (std::size_t q = rp.offset[k]; q < rp.offset[k + 1]; ++q) {
      const double d[3] = {rp.dX[0][q], rp.dX[1][q], rp.dX[2][q]}, f = V0 * rp.f[q];
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) M[3 * a + b] -= d[a] * d[b] * f;  // X_ba (x) X_ab f
    }
    double Mi[9], S[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    if (inverse(M, Mi, 1e-6))
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) S[3 * a + b] = Mi[3 * b + a];
    for (int c = 0; c < 9; ++c) rp.shape[c][i] = S[c];
    for (std::size_t q = rp.offset[k]; q < rp.offset[k + 1]; ++q) {
      const double d[3] = {rp.dX[0][q], rp.dX[1][q], rp.dX[2][q]}, f = V0 * rp.f[q];
      for (int a = 0; a < 3; ++a) rp.g[a][q] = f * (S[3 * a] * d[0] + S[3 * a + 1] * d[1] + S[3 * a + 2] * d[2]);
    }
  }
  return rp;
}

void tl_deformation(const Particles& p, const ReferencePairs& rp, double shift, Tensor& F, Tensor* Fdot) {
  for (auto& f : F) f.resize(p.n, 0.0);
  if (Fdot)
    for (auto& f : *Fdot) f.resize(p.n, 0.0);
  const std::size_t own = rp.offset.size() - 1;
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < own; ++k) {
    const std::size_t i = rp.first + k;
    double Fi[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0}, Di[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    double xi[3], vi[3];
    for (int c = 0; c < 3; ++c) vi[c] = p.v[c][i], xi[c] = p.x[c][i] + shift * vi[c];
    for (std::size_t q = rp.offset[k]; q < rp.offset[k + 1]; ++q) {
      const std::size_t j = rp.j[q];
      const double g[3] = {rp.g[0][q], rp.g[1][q], rp.g[2][q]};
      for (int a = 0; a < 3; ++a) {
        const double vj = p.v[a][j], xb = p.x[a][j] + shift * vj - xi[a], vb = vj - vi[a];
        for (int b = 0; b < 3; ++b) Fi[3 * a + b] += xb * g[b], Di[3 * a + b] += vb * g[b];
      }
    }
    for (int c = 0; c < 9; ++c) F[c][i] = Fi[c];
    if (Fdot)
      for (int c = 0; c < 9; ++c) (*Fdot)[c][i] = Di[c];
  }
}

void tl_stress(const Particles& p, const Tensor& F, const ReferencePairs& rp, bool deviatoric, Tensor& T) {
  for (auto& t : T) t.resize(p.n, 0.0);
  const double V0 = reference_volume(p);
  const bool q = !p.q.empty();
#pragma omp parallel for schedule(static)
  for (std::size_t i = p.first; i < p.last; ++i) {
    double Fi[9], Finv[9], S[9], sig[9];
    load(F, i, Fi);
    load(rp.shape, i, S);
    const double P = q ? p.P[i] + p.q[i] : p.P[i];
    for (int k = 0; k < 9; ++k) sig[k] = (deviatoric ? p.S[k][i] : 0.0) - (k % 4 == 0 ? P : 0.0);
    double out[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    if (inverse(Fi, Finv, 1e-12)) {
      const double J = p.mass / (V0 * p.rho[i]);
      double FinvT[9], a[9];
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) FinvT[3 * k + l] = J * Finv[3 * l + k];
      matmul(sig, FinvT, a);
      matmul(a, S, out);
    }
    for (int k = 0; k < 9; ++k) T[k][i] = out[k];
  }
}

void tl_plastic_flags(const Particles& p, Rates& out) {
  out.tl_plastic.resize(p.n, 0.0);
  if (p.w[0].empty()) return;  // an elastic material: never plastic
#pragma omp parallel for schedule(static)
  for (std::size_t i = p.first; i < p.last; ++i) {
    double w[9];
    load(p.w, i, w);
    out.tl_plastic[i] = material::von_mises_strain(w) > 1e-3 ? 1.0 : 0.0;
  }
}

void tl_forces(const Particles& p, const ReferencePairs& rp, const Tensor& F, const Tensor& T, Rates& out) {
  const double V0 = reference_volume(p), inv_m = 1 / p.mass;
  const PairDamping damp = damping(p, out);
  const std::size_t own = rp.offset.size() - 1;
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < own; ++k) {
    const std::size_t i = rp.first + k;
    double Ti[9], Fi[9];
    load(T, i, Ti);
    load(F, i, Fi);
    double a[3] = {0, 0, 0};
    for (std::size_t q = rp.offset[k]; q < rp.offset[k + 1]; ++q) {
      const std::size_t j = rp.j[q];
      const double f = V0 * V0 * rp.f[q], d[3] = {rp.dX[0][q], rp.dX[1][q], rp.dX[2][q]};
      for (int c = 0; c < 3; ++c)
        a[c] += f * ((Ti[3 * c] + T[3 * c][j]) * d[0] + (Ti[3 * c + 1] + T[3 * c + 1][j]) * d[1] +
                     (Ti[3 * c + 2] + T[3 * c + 2][j]) * d[2]);
      if (!damp.on()) continue;
      double Fj[9], dx[3], dv[3], fv[3];
      load(F, j, Fj);
      for (int c = 0; c < 3; ++c) dx[c] = p.x[c][i] - p.x[c][j], dv[c] = p.v[c][i] - p.v[c][j];
      damp(p, rp, i, q, dx, dv, Fi, Fj, fv);
      for (int c = 0; c < 3; ++c) a[c] += fv[c];
    }
    for (int c = 0; c < 3; ++c) out.dv[c][i] = a[c] * inv_m;
  }
}

void tl_kinematics(const Particles& p, const ReferencePairs& rp, const Tensor& F, const Tensor& Fdot, double shift,
                   Rates& out) {
  const double inv_m = 1 / p.mass;
  const PairDamping damp = damping(p, out);
  const std::size_t own = rp.offset.size() - 1;
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < own; ++k) {
    const std::size_t i = rp.first + k;
    double Fi[9], Di[9], Finv[9], l[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    load(F, i, Fi);
    load(Fdot, i, Di);
    if (inverse(Fi, Finv, 1e-12)) matmul(Di, Finv, l);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) out.L[3 * a + b][i] = l[3 * b + a];  // (43): L = l^T
    const double divv = l[0] + l[4] + l[8];
    double heat = 0;
    double xi[3];
    for (int c = 0; c < 3; ++c) xi[c] = p.x[c][i] + shift * p.v[c][i];
    for (std::size_t q = rp.offset[k]; damp.on() && q < rp.offset[k + 1]; ++q) {
      const std::size_t j = rp.j[q];
      double Fj[9], dx[3], dv[3], fv[3];
      load(F, j, Fj);
      for (int c = 0; c < 3; ++c) dx[c] = xi[c] - (p.x[c][j] + shift * p.v[c][j]), dv[c] = p.v[c][i] - p.v[c][j];
      damp(p, rp, i, q, dx, dv, Fi, Fj, fv);
      heat -= 0.5 * (fv[0] * dv[0] + fv[1] * dv[1] + fv[2] * dv[2]);  // half the work f_ij . (v_j - v_i)
    }
    const double P = p.q.empty() ? p.P[i] : p.P[i] + p.q[i];
    out.drho[i] = -p.rho[i] * divv;
    out.dE[i] = -P / p.rho[i] * divv + heat * inv_m;
  }
}

void tl_store_stretch(const Tensor& F, Particles& p) {
#pragma omp parallel for schedule(static)
  for (std::size_t i = p.first; i < p.last; ++i) {
    double Fi[9];
    load(F, i, Fi);
    p.stretch[i] = smallest_stretch(Fi);
  }
}

double tl_max_wave_rate(const Particles& p) {
  double rate = 0;
  for (std::size_t i = p.first; i < p.last; ++i) rate = std::max(rate, p.c[i] / p.stretch[i]);
  return rate;
}

}  // namespace annsph::sph
