// Run under mpirun (CTest starts it with 2 and 3 ranks): the slab decomposition gives the same
// trajectory, bit for bit, as one rank. Every rank also runs the one-rank simulation in-process and
// compares after gathering. Checks count mismatches instead of asserting, so that no rank leaves a
// collective call early.
#include <gtest/gtest.h>
#include <mpi.h>

#include <filesystem>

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

// fields that differ bitwise between the two runs (after the distributed one gathered its state)
long mismatches(run::Simulation& dist, const run::Simulation& one) {
  dist.sync_state();
  const auto& a = dist.particles();
  const auto& b = one.particles();
  long bad = 0;
  for (std::size_t i = 0; i < a.n; ++i) {
    for (int d = 0; d < 3; ++d) bad += a.x[d][i] != b.x[d][i], bad += a.v[d][i] != b.v[d][i];
    bad += a.rho[i] != b.rho[i], bad += a.E[i] != b.E[i], bad += a.P[i] != b.P[i], bad += a.T[i] != b.T[i];
    for (int k = 0; k < 9; ++k) bad += a.S[k][i] != b.S[k][i], bad += a.w[k][i] != b.w[k][i];
  }
  return bad;
}
}  // namespace

TEST(Decomposition, RunsOnMoreThanOneRank) { EXPECT_GT(world().size(), 1); }

TEST(Decomposition, SameTrajectoryAsOneRankForEveryIntegratorAndCorrection) {
  const std::vector<std::array<std::string, 3>> cases = {
      {"dislocation", "leapfrog", "article"}, {"dislocation", "symplectic", "article"}, {"j2", "euler", "article"},
      {"elastic", "leapfrog", "consistent"},  {"dislocation", "leapfrog", "corrected"}};
  for (const auto& [material, integrator, gradient] : cases) {
    SCOPED_TRACE(material + " " + integrator + " " + gradient);
    auto j = small_scene(material, 150, integrator);
    j["velocity_gradient"] = gradient;
    run::Simulation one(make(j)), dist(make(j), world());
    for (int s = 0; s < 120; ++s) {
      const bool f1 = one.step().has_value(), f2 = dist.step().has_value();
      EXPECT_FALSE(f1 || f2) << "step " << s;
    }
    EXPECT_GT(dist.neighbour_builds(), 2) << "the halo must be re-planned during the run";
    EXPECT_EQ(dist.neighbour_builds(), one.neighbour_builds());
    EXPECT_EQ(dist.plastic_substeps(), one.plastic_substeps());
    EXPECT_EQ(dist.last_dt(), one.last_dt());
    EXPECT_EQ(mismatches(dist, one), 0);
    const auto e1 = one.energy_budget(), e2 = dist.energy_budget();  // sums: equal to round-off
    EXPECT_NEAR(e2.total(), e1.total(), 1e-12 * std::fabs(e1.total()));
    EXPECT_NEAR(e2.anvil_loss, e1.anvil_loss, 1e-12 * one.initial_kinetic());
  }
}

TEST(Decomposition, HandingParticlesToOtherRanksMidRunChangesNothing) {
  auto j = small_scene("dislocation", 150, "leapfrog");
  run::Simulation one(make(j)), dist(make(j), world());
  const std::size_t n = dist.particles().n;
  for (int s = 0; s < 120; ++s) {
    if (s == 30 || s == 75) {  // a lopsided split, then its mirror image
      std::vector<double> cost(world().size(), 1.0);
      cost[0] = s == 30 ? 4.0 : 0.25;
      dist.repartition(parallel::balanced_partition(parallel::block_partition(n, world().size()), cost));
      EXPECT_NE(dist.partition()[0].size(), n / world().size());
    }
    EXPECT_FALSE(one.step().has_value() || dist.step().has_value());
  }
  EXPECT_EQ(mismatches(dist, one), 0);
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
  auto j = small_scene("dislocation", 150, "leapfrog");
  j["eos"] = {{"type", "ann"}, {"file", ANNSPH_SHIPPED_EOS}, {"policy", "clamp"}};
  run::Simulation one(make(j)), dist(make(j), world());
  for (int s = 0; s < 60; ++s) EXPECT_FALSE(one.step().has_value() || dist.step().has_value());
  EXPECT_EQ(mismatches(dist, one), 0);
}

TEST(Decomposition, RestartOnRanksContinuesTheOneRankRun) {
  auto j = small_scene("dislocation", 150, "leapfrog");
  const auto dir = std::filesystem::temp_directory_path() / "annsph_test_mpi_restart";
  if (world().rank() == 0) std::filesystem::create_directories(dir);
  MPI_Barrier(MPI_COMM_WORLD);
  run::Simulation one(make(j));
  {
    run::Simulation a(make(j), world());
    for (int s = 0; s < 50; ++s) EXPECT_FALSE(a.step().has_value());
    shot::save_checkpoint((dir / "c.h5").string(), a);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  run::Simulation b(make(j), world());
  shot::resume_from_checkpoint((dir / "c.h5").string(), b);
  for (int s = 0; s < 100; ++s) EXPECT_FALSE(one.step().has_value());
  for (int s = 0; s < 50; ++s) EXPECT_FALSE(b.step().has_value());
  EXPECT_EQ(b.steps(), one.steps());
  EXPECT_EQ(mismatches(b, one), 0);
}

TEST(Decomposition, AFailureIsReportedAlikeOnEveryRank) {
  auto j = small_scene("elastic", 50, "symplectic");
  run::Simulation dist(make(j), world());
  for (int s = 0; s < 10; ++s) EXPECT_FALSE(dist.step().has_value());
  // corrupt two particles owned by different ranks: the lower index is the one reported
  const std::size_t n = dist.particles().n, low = n / 2 + 3, high = n - 5;
  dist.particles().E[low] = std::nan("");
  dist.particles().E[high] = std::nan("");
  const auto f = dist.step();
  ASSERT_TRUE(f.has_value());  // the same on every rank: no collective follows
  EXPECT_EQ(f->particle, low);
  EXPECT_EQ(f->step, 11);
  EXPECT_NE(f->quantity.find("energy"), std::string::npos) << f->quantity;
}

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  if (parallel::Comm::world().rank() != 0) {  // one rank prints
    auto& l = ::testing::UnitTest::GetInstance()->listeners();
    delete l.Release(l.default_result_printer());
  }
  const int rc = RUN_ALL_TESTS();
  int any = rc;
  MPI_Allreduce(&rc, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return any;
}
