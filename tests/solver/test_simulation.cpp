#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <fstream>

#include "annsph/common/error.hpp"
#include "h5_contents.hpp"
#include "shot/restart.hpp"
#include "material/dislocation/dislocation_model.hpp"
#include "material/tensor3.hpp"
#include "shot/shot_runner.hpp"
#include "run/simulation.hpp"
#include "run_command.hpp"
#include "scene/scene.hpp"
#include "test_nets.hpp"

using namespace annsph;
using nlohmann::json;

namespace {
json small_scene(const std::string& material, double v, double h = 1e-3) {
  return {{"rod", {{"length_m", 0.010}, {"diameter_m", 0.006}}},
          {"particles", {{"spacing_m", h}}},
          {"impact_velocity_m_s", v},
          {"material", {{"model", material}}},
          {"eos", {{"type", "linear"}, {"rho0_kg_m3", 8930}, {"K0_Pa", 140e9}, {"cv_J_kgK", 385}}},
          {"time", {{"integrator", "symplectic"}, {"cfl", 0.05}, {"end_time_s", 20e-6}}},
          {"output", {{"progress_every_s", 1e6}, {"checkpoint_every_s", 0}}}};
}
scene::Scene make(const json& j) { return scene::scene_from_json(j, "scene.json", "."); }
std::string error_of(const json& j) {
  try {
    make(j);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
double total_energy(const run::Simulation& sim, double poisson) {
  const auto& p = sim.particles();
  const auto d = sim.diagnostics();
  double el = 0;
  for (std::size_t i = 0; i < p.n; ++i) {
    double S[9];
    for (int k = 0; k < 9; ++k) S[k] = p.S[k][i];
    el += p.mass / p.rho[i] * material::ddot(S, S) / (4 * material::shear_modulus(p.K[i], poisson));
  }
  return d.kinetic + d.internal + el;
}
}  // namespace

TEST(Scene, ImpossibleValuesAreRefusedWithTheirPath) {
  auto j = small_scene("elastic", 50);
  j["rod"]["length_m"] = -1;
  EXPECT_NE(error_of(j).find("/rod/length_m"), std::string::npos) << error_of(j);
  j = small_scene("elastic", 50);
  j["particles"]["spacing_m"] = 0.004;  // larger than the 3 mm radius
  EXPECT_NE(error_of(j).find("/particles/spacing_m"), std::string::npos) << error_of(j);
  j = small_scene("elastic", 50);
  j["material"]["model"] = "rubber";
  EXPECT_NE(error_of(j).find("/material/model"), std::string::npos) << error_of(j);
  j = small_scene("elastic", 50);
  j["time"]["cfl_number"] = 0.1;
  EXPECT_NE(error_of(j).find("/time/cfl_number: unknown key"), std::string::npos) << error_of(j);
  j = small_scene("elastic", 50);
  j["eos"] = {{"type", "ann"}, {"file", "/nonexistent/Cu.EOS.ANNp"}};
  EXPECT_NE(error_of(j).find("/eos/file"), std::string::npos) << error_of(j);
}

// A rank places its slab alone (run/simulation.cpp): any block of ids of the lattice is the same
// particles, bit for bit, as the same ids of the whole rod, and only that block is allocated.
TEST(RodLattice, ABlockOfIdsIsTheWholeRodsBlock) {
  const double L = 0.010, D = 0.006, h = 7e-4;
  sph::Particles whole;
  sph::place_rod(whole, L, D, h);
  const sph::RodLattice lattice(L, D, h);
  ASSERT_EQ(lattice.total(), whole.n);
  EXPECT_EQ(lattice.first_of_plane(lattice.planes()), whole.n);
  const std::size_t n = whole.n, plane = lattice.first_of_plane(1);
  for (const auto& [first, last] : std::vector<std::pair<std::size_t, std::size_t>>{
           {0, n}, {0, 1}, {plane, 3 * plane}, {plane - 1, plane + 1}, {n / 3, 2 * n / 3 + 7}, {n - 5, n}, {n, n}}) {
    sph::Particles p;
    lattice.place(p, first, last);
    ASSERT_EQ(p.n, last - first);
    EXPECT_EQ(p.total, n);
    EXPECT_EQ(p.base, first);
    EXPECT_EQ(p.x[0].capacity(), p.n);  // nothing but the block
    EXPECT_EQ(p.rho.size(), p.n);
    long bad = 0;
    for (std::size_t i = 0; i < p.n; ++i)
      for (int d = 0; d < 3; ++d) bad += p.x[d][i] != whole.x[d][first + i];
    EXPECT_EQ(bad, 0) << first << " .. " << last;
  }
}

// The kernel-correction matrix is stored only for a scene with a correction.
TEST(Simulation, TheCorrectionMatrixIsStoredOnlyWithACorrection) {
  for (const std::string g : {"article", "corrected", "consistent"}) {
    auto j = small_scene("elastic", 50);
    j["velocity_gradient"] = g;
    run::Simulation sim(scene::scene_from_json(j, "scene.json", "."));
    for (int s = 0; s < 3; ++s) ASSERT_FALSE(sim.step().has_value());
    const auto A = sim.run_state().gradient_correction;
    EXPECT_EQ(A[0].size(), g == "article" ? 0 : sim.particles().n) << g;
  }
}

TEST(Simulation, FreeSpinningElasticBodyConservesMomentaAndEnergy) {
  auto j = small_scene("elastic", 0);
  j["velocity_gradient"] = "consistent";  // the raw sums (37) turn the rotation into surface strain
  run::Simulation sim(make(j));
  auto& p = sim.particles();
  const double w = 2000;  // rad/s about the rod axis, plus a drift away from the anvil
  for (std::size_t i = 0; i < p.n; ++i) p.v[0][i] = -w * p.x[1][i], p.v[1][i] = w * p.x[0][i], p.v[2][i] = 1.0;
  auto momenta = [&](double* P, double* Lz) {
    P[0] = P[1] = P[2] = *Lz = 0;
    for (std::size_t i = 0; i < p.n; ++i) {
      for (int d = 0; d < 3; ++d) P[d] += p.mass * p.v[d][i];
      *Lz += p.mass * (p.x[0][i] * p.v[1][i] - p.x[1][i] * p.v[0][i]);
    }
  };
  double P0[3], L0, P1[3], L1;
  momenta(P0, &L0);
  const double E0 = total_energy(sim, 0.34), KE0 = sim.diagnostics().kinetic;
  for (int s = 0; s < 400; ++s) ASSERT_FALSE(sim.step().has_value());
  momenta(P1, &L1);
  const double pscale = p.mass * p.n * w * 0.003;
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(P1[d], P0[d], 1e-10 * pscale) << d;
  EXPECT_NEAR(L1, L0, 1e-3 * std::fabs(L0));
  const double E1 = total_energy(sim, 0.34);
  std::printf("[ measured ] 400 steps: total energy change %.2e of the kinetic energy, L_z change %.2e\n",
              (E1 - E0) / KE0, (L1 - L0) / L0);
  EXPECT_NEAR(E1, E0, 1e-2 * KE0);
}

TEST(Simulation, NoParticleCrossesTheAnvilAndAFastShotDeforms) {
  auto j = small_scene("j2", 200);
  j["time"]["end_time_s"] = 10e-6;
  run::Simulation sim(make(j));
  double minz = 1e9;
  while (sim.time() < 10e-6) {
    ASSERT_FALSE(sim.step().has_value());
    for (double z : sim.particles().x[2]) minz = std::min(minz, z);
  }
  EXPECT_GE(minz, 1e-3 / 4 - 1e-15);
  EXPECT_LT(sim.gauge().length(sim.particles()), 0.0099);  // plastically shortened
  EXPECT_GT(sim.gauge().face_diameter(sim.particles()), 0.0061);
}

// The mirror anvil (model.md §6.7) gives the particles at the face a nearly full kernel, so the one-sided compression
// that keeps heating the first layer (Noh's wall heating: artificial viscosity in a layer the kernel sees as always
// compressed) goes. The j2 bar at h = 0.8 mm to 20 us, the face held in both: the face's heating falls by more
// than a tenth, no particle goes below the plane, and the energy budget's error, first order in the step as the
// kinematic anvil's, falls with the step.
TEST(Simulation, MirrorAnvilTakesTheWallHeatingOutOfTheFace) {
  const auto run = [](bool mirror, double cfl) {
    const json j = {{"rod", {{"length_m", 0.0324}, {"diameter_m", 0.0064}}},
                    {"particles", {{"spacing_m", 8e-4}}},
                    {"impact_velocity_m_s", 227},
                    {"material", {{"model", "j2"}, {"j2", {{"youngs_modulus_Pa", 117e9}, {"poisson", 0.35},
                                                         {"yield_Pa", 0.4e9}, {"hardening_Pa", 0.1e9}}}}},
                    {"eos", {{"type", "linear"}, {"rho0_kg_m3", 8930}, {"K0_Pa", 130e9}, {"cv_J_kgK", 385}}},
                    {"time", {{"integrator", "leapfrog"}, {"cfl", cfl}, {"end_time_s", 20e-6}}},
                    {"anvil", {{"separation", "none"}, {"boundary", mirror ? "mirror" : "kinematic"}}},
                    {"output", {{"progress_every_s", 1e6}, {"checkpoint_every_s", 0}}}};
    run::Simulation sim(make(j));
    double hottest = 0, minz = 1e9;
    while (sim.time() < 20e-6) {
      EXPECT_FALSE(sim.step().has_value());
      const auto& p = sim.particles();
      for (std::size_t i = 0; i < p.n; ++i) {
        minz = std::min(minz, p.x[2][i]);
        if (p.x[2][i] < 0.4e-3) hottest = std::max(hottest, p.T[i]);  // the lowest plane (at h/4 = 0.2 mm) and its band
      }
    }
    const auto b = sim.energy_budget();
    const double err = (b.total() - sim.initial_energy()) / sim.initial_kinetic();
    std::printf("[ measured ] %s anvil, CFL %.1f: hottest face particle %.0f K, lowest centre %.6g m, energy error %.2e\n",
                mirror ? "mirror" : "kinematic", cfl, hottest, minz, err);
    EXPECT_NEAR(minz, 0.2e-3, 1e-12);  // none below the plane
    return std::pair{hottest, err};
  };
  const auto [t_kinematic, e_kinematic] = run(false, 0.3);
  const auto [t_mirror, e_mirror] = run(true, 0.3);
  const auto [t_fine, e_fine] = run(true, 0.1);
  EXPECT_LT(t_mirror - 300, 0.9 * (t_kinematic - 300));
  EXPECT_LT(std::fabs(e_mirror), 0.03);
  EXPECT_LT(std::fabs(e_kinematic), 0.03);
  EXPECT_LT(std::fabs(e_fine), 0.5 * std::fabs(e_mirror));
}

TEST(Simulation, SlowElasticImpactLeavesNoPermanentDeformation) {
  auto j = small_scene("elastic", 5);
  j["time"]["end_time_s"] = 60e-6;
  run::Simulation sim(make(j));
  const auto dir = test::temp_dir("elastic_shot");
  const auto out = shot::run_shot(sim, dir.string(), false, true);
  ASSERT_TRUE(out.ok);
  EXPECT_EQ(out.end_reason, "rod left the anvil");
  EXPECT_NEAR(out.summary["final_length_mm"].get<double>(), 10.0, 0.02);
  EXPECT_NEAR(out.summary["final_diameter_mm"].get<double>(), 6.0, 0.02);
  // rebounds upward with most of its speed
  double vz = 0;
  for (double v : sim.particles().v[2]) vz += v;
  EXPECT_GT(vz / sim.particles().n, 2.0);
}

// model.md §9, final_state "unloaded": an elastic rod hit hard enough to vibrate after the rebound ends
// with its mean length over one free period, which is its initial length (no plasticity), where the
// length at any instant of the vibration is not; a plastic rod gives back its elastic compression.
TEST(Simulation, TheUnloadedLengthIsTheFreeRodsMeanAndAnElasticRodsInitialLength) {
  auto j = small_scene("elastic", 40);
  j["time"]["end_time_s"] = 60e-6;
  j["time"]["final_state"] = "unloaded";
  run::Simulation sim(make(j));
  const auto out = shot::run_shot(sim, test::temp_dir("unloaded_elastic").string(), false, true);
  ASSERT_TRUE(out.ok);
  EXPECT_EQ(out.end_reason, "one free period after the rod left the anvil");
  EXPECT_EQ(out.summary["final_length_state"], "unloaded");
  const double Lf = out.summary["final_length_mm"].get<double>(), Ls = out.summary["length_at_stop_mm"].get<double>();
  // the window is 2 L / c with the bulk sound speed, a little short of the stubby rod's period: a few
  // per cent of the vibration's amplitude (0.03 mm here) remain
  EXPECT_NEAR(Lf, 10.0, 0.004) << "at the stop " << Ls;
  EXPECT_LT(std::fabs(Lf - 10.0), 0.2 * std::fabs(Ls - 10.0)) << "the instant is further from the unloaded length";

  auto k = small_scene("j2", 80);  // yields: permanent shortening, elastic compression given back
  k["time"]["end_time_s"] = 80e-6;
  run::Simulation rest(make(k));
  const auto a = shot::run_shot(rest, test::temp_dir("unloaded_j2_rest").string(), false, true);
  k["time"]["final_state"] = "unloaded";
  run::Simulation unl(make(k));
  const auto b = shot::run_shot(unl, test::temp_dir("unloaded_j2").string(), false, true);
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_EQ(a.summary["final_length_state"], "at the stop");
  EXPECT_EQ(b.summary["final_length_state"], "unloaded") << b.end_reason;
  EXPECT_LT(a.summary["final_length_mm"].get<double>(), 9.99) << "it yielded";
  EXPECT_GT(b.summary["final_length_mm"].get<double>(), a.summary["final_length_mm"].get<double>()) << a.end_reason;
}

// The budget kinetic + internal + elastic + stored + anvil loss stays at its initial value up to the step's
// error: every joule the viscosity, the plasticity or the anvil takes is accounted for. The leapfrog's error is
// first order in the step (its stress lags the mid-step velocity), so it must fall with the CFL number.
TEST(Simulation, EnergyBudgetOfAPlasticShotCloses) {
  struct Case {
    const char* integrator;
    const char* gradient;
    double cfl;
  };
  double last = 0;
  for (const auto& c : {Case{"symplectic", "article", 0.05}, Case{"leapfrog", "article", 0.3}, Case{"leapfrog", "article", 0.1},
                        Case{"leapfrog", "consistent", 0.3}, Case{"leapfrog", "consistent", 0.1}}) {
    SCOPED_TRACE(std::string(c.integrator) + " " + c.gradient + " CFL " + std::to_string(c.cfl));
    auto j = small_scene("dislocation", 150);
    j["time"]["integrator"] = c.integrator;
    j["time"]["cfl"] = c.cfl;
    j["velocity_gradient"] = c.gradient;
    run::Simulation sim(make(j));
    while (sim.time() < 15e-6) ASSERT_FALSE(sim.step().has_value());
    const auto b = sim.energy_budget();
    const double err = (b.total() - sim.initial_energy()) / sim.initial_kinetic();
    std::printf("[ measured ] %s %s CFL %.2f: KE %.3f, heat %.3f, elastic %.3f, stored %.3f, anvil %.3f of KE0; error %.2e\n",
                c.integrator, c.gradient, c.cfl, b.kinetic / sim.initial_kinetic(),
                (b.internal - sim.initial_energy() + sim.initial_kinetic()) / sim.initial_kinetic(),
                b.elastic / sim.initial_kinetic(), b.stored / sim.initial_kinetic(), b.anvil_loss / sim.initial_kinetic(), err);
    EXPECT_LT(b.kinetic, 0.5 * sim.initial_kinetic());  // the plasticity did work
    EXPECT_GT(b.stored, 0.0);
    if (std::string(c.integrator) == "symplectic") {
      EXPECT_LT(std::fabs(err), 0.08);  // the symplectic Euler advances the stress with the old velocity
    } else if (c.cfl > 0.2) {
      EXPECT_LT(std::fabs(err), 0.08);
      last = err;
    } else {
      EXPECT_LT(std::fabs(err), 0.6 * std::fabs(last)) << "first order in the step";
      EXPECT_LT(std::fabs(err), 0.025);
    }
  }
}

TEST(Simulation, BlowUpStopsNamingStepParticleAndQuantityAndKeepsTheCheckpoint) {
  auto j = small_scene("elastic", 50);
  j["output"]["checkpoint_every_s"] = 1e-7;
  j["time"]["end_time_s"] = 5e-6;
  const auto dir = test::temp_dir("blowup");
  {
    run::Simulation sim(make(j));
    for (int s = 0; s < 30; ++s) ASSERT_FALSE(sim.step().has_value());
    shot::save_checkpoint((dir / "checkpoint.h5").string(), sim);
    sim.particles().E[17] = std::nan("");
    const auto f = sim.step();
    ASSERT_TRUE(f.has_value());
    EXPECT_EQ(f->particle, 17u);
    EXPECT_EQ(f->step, 31);
    EXPECT_NE(f->quantity.find("energy"), std::string::npos) << f->quantity;
  }
  // the checkpoint from before is intact and a restart continues from it
  run::Simulation again(make(j));
  shot::resume_from_checkpoint((dir / "checkpoint.h5").string(), again);
  EXPECT_EQ(again.steps(), 30);
  EXPECT_FALSE(again.step().has_value());
}

TEST(Simulation, RestartContinuesToTheSameState) {
  for (const char* integrator : {"symplectic", "leapfrog"}) {
    SCOPED_TRACE(integrator);
    auto j = small_scene("dislocation", 100);
    j["time"]["end_time_s"] = 2e-6;
    j["time"]["integrator"] = integrator;
    const auto dir = test::temp_dir("restart");
    run::Simulation a(make(j));
    for (int s = 0; s < 40; ++s) ASSERT_FALSE(a.step().has_value());
    shot::save_checkpoint((dir / "c.h5").string(), a);
    for (int s = 0; s < 40; ++s) ASSERT_FALSE(a.step().has_value());
    run::Simulation b(make(j));
    shot::resume_from_checkpoint((dir / "c.h5").string(), b);
    for (int s = 0; s < 40; ++s) ASSERT_FALSE(b.step().has_value());
    for (std::size_t i = 0; i < a.particles().n; i += 17) {
      EXPECT_EQ(a.particles().x[2][i], b.particles().x[2][i]);
      EXPECT_EQ(a.particles().S[8][i], b.particles().S[8][i]);
    }
    // the run's statistics continue too (the checkpoint holds the whole run state)
    EXPECT_GT(a.plastic_substeps(), 0);
    EXPECT_EQ(a.plastic_substeps(), b.plastic_substeps());
    EXPECT_EQ(a.neighbour_builds(), b.neighbour_builds());
    EXPECT_EQ(a.peak_face_strain_rate(), b.peak_face_strain_rate());
    EXPECT_EQ(a.stats().peak_temperature, b.stats().peak_temperature);
    EXPECT_EQ(a.energy_budget().anvil_loss, b.energy_budget().anvil_loss);
  }
}

// A free elastic rod ringing in its axial stretch mode, far from the anvil: nothing dissipates but
// the viscosity of approaching pairs, so the total energy may only fall. At CFL 0.3 the leapfrog
// step keeps it; the Euler steps advance the stress with the old velocity and pump energy in.
TEST(Simulation, LeapfrogKeepsAFreeElasticVibrationBoundedAtCfl03) {
  auto energy_growth = [&](const char* integrator) {
    auto j = small_scene("elastic", 0);
    j["time"]["integrator"] = integrator;
    j["time"]["cfl"] = 0.3;
    run::Simulation sim(make(j));
    auto& p = sim.particles();
    for (std::size_t i = 0; i < p.n; ++i) p.v[2][i] = 20.0 * (p.x[2][i] - 0.005) / 0.005 + 30.0;
    const double E0 = total_energy(sim, 0.34), KE0 = sim.diagnostics().kinetic;
    double worst = 0;
    for (int s = 0; s < 1500; ++s) {
      if (sim.step().has_value()) return 1e300;
      worst = std::max(worst, (total_energy(sim, 0.34) - E0) / KE0);
    }
    return worst;
  };
  const double leap = energy_growth("leapfrog"), sympl = energy_growth("symplectic");
  std::printf("[ measured ] CFL 0.3, 1500 steps: largest energy gain / KE0: leapfrog %.2e, symplectic %.2e\n", leap,
              sympl);
  // the staggered velocity makes the measured kinetic energy oscillate by O((omega dt)^2)
  EXPECT_LT(leap, 0.05);
  EXPECT_GT(sympl, 0.2);
}

// The leapfrog step converges in the step size: a plastic j2 shot at CFL 0.05 and at 0.3 ends at
// the same length and face diameter.
TEST(Simulation, LeapfrogShotDoesNotDependOnTheStepSize) {
  auto final_shape = [&](double cfl) {
    auto j = small_scene("j2", 150);
    j["time"]["integrator"] = "leapfrog";
    j["time"]["cfl"] = cfl;
    j["time"]["end_time_s"] = 15e-6;
    run::Simulation sim(make(j));
    while (sim.time() < 15e-6) EXPECT_FALSE(sim.step().has_value());
    return std::pair{sim.gauge().length(sim.particles()), sim.gauge().face_diameter(sim.particles())};
  };
  const auto [L1, D1] = final_shape(0.05);
  const auto [L2, D2] = final_shape(0.3);
  std::printf("[ measured ] CFL 0.05 -> 0.3: length %.4f -> %.4f mm, face diameter %.4f -> %.4f mm\n", L1 * 1e3,
              L2 * 1e3, D1 * 1e3, D2 * 1e3);
  EXPECT_LT(L1, 0.0098);  // it did deform
  EXPECT_NEAR(L2, L1, 2e-3 * L1);
  EXPECT_NEAR(D2, D1, 5e-3 * D1);
}

TEST(Simulation, ResultsDoNotDependOnTheThreadCount) {
  for (const char* integrator : {"symplectic", "leapfrog"}) {
  SCOPED_TRACE(integrator);
  auto j = small_scene("dislocation", 150);
  j["time"]["integrator"] = integrator;
  auto run_with = [&](int threads) {
    omp_set_num_threads(threads);
    run::Simulation sim(make(j));
    for (int s = 0; s < 60; ++s) EXPECT_FALSE(sim.step().has_value());
    return sim.particles();
  };
  const int maxt = omp_get_max_threads();
  const auto a = run_with(1), b = run_with(std::max(2, maxt));
  omp_set_num_threads(maxt);
  for (std::size_t i = 0; i < a.n; ++i) {  // full neighbour lists: every sum in the same order
    ASSERT_EQ(a.x[2][i], b.x[2][i]);
    ASSERT_EQ(a.S[8][i], b.S[8][i]);
    ASSERT_EQ(a.E[i], b.E[i]);
  }
  }
}

TEST(SphTaylorCli, RefusesABadSceneBeforeRunning) {
  const auto dir = test::temp_dir("cli");
  auto j = small_scene("elastic", 50);
  j["rod"]["diameter_m"] = "wide";
  std::ofstream(dir / "bad.json") << j.dump();
  const auto r = test::run(std::string(SPH_TAYLOR_EXE) + " --scene " + (dir / "bad.json").string() + " --out " +
                           (dir / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/rod/diameter_m: expected a number"), std::string::npos) << r.output;
}

// What a user runs: the same shot with mpirun writes the same files as one process (rank 0 writes
// them from the gathered state; the diagnostics are taken over all particles, so even the energies
// in the time series agree to the last digit), and a run stopped and resumed on ranks ends there too.
TEST(SphTaylorCli, TwoRanksWriteTheSameShotAsOne) {
  const auto dir = test::temp_dir("cli_ranks");
  auto j = small_scene("dislocation", 150);
  j["time"]["integrator"] = "leapfrog";
  j["time"]["cfl"] = 0.3;
  j["time"]["end_time_s"] = 6e-6;
  j["output"]["timeseries_every_steps"] = 10;
  j["output"]["checkpoint_every_s"] = 3e-6;
  std::ofstream(dir / "s.json") << j.dump();
  const std::string scene = " --scene " + (dir / "s.json").string() + " --out ";
  const std::string mpi = std::string(MPIEXEC_EXE) + " --allow-run-as-root --oversubscribe -np 2 env OMP_NUM_THREADS=1 ";
  const auto one = test::run(std::string(SPH_TAYLOR_EXE) + scene + (dir / "one").string());
  ASSERT_EQ(one.code, 0) << one.output;
  const auto two = test::run(mpi + SPH_TAYLOR_EXE + scene + (dir / "two").string());
  ASSERT_EQ(two.code, 0) << two.output;
  EXPECT_NE(two.output.find("2 rank(s) x 1 thread(s)"), std::string::npos) << two.output;
  auto text = [](const std::filesystem::path& f) {
    std::ifstream in(f);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_FALSE(text(dir / "one/snapshots/final.xyz").empty());
  EXPECT_EQ(text(dir / "one/snapshots/final.xyz"), text(dir / "two/snapshots/final.xyz"));
  EXPECT_EQ(text(dir / "one/timeseries.csv"), text(dir / "two/timeseries.csv"));
  const auto s1 = json::parse(text(dir / "one/summary.json")), s2 = json::parse(text(dir / "two/summary.json"));
  EXPECT_EQ(s2["ranks"], 2);
  EXPECT_EQ(s1["final_length_mm"], s2["final_length_mm"]);
  EXPECT_EQ(s1["final_diameter_mm"], s2["final_diameter_mm"]);
  ASSERT_TRUE(s1.contains("face_check") && s2.contains("face_check"));
  EXPECT_EQ(s1.at("face_check"), s2.at("face_check"));
  EXPECT_EQ(s1.at("face_check").at("ok"), true) << s1.at("face_check").dump();  // a face flat on the anvil
  EXPECT_EQ(one.output.find("is not the footprint"), std::string::npos) << one.output;
  EXPECT_EQ(s1["steps"], s2["steps"]);
  // the first half on 2 ranks, resumed on 3 for the second half: the one-process end state
  auto half = j;
  half["time"]["end_time_s"] = 3e-6;
  std::ofstream(dir / "half.json") << half.dump();
  const auto a = test::run(mpi + SPH_TAYLOR_EXE + " --scene " + (dir / "half.json").string() + " --out " +
                           (dir / "resumed").string());
  ASSERT_EQ(a.code, 0) << a.output;
  std::string mpi3 = mpi;
  mpi3.replace(mpi3.find("-np 2"), 5, "-np 3");
  const auto b = test::run(mpi3 + SPH_TAYLOR_EXE + scene + (dir / "resumed").string() + " --restart");
  ASSERT_EQ(b.code, 0) << b.output;
  EXPECT_NE(b.output.find("resumed at"), std::string::npos) << b.output;
  EXPECT_EQ(text(dir / "one/snapshots/final.xyz"), text(dir / "resumed/snapshots/final.xyz"));
  // the HDF5 snapshot holds the same on 1, 2 and (resumed) 3 ranks; ParaView's index beside it
  const std::string h1 = test::h5_contents((dir / "one/snapshots/final.h5").string());
  EXPECT_NE(h1.find("position ["), std::string::npos) << h1.substr(0, 300);
  EXPECT_EQ(h1, test::h5_contents((dir / "two/snapshots/final.h5").string()));
  EXPECT_EQ(h1, test::h5_contents((dir / "resumed/snapshots/final.h5").string()));
  EXPECT_NE(text(dir / "resumed/snapshots/final.xmf").find("final.h5:/velocity"), std::string::npos);
  EXPECT_NE(text(dir / "resumed/snapshots/snapshots.xmf").find("CollectionType=\"Temporal\""), std::string::npos);
}
