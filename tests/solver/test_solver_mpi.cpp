// Run under mpirun (CTest starts it with 1, 2, 3 and 4 ranks): the slab decomposition gives the same
// trajectory, bit for bit, as one rank. Every rank also runs the one-rank simulation in-process and
// compares after gathering. Checks count mismatches instead of asserting, so that no rank leaves a
// collective call early.
#include <cstdio>

#include <gtest/gtest.h>
#include <mpi.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "h5_contents.hpp"
#include "io/snapshot_h5.hpp"
#include "material/tensor3.hpp"
#include "parallel/exact_sum.hpp"
#include "shot/restart.hpp"
#include "shot/shot_runner.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

using namespace annsph;
using nlohmann::json;

namespace {
json small_scene(const std::string& material, double v, const std::string& integrator) {
  return {{"rod", {{"length_m", 0.010}, {"diameter_m", 0.006}}},
          {"particles", {{"spacing_m", 1e-3}}},
          {"impact_velocity_m_s", v},
          {"material", {{"model", material}}},
          {"eos", {{"type", "linear"}, {"rho0_kg_m3", 8930}, {"K0_Pa", 140e9}, {"cv_J_kgK", 385}}},
          {"time", {{"integrator", integrator}, {"cfl", integrator == "leapfrog" ? 0.3 : 0.05}, {"end_time_s", 20e-6}}},
          {"output", {{"progress_every_s", 1e6}, {"checkpoint_every_s", 0}}}};
}
scene::Scene make(const json& j) { return scene::scene_from_json(j, "scene.json", "."); }
const parallel::Comm& world() {
  static const parallel::Comm c = parallel::Comm::world();
  return c;
}

// fields that differ bitwise between the two runs (the distributed one gathered on rank 0; every
// rank returns rank 0's count)
long mismatches(run::Simulation& dist, const run::Simulation& one) {
  const auto& a = dist.whole(0);
  const auto& b = one.particles();
  long bad = 0;
  if (world().rank() != 0) return world().sum(bad);
  for (std::size_t i = 0; i < a.n; ++i) {
    for (int d = 0; d < 3; ++d) bad += a.x[d][i] != b.x[d][i], bad += a.v[d][i] != b.v[d][i];
    bad += a.rho[i] != b.rho[i], bad += a.E[i] != b.E[i], bad += a.P[i] != b.P[i], bad += a.T[i] != b.T[i];
    for (int k = 0; k < 9; ++k) bad += a.S[k][i] != b.S[k][i], bad += a.w[k][i] != b.w[k][i];
  }
  bad += a.n != b.n;
  return world().sum(bad);
}
}  // namespace

TEST(Decomposition, RunsOnTheRanksItWasStartedOn) {
  int size = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  EXPECT_EQ(world().size(), size);
}

// Each rank adds every size-th term, backwards: the totals of Comm::sum are those of one accumulator
// of all terms in order, on every rank, in one collective of 8 ExactSum::kWords bytes per total.
TEST(Decomposition, ExactSumsOverRanksEqualOneAccumulator) {
  const parallel::Comm comm = parallel::Comm::world();  // a counter of its own
  std::mt19937_64 g(21);
  std::vector<double> x(10007);
  for (double& v : x) v = std::ldexp(static_cast<double>(g() >> 11) * (g() & 1 ? -1 : 1), static_cast<int>(g() % 1200) - 600);
  parallel::ExactSum one[2], mine[2];
  for (std::size_t i = 0; i < x.size(); ++i) one[0].add(x[i]), one[1].add(x[i] * x[i]);
  for (std::size_t i = x.size(); i-- > 0;)
    if (static_cast<int>(i % comm.size()) == comm.rank()) mine[0].add(x[i]), mine[1].add(x[i] * x[i]);
  const parallel::Traffic before = comm.traffic();
  comm.sum(mine);
  const parallel::Traffic after = comm.traffic();
  long bad = 0;
  for (int k = 0; k < 2; ++k)
    bad += std::bit_cast<std::uint64_t>(mine[k].value()) != std::bit_cast<std::uint64_t>(one[k].value());
  EXPECT_EQ(world().sum(bad), 0);
  EXPECT_EQ(after.collectives - before.collectives, comm.serial() ? 0 : 1);
  EXPECT_EQ(after.collective_bytes - before.collective_bytes, comm.serial() ? 0.0 : 2 * 8.0 * parallel::ExactSum::kWords);
  EXPECT_EQ(after.bytes, before.bytes);  // no point-to-point message
}

