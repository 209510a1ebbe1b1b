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
  return f;
}

void Simulation::exchange(const std::vector<sph::Field*>& fields) {
  if (!comm_.serial()) halo_.exchange(comm_, fields);
}

// The halo is planned at the positions the list is built at, and those positions exchanged first,
// so that a rank sees every candidate within the cutoff of its own particles.
void Simulation::build_neighbours(sph::Vec3Field& x) {
  if (!comm_.serial()) {
    halo_.plan(comm_, ranges_, x[2], 2 * p_.h + nl_.skin());
    p_.halo = halo_.received();
    halo_.exchange(comm_, std::vector<sph::Field*>{&x[0], &x[1], &x[2]});
  }
  nl_.build_at(p_, x);
  ++stats_.neighbour_builds;
}

void Simulation::update_neighbours() {
  const bool first = !nl_.built_for(p_);
  if (!nl_.moved_beyond_skin(p_, [&](std::int64_t* s) { comm_.sum(s, 3); }, [&](bool b) { return comm_.any(b); }))
    return;
  if (!first && !comm_.serial() && clock_.steps - balanced_at_ >= 50) balance();
  build_neighbours(p_.x);
}

// The plastic zone at the impact face costs more per particle (denser neighbours, sub-steps) than the
// rest of the rod, so equal counts leave the far slabs waiting. At a list rebuild, at most every 50
// steps, the partitioner may cut the blocks again from each rank's pair count in its list: a count,
// not a time, so the split is the same in every run of a scene on a rank count (and the trajectory
// and the energies do not depend on the split at all).
void Simulation::balance() {
  balanced_at_ = clock_.steps;
  const std::vector<double> pairs = comm_.allgather(static_cast<double>(nl_.pairs()));
  const std::vector<parallel::Range> next = partitioner_->rebalance(ranges_, pairs);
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
  for (auto* s : {&p_.rho, &p_.E, &p_.P, &p_.T}) f.push_back(s);
  for (auto* t : {&p_.u, &p_.w, &p_.S, &rates_.A})
    for (auto& c : *t) f.push_back(&c);
  for (auto* s : material_->state()) f.push_back(s);
  return f;
}

// Point to point: the old owners send the particles that change hands to their new owners.
void Simulation::hand_over(const std::vector<parallel::Range>& ranges) {
  const std::vector<sph::Field*> f = state_fields();
  stats_migrated_ += parallel::migrate(comm_, ranges_, ranges, f);
  ranges_ = ranges;
  p_.first = ranges_[comm_.rank()].first;
  p_.last = ranges_[comm_.rank()].last;
}

void Simulation::repartition(const std::vector<parallel::Range>& ranges) {
  if (comm_.serial()) return;
  hand_over(ranges);
  // the same list as before (its build positions), so that every sum keeps its order
  build_neighbours(nl_.build_positions());
}

// What outputs and checkpoints read. A row, a snapshot and a checkpoint often fall on the same step:
// only the first gathers (the state changes only in step()).
void Simulation::sync_state() {
  if (comm_.serial() || synced_) return;
  for (auto* field : state_fields())
    if (field->size() == p_.n) comm_.allgather(*field, ranges_);
  synced_ = true;
}

// The failure of the lowest particle index over all ranks: what one rank would have reported.
std::optional<Failure> Simulation::agree(std::optional<Failure> local) const {
  if (comm_.serial()) return local;
  const std::uint64_t none = ~std::uint64_t{0};
  const std::uint64_t first = comm_.min(local ? static_cast<std::uint64_t>(local->particle) : none);
  if (first == none) return std::nullopt;
  int owner = 0;
  while (!ranges_[owner].contains(first)) ++owner;
  Failure f = local && local->particle == first ? *local : Failure{};
  comm_.bcast(f.quantity, owner);
  comm_.bcast(f.detail, owner);
  f.step = clock_.steps;
  f.particle = first;
  return f;
}

}  // namespace annsph::run
