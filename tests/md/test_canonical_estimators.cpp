#include <gtest/gtest.h>

#include <cmath>

#include "canonical_estimators.hpp"
#include "isotherm_run.hpp"
#include "md_config.hpp"
#include "test_nets.hpp"

using namespace annsph;
using namespace annsph::md;

namespace {
// 108 atoms, a short tension branch at 600 K: about a second
MdConfig tiny() {
  nlohmann::json j = {{"potential", {{"pair_style", "eam/alloy"}, {"file", "Cu_mishin1.eam.alloy"}}},
                      {"lattice", {{"repeat", 3}}},
                      {"strain_rate_per_s", 5e10},
                      {"max_tension_strain", 0.04},
                      {"timestep_s", 2e-15},
                      {"equilibration_s", 0.6e-12},
                      {"block_steps", 20},
                      {"sample_every_steps", 2},
                      {"seed", 11}};
  return md_config_from_json(j, "test", ".");
}
}  // namespace

TEST(CanonicalEstimators, TinyLammpsRunGivesTheThermostatsTAndPotentialEnergyPlusEquipartition) {
  const auto dir = annsph::test::temp_dir("canon");
  const MdConfig c = tiny();
  const StaticReference ref = compute_static_reference(MPI_COMM_SELF, c, (dir / "ref.log").string());
  const double T = 600;
  const Curve cv = run_branch(MPI_COMM_SELF, c, ref, T, Branch::Tension, (dir / "t.log").string(), nullptr);
  const double N = cv.natoms, m = mean_atom_mass_kg(c);
  ASSERT_EQ(N, 108);
  ASSERT_GE(cv.P.size(), 19u);
  double T_mean = 0, KE_mean = 0;
  for (size_t i = 0; i < cv.P.size(); ++i) {
    EXPECT_EQ(cv.T[i], T);
    // E = <PE> + 3/2 k_B T per atom, from the 0 K reference
    EXPECT_NEAR(cv.E[i], cv.raw.PE[i] + 1.5 * kBoltzmann * T / m, 1e-9 * std::fabs(cv.E[i]));
    EXPECT_NEAR(cv.raw.E[i], cv.raw.PE[i] + cv.raw.KE[i], 1e-9 * std::fabs(cv.raw.E[i]));
    // LAMMPS's own pressure is the virial plus the kinetic part at the block's temperature over
    // its 3N - 3 degrees of freedom: swapping that part for N k_B T / V is all that differs
    const double V = m * N / cv.rho[i];
    EXPECT_NEAR(cv.P[i] - cv.raw.P[i], (N * T - (N - 1) * cv.raw.T[i]) * kBoltzmann / V, 1e5) << i;
    // 1e-5: LAMMPS metal units carry an older k_B (8.617343e-5 eV/K)
    EXPECT_NEAR(cv.raw.KE[i] * m, 1.5 * kBoltzmann * cv.raw.T[i] * (N - 1) / N, 1e-5 * cv.raw.KE[i] * m);
    T_mean += cv.raw.T[i] / static_cast<double>(cv.P.size());
    KE_mean += cv.raw.KE[i] * m / static_cast<double>(cv.P.size());
  }
  // the thermostat holds the kinetic temperature at T on average (block scatter ~ T sqrt(2/3N) / 3)
  EXPECT_NEAR(T_mean, T, 0.05 * T);
  EXPECT_NEAR(KE_mean, 1.5 * kBoltzmann * T, 0.05 * 1.5 * kBoltzmann * T);
}

TEST(CanonicalEstimators, BlockFormulasInSI) {
  BlockRaw b;
  b.PE_J = -3.5 * 108 * kEv;
  b.P_virial_Pa = 2e9;
  b.V_m3 = 108 * 1.18e-29;
  const BlockCanonical c = canonical_block(b, 108, 300, -3.54 * kEv, 1.0552e-25);
  EXPECT_EQ(c.T_K, 300);
  EXPECT_NEAR(c.E_J_per_kg, (0.04 * kEv + 1.5 * kBoltzmann * 300) / 1.0552e-25, 1e-6);
  EXPECT_NEAR(c.P_Pa, 2e9 + kBoltzmann * 300 / 1.18e-29, 1);
}