TEST(Decomposition, SameTrajectoryAsOneRankForEveryIntegratorAndCorrection) {
  // with the mirror anvil, the images of halo neighbours too (on 3-4 ranks a particle within 2h of the anvil has
  // neighbours on the next slab)
  const std::vector<std::array<std::string, 4>> cases = {
      {"dislocation", "leapfrog", "article", "kinematic"}, {"dislocation", "symplectic", "article", "kinematic"},
      {"j2", "euler", "article", "kinematic"},             {"elastic", "leapfrog", "consistent", "kinematic"},
      {"dislocation", "leapfrog", "corrected", "kinematic"}, {"j2", "leapfrog", "article", "mirror"}};
  for (const auto& [material, integrator, gradient, anvil] : cases) {
    SCOPED_TRACE(material + " " + integrator + " " + gradient + " " + anvil);
    auto j = small_scene(material, 150, integrator);
    j["velocity_gradient"] = gradient;
    if (anvil == "mirror") j["anvil"] = {{"separation", "none"}, {"boundary", "mirror"}};
    run::Simulation one(make(j)), dist(make(j), world());
    for (int s = 0; s < 120; ++s) {
      const bool f1 = one.step().has_value(), f2 = dist.step().has_value();
      EXPECT_FALSE(f1 || f2) << "step " << s;
    }
    EXPECT_GT(dist.neighbour_builds(), 2) << "the halo must be re-planned during the run";
    // A rank stores its slab and its halo window, and the ranks together less than a rod each. (One rank may
    // hold the rod: on this 610-particle rod the face's sub-steps make the balance cut rank 0's slab to a
    // third of the mean, thinner than the halo depth, and rank 1's halo window then reaches id 0.)
    const auto& p = dist.particles();
    EXPECT_LE(p.last - p.first + p.halo.size(), p.n);
    if (world().size() > 1) {
      EXPECT_LT(world().sum(static_cast<long>(p.n)), static_cast<long>(world().size() * p.total));
    }
    EXPECT_EQ(world().sum(static_cast<long>(p.last - p.first)), static_cast<long>(p.total));
    EXPECT_EQ(dist.neighbour_builds(), one.neighbour_builds());
    EXPECT_EQ(dist.plastic_substeps(), one.plastic_substeps());
    EXPECT_EQ(dist.last_dt(), one.last_dt());
    EXPECT_EQ(mismatches(dist, one), 0);
    // the energy sums are exact on any split: equal bit for bit
    const auto e1 = one.energy_budget(), e2 = dist.energy_budget();
    EXPECT_EQ(e2.kinetic, e1.kinetic);
    EXPECT_EQ(e2.internal, e1.internal);
    EXPECT_EQ(e2.elastic, e1.elastic);
    EXPECT_EQ(e2.stored, e1.stored);
    EXPECT_EQ(e2.anvil_loss, e1.anvil_loss);
    EXPECT_EQ(dist.initial_energy(), one.initial_energy());
  }
}

