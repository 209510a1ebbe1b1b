// The Simulation's work across ranks (parallel/): which fields a pass reads from the halo, the
// neighbour list with its halo plan, the cost balance of the slabs, the gather for outputs, and the
// agreement on a failure. With one rank each of these reduces to the serial step.
#include <algorithm>

#include "../parallel/migrate.hpp"
#include "simulation.hpp"

namespace annsph::run {

std::vector<sph::Field*> Simulation::force_fields() {
  std::vector<sph::Field*> f = {&p_.x[0], &p_.x[1], &p_.x[2], &p_.v[0], &p_.v[1], &p_.v[2], &p_.rho, &p_.P, &p_.c};
  if (material_->deviatoric())
    for (auto& s : p_.S) f.push_back(&s);
  if (scene_.gradient_correction == sph::Correction::consistent)
    for (auto& a : rates_.A) f.push_back(&a);
  if (!p_.q.empty()) f.push_back(&p_.q);
  if (p_.av_reconstruct)
    for (auto& d : p_.strain_rate) f.push_back(&d);
  return f;
}

void Simulation::exchange(const std::vector<sph::Field*>& fields) {
  if (!comm_.serial()) halo_.exchange(comm_, fields);
}

// The halo is planned at the positions the list is built at, and those positions exchanged first,
// so that a rank sees every candidate within the cutoff of its own particles. The storage is then
// cut to the slab and this halo.
void Simulation::build_neighbours(sph::Vec3Field& x) {
  if (!comm_.serial()) {
    halo_.plan(comm_, p_.first, p_.last, p_.base, x[2], 2 * p_.h + nl_.skin());
    std::size_t lo = p_.base + p_.first, hi = p_.base + p_.last;
    if (!halo_.received().empty()) lo = std::min(lo, halo_.lowest()), hi = std::max(hi, halo_.highest());
    rebase(lo, hi - lo);
    halo_.localise(p_.base);
    p_.halo = halo_.received();
    halo_.exchange(comm_, std::vector<sph::Field*>{&x[0], &x[1], &x[2]});
  }
  nl_.build_at(p_, x);
  ++stats_.neighbour_builds;
}

std::vector<sph::Field*> Simulation::stored_fields() {
  std::vector<sph::Field*> f;
  for (auto* v : {&p_.x, &p_.v, &nl_.build_positions(), &rates_.dv})
    for (auto& c : *v) f.push_back(&c);
  for (auto* s : {&p_.rho, &p_.E, &p_.P, &p_.T, &p_.K, &p_.c, &p_.wdot_work, &p_.q, &p_.stretch, &rates_.drho, &rates_.dE,
                  &rates_.anvil_v2})
    f.push_back(s);
  for (auto* t : {&p_.u, &p_.w, &p_.S, &rates_.L, &rates_.A})
    for (auto& c : *t) f.push_back(&c);
  for (auto& c : p_.strain_rate) f.push_back(&c);
  for (auto* s : material_->state()) f.push_back(s);
  return f;
}

void Simulation::rebase(std::size_t base, std::size_t n) {
  if (base == p_.base && n == p_.n) return;
  const std::size_t old_base = p_.base, old_n = p_.n;
  const std::size_t lo = std::max(base, old_base), hi = std::min(base + n, old_base + old_n);
  for (sph::Field* f : stored_fields()) {
    if (f->size() != old_n) continue;  // not kept per particle (a material without this state)
    sph::Field g(n, 0.0);
    if (lo < hi) std::copy(f->begin() + (lo - old_base), f->begin() + (hi - old_base), g.begin() + (lo - base));
    *f = std::move(g);
  }
  p_.first = p_.first + old_base - base;
  p_.last = p_.last + old_base - base;
  p_.base = base;
  p_.n = n;
  p_.halo.clear();  // planned again at the build that follows
}

void Simulation::update_neighbours() {
  const bool first = !nl_.built_for(p_);
  // the total-Lagrangian sums run over the reference configuration, which is the list's first build
  if (scene_.total_lagrangian && !first) return;
  if (!nl_.moved_beyond_skin(p_, [&](std::int64_t* s) { comm_.sum(s, 3); }, [&](bool b) { return comm_.any(b); }))
    return;
  if (!first && !comm_.serial() && steps_since_balance_ >= 50) balance();
  build_neighbours(p_.x);
}

// The plastic zone at the impact face costs more per particle (denser neighbours, sub-steps) than the
// rest of the rod, so equal counts leave the far slabs waiting. At a list rebuild, at most every 50
// steps, the partitioner may cut the blocks again from each rank's cost: the pairs in its list and
// its plasticity sub-steps per step since the last balance, each sub-step weighed as kPairsPerSubstep
// pairs. Counts, not times, so the split is the same in every run of a scene on a rank count (and the
// trajectory and the energies do not depend on the split at all).
void Simulation::balance() {
  // a particle's sub-step of the dislocation model against a listed pair's two passes, one core, the
  // 92.6 m/s shot at h = 0.4 mm in sph-bench (bench/results/leapfrog_speed.md)
  constexpr double kPairsPerSubstep = 30;
  const double cost = static_cast<double>(nl_.pairs()) + kPairsPerSubstep * static_cast<double>(substeps_since_balance_) /
                                                            static_cast<double>(std::max<long>(1, steps_since_balance_));
  substeps_since_balance_ = steps_since_balance_ = 0;
  const std::vector<double> costs = comm_.allgather(cost);
  const std::vector<parallel::Range> next = partitioner_->rebalance(ranges_, costs);
  bool same = true;
  for (std::size_t r = 0; r < next.size(); ++r) same &= next[r].first == ranges_[r].first && next[r].last == ranges_[r].last;
  if (!same) hand_over(next);  // the caller builds the list
}

// Everything a particle carries from step to step, and where the list was built: what a new owner
// needs (K, c, the rates and the heating rate are recomputed for the owned particles before the step
// uses them).
std::vector<sph::Field*> Simulation::state_fields() {
  std::vector<sph::Field*> f;
  for (auto* v : {&p_.x, &p_.v, &nl_.build_positions()})
    for (auto& c : *v) f.push_back(&c);
  for (auto* s : {&p_.rho, &p_.E, &p_.P, &p_.T, &p_.q, &p_.stretch}) f.push_back(s);
  for (auto* t : {&p_.u, &p_.w, &p_.S, &rates_.A})
    for (auto& c : *t) f.push_back(&c);
  for (auto& c : p_.strain_rate) f.push_back(&c);
  for (auto* s : material_->state()) f.push_back(s);
  return f;
}

// Point to point: the old owners send the particles that change hands to their new owners. The
// storage first widens to take them; the build that follows cuts it to the new slab and its halo.
void Simulation::hand_over(const std::vector<parallel::Range>& ranges) {
  const parallel::Range mine = ranges[comm_.rank()];
  const std::size_t lo = std::min(p_.base, mine.first), hi = std::max(p_.base + p_.n, mine.last);
  rebase(lo, hi - lo);
  const std::vector<sph::Field*> f = state_fields();
  stats_migrated_ += parallel::migrate(comm_, ranges_, ranges, p_.base, f);
  ranges_ = ranges;
  p_.first = mine.first - p_.base;
  p_.last = mine.last - p_.base;
}

void Simulation::repartition(const std::vector<parallel::Range>& ranges) {
  if (comm_.serial()) return;
  hand_over(ranges);
  // the same list as before (its build positions), so that every sum keeps its order
  build_neighbours(nl_.build_positions());
}

std::vector<std::pair<std::string, std::size_t>> Simulation::storage_bytes() const {
  const auto bytes = [](std::initializer_list<const sph::Field*> fs) {
    std::size_t b = 0;
    for (const auto* f : fs) b += 8 * f->capacity();
    return b;
  };
  const auto many = [](const auto& arrays) {
    std::size_t b = 0;
    for (const auto& f : arrays) b += 8 * f.capacity();
    return b;
  };
  const auto& p = p_;
  const auto& r = rates_;
  std::size_t mat = 0;
  for (const auto* f : const_cast<material::Material&>(*material_).state()) mat += 8 * f->capacity();
  return {
      {"positions, velocities", many(p.x) + many(p.v)},
      {"scalars (rho E P T K c heating q)", bytes({&p.rho, &p.E, &p.P, &p.T, &p.K, &p.c, &p.wdot_work, &p.q})},
      {"tensors u w S", many(p.u) + many(p.w) + many(p.S)},
      {"rates dv drho dE anvil", many(r.dv) + bytes({&r.drho, &r.dE, &r.anvil_v2})},
      {"velocity gradient L", many(r.L)},
      {"gradient correction A", many(r.A)},
      {"pair fields (packed neighbours)", 8 * (r.pair_data.data.capacity() + r.pair_data_full.data.capacity())},
      // the list is its windows (one word each: first index and lane mask) and their offsets only
      {"neighbour list: windows, offsets", nl_.list_bytes()},
      {"build positions", many(nl_.build_positions())},
      {"material state", mat},
  };
}

const sph::Particles& Simulation::whole(int root) {
  if (comm_.serial()) return p_;
  if (whole_at_ == clock_.steps) return whole_;
  whole_at_ = clock_.steps;
  const bool here = comm_.rank() == root;
  whole_ = sph::Particles{};
  whole_.mass = p_.mass, whole_.h = p_.h, whole_.kernel_scale = p_.kernel_scale;
  if (here) whole_.resize(p_.total);
  else whole_.total = p_.total;
  std::vector<sph::Field*> mine, all;
  for (auto* v : {&p_.x, &p_.v}) for (auto& c : *v) mine.push_back(&c);
  for (auto* v : {&whole_.x, &whole_.v}) for (auto& c : *v) all.push_back(&c);
  for (auto* s : {&p_.rho, &p_.E, &p_.P, &p_.T}) mine.push_back(s);
  for (auto* s : {&whole_.rho, &whole_.E, &whole_.P, &whole_.T}) all.push_back(s);
  for (auto* t : {&p_.u, &p_.w, &p_.S}) for (auto& c : *t) mine.push_back(&c);
  for (auto* t : {&whole_.u, &whole_.w, &whole_.S}) for (auto& c : *t) all.push_back(&c);
  for (std::size_t k = 0; k < mine.size(); ++k)
    comm_.gather(mine[k]->data() + p_.first, p_.last - p_.first, *all[k], ranges_, root);
  return whole_;
}

// The failure of the lowest particle index over all ranks: what one rank would have reported.
std::optional<Failure> Simulation::agree(std::optional<Failure> local) const {
  if (comm_.serial()) return local;
  const std::uint64_t none = ~std::uint64_t{0};
  const std::uint64_t first = comm_.min(local ? static_cast<std::uint64_t>(p_.global(local->particle)) : none);
  if (first == none) return std::nullopt;  // (the particles are reported by global id)
  int owner = 0;
  while (!ranges_[owner].contains(first)) ++owner;
  Failure f = local && p_.global(local->particle) == first ? *local : Failure{};
  comm_.bcast(f.quantity, owner);
  comm_.bcast(f.detail, owner);
  f.step = clock_.steps;
  f.particle = first;
  return f;
}

}  // namespace annsph::run
