#include "solver_eos.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "annsph/eos/inverse.hpp"

namespace annsph::material {
namespace {
constexpr std::size_t kChunk = 4096;  // batched calls per thread, SoA

template <class Eos>
long evaluate_in_chunks(const Eos& eos, sph::Particles& p) {
  long outside = 0;
#pragma omp parallel for schedule(static) reduction(+ : outside)
  for (std::size_t s = p.first; s < p.last; s += kChunk) {  // results do not depend on the batch (ann_net.cpp)
    const std::size_t m = std::min(kChunk, p.last - s);
    outside += eos.evaluate({p.rho.data() + s, m}, {p.E.data() + s, m},
                            {{p.P.data() + s, m}, {p.T.data() + s, m}, {p.K.data() + s, m}});
  }
  return outside;
}
}  // namespace

long LinearSolverEos::evaluate(sph::Particles& p) {
  const long outside = evaluate_in_chunks(eos_, p);
#pragma omp parallel for schedule(static)
  for (std::size_t i = p.first; i < p.last; ++i) p.c[i] = std::sqrt(p.K[i] / p.rho[i]);
  return outside;
}

AnnSolverEos::AnnSolverEos(eos::AnnEos e, eos::RangePolicy policy, int table_nodes)
    : eos_(std::move(e)), policy_(policy) {
  eos_.set_policy(policy == eos::RangePolicy::Clamp ? eos::RangePolicy::Clamp : eos::RangePolicy::Warn);
  if (table_nodes > 0) {
    table_.emplace(eos_, table_nodes, table_nodes);
    const std::array<double, 3> e = table_->max_error();
    char s[160];
    std::snprintf(s, sizeof s, "table %d x %d (largest error in the cells / range: P %.1e, T %.1e, K %.1e)",
                  table_nodes, table_nodes, e[0], e[1], e[2]);
    evaluation_ = s;
  }
}

long AnnSolverEos::evaluate(sph::Particles& p) {
  const long outside = table_ ? evaluate_in_chunks(*table_, p) : evaluate_in_chunks(eos_, p);
#pragma omp parallel for schedule(static)
  for (std::size_t i = p.first; i < p.last; ++i) p.c[i] = std::sqrt(std::max(p.K[i], 0.0) / p.rho[i]);
  return outside;
}

InitialState AnnSolverEos::zero_pressure_state(double T0) const {
  const eos::InverseResult r = eos::solve_rho_E_given_P_T(eos_, 0.0, T0);
  return {r.rho, r.E};
}

std::optional<std::size_t> AnnSolverEos::first_outside(const sph::Particles& p) const {
  for (std::size_t i = p.first; i < p.last; ++i)
    if (!eos_.inside(p.rho[i], p.E[i])) return i;
  return std::nullopt;
}

}  // namespace annsph::material