// Start-up: every rank places only its own slab (no rank holds the whole rod), and what it stores
// once the halo has joined, owned and halo particles alike, is the one-rank state at those ids.
TEST(Decomposition, EachRankPlacesOnlyItsSlabAndStartsInTheOneRankState) {
  for (const std::string material : {"dislocation", "j2"}) {
    SCOPED_TRACE(material);
    const auto j = small_scene(material, 150, "leapfrog");
    run::Simulation one(make(j)), dist(make(j), world());
    const auto& p = dist.particles();
    const auto& q = one.particles();
    const parallel::Range mine = dist.partition()[world().rank()];
    EXPECT_EQ(dist.placed(), mine.size());
    if (world().size() > 1) {
      EXPECT_LT(dist.placed(), p.total);
    }
    EXPECT_EQ(p.global(p.first), mine.first);
    EXPECT_EQ(p.global(p.last), mine.last);
    EXPECT_EQ(p.n, p.last - p.first + p.halo.size());  // slab and halo only
    // owned: everything a particle carries; halo: what the force pass reads
    long bad = 0;
    const auto differ = [&](const sph::Field& a, const sph::Field& b, std::size_t i) {
      return a.empty() != b.empty() || (!a.empty() && a[i] != b[p.global(i)]);
    };
    const auto& ma = dist.material().state();
    const auto& mb = one.material().state();
    for (std::size_t i = p.first; i < p.last; ++i) {
      for (int d = 0; d < 3; ++d) bad += differ(p.x[d], q.x[d], i) + differ(p.v[d], q.v[d], i);
      bad += differ(p.rho, q.rho, i) + differ(p.E, q.E, i) + differ(p.P, q.P, i) + differ(p.T, q.T, i) +
             differ(p.K, q.K, i) + differ(p.c, q.c, i);
      for (int k = 0; k < 9; ++k) bad += differ(p.u[k], q.u[k], i) + differ(p.w[k], q.w[k], i) + differ(p.S[k], q.S[k], i);
      for (std::size_t m = 0; m < ma.size(); ++m) bad += differ(*ma[m], *mb[m], i);
    }
    for (const std::uint32_t i : p.halo) {
      for (int d = 0; d < 3; ++d) bad += differ(p.x[d], q.x[d], i) + differ(p.v[d], q.v[d], i);
      bad += differ(p.rho, q.rho, i) + differ(p.P, q.P, i) + differ(p.c, q.c, i);
      for (int k = 0; k < 9; ++k) bad += differ(p.S[k], q.S[k], i);
    }
    EXPECT_EQ(world().sum(bad), 0);
    EXPECT_EQ(dist.initial_energy(), one.initial_energy());
    EXPECT_EQ(dist.gauge().dz_offset, one.gauge().dz_offset);
    EXPECT_EQ(dist.gauge().dd_offset, one.gauge().dd_offset);
  }
}

// The traffic is counted where it is sent: nothing on one rank; on several, every rank sends its
// halo to a neighbour every step.
TEST(Decomposition, TheTrafficOfAStepIsCounted) {
  const auto j = small_scene("dislocation", 150, "leapfrog");
  const parallel::Comm comm = parallel::Comm::world();  // a counter of its own
  run::Simulation dist(make(j), comm);
  const parallel::Traffic before = comm.traffic();
  for (int s = 0; s < 5; ++s) ASSERT_FALSE(dist.step().has_value());
  const parallel::Traffic after = comm.traffic();
  if (world().size() == 1) {
    EXPECT_EQ(after.bytes, 0.0);
    EXPECT_EQ(after.messages, 0);
    EXPECT_EQ(after.collectives, 0);
  } else {
    EXPECT_GE(after.messages - before.messages, 5);
    EXPECT_GE(after.bytes - before.bytes, 5 * 8.0 * dist.particles().halo.size() / 2);
    EXPECT_GT(after.collectives, before.collectives);
  }
}

TEST(Decomposition, HandingParticlesToOtherRanksMidRunChangesNothing) {
  auto j = small_scene("dislocation", 150, "leapfrog");
  run::Simulation one(make(j)), dist(make(j), world());
  const std::size_t n = dist.particles().total;
  for (int s = 0; s < 120; ++s) {
    if (s == 30 || s == 75) {  // a lopsided split, then its mirror image
      std::vector<double> cost(world().size(), 1.0);
      cost[0] = s == 30 ? 4.0 : 0.25;
      dist.repartition(parallel::balanced_partition(parallel::block_partition(n, world().size()), cost));
      if (world().size() > 1) {
        EXPECT_NE(dist.partition()[0].size(), n / world().size());
      }
    }
    EXPECT_FALSE(one.step().has_value() || dist.step().has_value());
  }
  // particles crossed slab boundaries point to point (every rank but one received some, or sent)
  const long moved = world().sum(static_cast<long>(dist.migrated()));
  if (world().size() > 1) {
    EXPECT_GT(moved, 0);
  }
  EXPECT_EQ(mismatches(dist, one), 0);
  EXPECT_EQ(dist.energy_budget().total(), one.energy_budget().total());
}

// The split follows pair counts, not seconds: two runs of a scene cut the slabs alike, and a
// lopsided split is re-cut at the next rebuild after 50 steps.
TEST(Decomposition, TheBalanceIsTheSameInEveryRun) {
  auto j = small_scene("dislocation", 150, "leapfrog");
  run::Simulation a(make(j), world()), b(make(j), world());
  const std::size_t n = a.particles().total;
  std::vector<double> cost(world().size(), 1.0);
  cost[0] = 6.0;  // rank 0 gets a thin slab
  for (auto* s : {&a, &b}) s->repartition(parallel::balanced_partition(parallel::block_partition(n, world().size()), cost));
  for (int s = 0; s < 200; ++s) EXPECT_FALSE(a.step().has_value() || b.step().has_value());
  long differ = 0;
  for (int r = 0; r < world().size(); ++r)
    differ += a.partition()[r].first != b.partition()[r].first || a.partition()[r].last != b.partition()[r].last;
  EXPECT_EQ(differ, 0);
  if (world().size() > 1) {  // re-cut towards equal pair counts: rank 0's slab grew back
    const auto thin = parallel::balanced_partition(parallel::block_partition(n, world().size()), cost);
    EXPECT_GT(a.partition()[0].size(), thin[0].size());
  }
  EXPECT_EQ(a.energy_budget().total(), b.energy_budget().total());
}

TEST(Decomposition, SlabsAreReCutOnlyWhenUnbalanced) {
  const parallel::SlabPartitioner slabs(0.05);
  const std::vector<parallel::Range> now = {{0, 100}, {100, 200}};
  const auto same = slabs.rebalance(now, {100.0, 104.0});
  EXPECT_EQ(same[0].last, 100u);
  const auto cut = slabs.rebalance(now, {300.0, 100.0});
  EXPECT_EQ(cut[0].last, 66u);
  EXPECT_EQ(slabs.initial(10, 3)[1].first, 3u);
}

TEST(Decomposition, BalancedPartitionCutsAtEqualCost) {
  using parallel::Range;
  const auto r = parallel::balanced_partition({{0, 100}, {100, 200}}, {3.0, 1.0});
  ASSERT_EQ(r.size(), 2u);  // cost 0.03 per particle in the first block: half the total at particle 66
  EXPECT_EQ(r[0].first, 0u);
  EXPECT_EQ(r[0].last, 66u);
  EXPECT_EQ(r[1].last, 200u);
  const auto e = parallel::balanced_partition({{0, 2}, {2, 3}, {3, 4}}, {0.0, 0.0, 9.0});
  for (const auto& x : e) EXPECT_GE(x.size(), 1u);  // every rank keeps a particle
}

TEST(Decomposition, AnnEosGivesTheSameStatesOnAnySlab) {
  for (const int table_nodes : {257, 0}) {  // its table (the default) and the net itself
    SCOPED_TRACE(table_nodes);
    auto j = small_scene("dislocation", 150, "leapfrog");
    j["eos"] = {{"type", "ann"}, {"file", ANNSPH_SHIPPED_EOS}, {"policy", "clamp"}, {"table_nodes", table_nodes}};
    run::Simulation one(make(j)), dist(make(j), world());
    for (int s = 0; s < 60; ++s) EXPECT_FALSE(one.step().has_value() || dist.step().has_value());
    EXPECT_EQ(mismatches(dist, one), 0);
  }
}

// The scene run on all ranks for some steps and checkpointed to file, every rank past the write on return.
void checkpoint_on_ranks(const json& j, int steps, const std::filesystem::path& file) {
  {
    run::Simulation a(make(j), world());
    for (int s = 0; s < steps; ++s) EXPECT_FALSE(a.step().has_value());
    shot::save_checkpoint(file.string(), a);
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

TEST(Decomposition, RestartOnRanksContinuesTheOneRankRun) {
  auto j = small_scene("dislocation", 150, "leapfrog");
  const auto dir = std::filesystem::temp_directory_path() / "annsph_test_mpi_restart";
  if (world().rank() == 0) std::filesystem::create_directories(dir);
  MPI_Barrier(MPI_COMM_WORLD);
  run::Simulation one(make(j));
  checkpoint_on_ranks(j, 50, dir / "c.h5");
  run::Simulation b(make(j), world());
  shot::resume_from_checkpoint((dir / "c.h5").string(), b);
  for (int s = 0; s < 100; ++s) EXPECT_FALSE(one.step().has_value());
  for (int s = 0; s < 50; ++s) EXPECT_FALSE(b.step().has_value());
  EXPECT_EQ(b.steps(), one.steps());
  EXPECT_EQ(mismatches(b, one), 0);
}

// A folder every rank sees, made by rank 0.
std::filesystem::path shared_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(world().size()));
  if (world().rank() == 0) std::filesystem::create_directories(dir);
  MPI_Barrier(MPI_COMM_WORLD);
  return dir;
}

namespace {
// Split, restarted from a checkpoint written on all ranks and re-split mid-run: the run must be the one-rank run.
void expect_split_restarted_run_is_the_one_rank_run(const json& j, const std::string& dir_name) {
  const auto dir = shared_dir(dir_name);
  run::Simulation one(make(j));
  checkpoint_on_ranks(j, 60, dir / "c.h5");
  run::Simulation b(make(j), world());
  shot::resume_from_checkpoint((dir / "c.h5").string(), b);
  for (int s = 0; s < 120; ++s) EXPECT_FALSE(one.step().has_value());
  const std::size_t n = b.particles().total;
  for (int s = 0; s < 60; ++s) {
    if (s == 20) {  // a lopsided split: the state migrates with its particles
      std::vector<double> cost(world().size(), 1.0);
      cost[0] = 4.0;
      b.repartition(parallel::balanced_partition(parallel::block_partition(n, world().size()), cost));
    }
    EXPECT_FALSE(b.step().has_value());
  }
  EXPECT_EQ(b.steps(), one.steps());
  EXPECT_GT(b.neighbour_builds(), 1);
  if (world().size() > 1) {
    EXPECT_GT(world().sum(static_cast<long>(b.migrated())), 0);
  }
  EXPECT_EQ(mismatches(b, one), 0);
}
}  // namespace

// The bulk viscous pressure (model.md eq. (34b)) is read from the halo by the force pass, carried by a
// checkpoint and handed over with its particles.
TEST(Decomposition, BulkViscositySplitAndRestartedContinuesTheOneRankRun) {
  auto j = small_scene("j2", 150, "leapfrog");
  j["artificial_viscosity"] = {{"alpha", 0}, {"beta", 0}, {"bulk_linear", 0.06}, {"bulk_quadratic", 1.5}};
  expect_split_restarted_run_is_the_one_rank_run(j, "annsph_test_mpi_bulk");
}

// So are the strain rates the reconstructed viscosity (model.md eq. (34c)) reads of its neighbours; with the mirror
// anvil, of the images too.
TEST(Decomposition, ReconstructedViscositySplitAndRestartedContinuesTheOneRankRun) {
  for (const bool mirror : {false, true}) {
    SCOPED_TRACE(mirror ? "mirror" : "kinematic");
    auto j = small_scene("j2", 150, "leapfrog");
    j["artificial_viscosity"] = {{"velocities", "reconstructed"}};
    if (mirror) j["anvil"] = {{"separation", "none"}, {"boundary", "mirror"}};
    expect_split_restarted_run_is_the_one_rank_run(j, mirror ? "annsph_test_mpi_rec_mirror" : "annsph_test_mpi_rec");
  }
}

// The total-Lagrangian sums (model.md §6.10) read F and T of the halo, keep the list of the reference configuration
// through hand-overs and restarts, and never rebuild it.
TEST(Decomposition, TotalLagrangianSplitAndRestartedContinuesTheOneRankRun) {
  auto j = small_scene("j2", 150, "leapfrog");
  j["formulation"] = "total_lagrangian";
  j["hourglass_control"] = 0.1;
  {
    run::Simulation one(make(j)), dist(make(j), world());
    for (int s = 0; s < 120; ++s) {
      const bool f1 = one.step().has_value(), f2 = dist.step().has_value();
      EXPECT_FALSE(f1 || f2) << "step " << s;
    }
    EXPECT_EQ(one.neighbour_builds(), 1);
    EXPECT_EQ(dist.last_dt(), one.last_dt());
    EXPECT_EQ(mismatches(dist, one), 0);
  }
  {  // (45b): the plastic flags travel to the halo
    auto v = j;
    v["hourglass_form"] = "viscous_when_plastic";
    v["hourglass_control"] = 3.0;
    run::Simulation one(make(v)), dist(make(v), world()), stiff(make(j));
    for (int s = 0; s < 120; ++s) {
      const bool f1 = one.step().has_value(), f2 = dist.step().has_value(), f3 = stiff.step().has_value();
      EXPECT_FALSE(f1 || f2 || f3) << "step " << s;
    }
    EXPECT_EQ(mismatches(dist, one), 0);
    EXPECT_GT(mismatches(one, stiff), 0) << "the viscous form changed nothing";
  }
  const auto dir = shared_dir("annsph_test_mpi_tl");
  run::Simulation one(make(j));
  checkpoint_on_ranks(j, 60, dir / "c.h5");
  run::Simulation b(make(j), world());
  shot::resume_from_checkpoint((dir / "c.h5").string(), b);
  for (int s = 0; s < 120; ++s) EXPECT_FALSE(one.step().has_value());
  for (int s = 0; s < 60; ++s) {
    if (s == 20) {
      std::vector<double> cost(world().size(), 1.0);
      cost[0] = 4.0;
      b.repartition(parallel::balanced_partition(parallel::block_partition(b.particles().total, world().size()), cost));
    }
    EXPECT_FALSE(b.step().has_value());
  }
  EXPECT_EQ(b.steps(), one.steps());
  if (world().size() > 1) {
    EXPECT_GT(world().sum(static_cast<long>(b.migrated())), 0);
  }
  EXPECT_EQ(mismatches(b, one), 0);
}

TEST(Decomposition, RestartOnAnotherRankCountContinuesTheOneRankRun) {
  auto j = small_scene("dislocation", 150, "leapfrog");
  const auto dir = shared_dir("annsph_test_mpi_restart_other");
  run::Simulation one(make(j));
  for (int s = 0; s < 50; ++s) EXPECT_FALSE(one.step().has_value());
  // written by one rank, continued on all; written by all, continued on one
  if (world().rank() == 0) shot::save_checkpoint((dir / "by_one.h5").string(), one);
  MPI_Barrier(MPI_COMM_WORLD);
  run::Simulation dist(make(j), world());
  shot::resume_from_checkpoint((dir / "by_one.h5").string(), dist);
  for (int s = 0; s < 30; ++s) EXPECT_FALSE(dist.step().has_value());
  shot::save_checkpoint((dir / "by_all.h5").string(), dist);
  run::Simulation back(make(j));
  shot::resume_from_checkpoint((dir / "by_all.h5").string(), back);
  for (int s = 0; s < 30; ++s) EXPECT_FALSE(back.step().has_value());
  for (int s = 0; s < 60; ++s) EXPECT_FALSE(one.step().has_value());
  EXPECT_EQ(back.steps(), one.steps());
  EXPECT_EQ(mismatches(back, one), 0);
}

TEST(Output, HdfSnapshotFromAllRanksHoldsWhatTheOneRankSnapshotHolds) {
  auto j = small_scene("dislocation", 150, "leapfrog");
  const auto dir = shared_dir("annsph_test_mpi_snapshot");
  const std::vector<io::SnapshotField> all = {io::SnapshotField::velocity,    io::SnapshotField::von_mises,
                                              io::SnapshotField::plastic_strain, io::SnapshotField::temperature,
                                              io::SnapshotField::density,     io::SnapshotField::pressure};
  run::Simulation one(make(j)), dist(make(j), world());
  for (int s = 0; s < 60; ++s) EXPECT_FALSE(one.step().has_value() || dist.step().has_value());
  // the distributed run as it is between steps: no gather before the write
  io::write_snapshot_h5((dir / "dist.h5").string(), world(), dist.particles(), io::owned_particles(dist.particles()),
                        dist.time(), dist.steps(), all);
  if (world().rank() == 0) {
    io::write_snapshot_h5((dir / "one.h5").string(), parallel::Comm(), one.particles(),
                          io::owned_particles(one.particles()), one.time(), one.steps(), all);
    const std::string a = test::h5_contents((dir / "one.h5").string());
    EXPECT_NE(a.find("plastic_strain ["), std::string::npos) << a.substr(0, 400);
    EXPECT_EQ(a, test::h5_contents((dir / "dist.h5").string()));
    // and what the file holds is the solver's own numbers
    const auto f = h5::File::open_read((dir / "dist.h5").string());
    const auto& p = one.particles();
    const auto rho = f.read("/density"), vm = f.read("/von_mises");
    ASSERT_EQ(rho.size(), p.n);
    long bad = 0;
    for (std::size_t i = 0; i < p.n; ++i) {
      double S[9];
      for (int k = 0; k < 9; ++k) S[k] = p.S[k][i];
      // von Mises to round-off: FMA contraction may differ between this inlined copy and the writer's
      bad += rho[i] != p.rho[i], bad += std::fabs(vm[i] - material::von_mises(S)) > 1e-14 * vm[i];
    }
    EXPECT_EQ(bad, 0);
    EXPECT_EQ(f.attr_double("/", "step"), static_cast<double>(one.steps()));
    EXPECT_EQ(f.attr_string("/density", "units"), "kg/m^3");
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

// Ownership that is not a block (what local storage with migration gives): every rank owns every
// size-th particle, held in reverse order at local indices of its own.
TEST(Output, ParticlesOfAnyOwnershipLandAtTheirGlobalIds) {
  const auto dir = shared_dir("annsph_test_mpi_owned");
  const std::uint64_t n = 1001;
  io::OwnedParticles o;
  o.total = n;
  std::vector<double> mine;
  for (std::uint64_t g = n; g-- > 0;)
    if (static_cast<int>(g % world().size()) == world().rank()) {
      o.local.push_back(mine.size());
      o.global.push_back(g);
      mine.push_back(1.5 * static_cast<double>(g));
    }
  const std::string path = (dir / "owned.h5").string();
  io::write_atomically_collective(world(), path, [&](const std::string& tmp) {
    auto f = io::create_shared(tmp, world());
    io::write_particle_field(f, world(), "/v", o, mine, "1");
    io::write_particle_field(f, world(), "/v3", o, 3, [&](std::size_t i, double* out) {
      for (int c = 0; c < 3; ++c) out[c] = mine[i] + c;
    }, "1");
  });
  long bad = 0;
  const auto f = h5::File::open_read(path);
  const auto v = f.read("/v");
  for (std::uint64_t g = 0; g < n; ++g) bad += v[g] != 1.5 * static_cast<double>(g);
  std::vector<double> back(mine.size(), -1);
  io::read_particle_field(f, "/v", o, [&](std::size_t i, double x) { back[i] = x; });
  bad += back != mine;
  EXPECT_EQ(bad, 0);
  EXPECT_EQ(test::h5_contents(path).find("v3 [1001 x 3]") != std::string::npos, true);
}

TEST(Decomposition, AFailureIsReportedAlikeOnEveryRank) {
  auto j = small_scene("elastic", 50, "symplectic");
  run::Simulation dist(make(j), world());
  for (int s = 0; s < 10; ++s) EXPECT_FALSE(dist.step().has_value());
  // corrupt two particles owned by different ranks (on more than one): the lower index is the one reported
  auto& p = dist.particles();
  const std::size_t n = p.total, low = n / 2 + 3, high = n - 5;
  for (const std::size_t g : {low, high})  // by its owner, at its local index
    if (g >= p.global(p.first) && g < p.global(p.last)) p.E[g - p.base] = std::nan("");
  const auto f = dist.step();
  ASSERT_TRUE(f.has_value());  // the same on every rank: no collective follows
  EXPECT_EQ(f->particle, low);
  EXPECT_EQ(f->step, 11);
  EXPECT_NE(f->quantity.find("energy"), std::string::npos) << f->quantity;
}

// Ranks other than 0 print only their failures, named by rank and test: a check that fails on one
// rank alone would otherwise show as the exit code and nothing else.
class RankFailurePrinter : public ::testing::EmptyTestEventListener {
 public:
  explicit RankFailurePrinter(int rank) : rank_(rank) {}
  // (the name is kept at the start: UnitTest's lock is held while a result is reported)
  void OnTestStart(const ::testing::TestInfo& t) override {
    test_ = std::string(t.test_suite_name()) + "." + t.name();
  }
  void OnTestPartResult(const ::testing::TestPartResult& r) override {
    if (!r.failed()) return;
    std::fprintf(stderr, "[rank %d] %s: %s:%d: %s\n", rank_, test_.c_str(), r.file_name() ? r.file_name() : "?",
                 r.line_number(), r.summary());
  }

 private:
  int rank_;
  std::string test_;
};

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  if (const int rank = parallel::Comm::world().rank(); rank != 0) {  // one rank prints in full
    auto& l = ::testing::UnitTest::GetInstance()->listeners();
    delete l.Release(l.default_result_printer());
    l.Append(new RankFailurePrinter(rank));
  }
  const int rc = RUN_ALL_TESTS();
  int any = rc;
  MPI_Allreduce(&rc, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return any;
}
