#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "isotherm_run.hpp"
#include "lammps_session.hpp"
#include "md_config.hpp"
#include "test_nets.hpp"

using namespace annsph;
using namespace annsph::md;

namespace {
MdConfig cu(const std::string& style, const std::string& file, std::vector<std::string> el = {"Cu"},
            std::vector<double> m = {63.546}) {
  nlohmann::json j = {{"potential", {{"pair_style", style}, {"file", file}}}, {"elements", el}, {"masses_amu", m},
                      {"lattice", {{"repeat", 2}}}};
  return md_config_from_json(j, "test", ".");
}
double static_pressure(const MdConfig& c, double a0_m, const std::string& log) {
  LammpsSession l(MPI_COMM_SELF, log);
  l.commands(lammps_setup_commands(c, a0_m));
  l.command("run 0");
  return l.thermo("press") * kBar;
}
}  // namespace

TEST(ForceField, MishinCuLatticeConstantAndCohesiveEnergy) {
  const auto dir = annsph::test::temp_dir("ff");
  const auto r = compute_static_reference(MPI_COMM_SELF, cu("eam/alloy", "Cu_mishin1.eam.alloy"), (dir / "ref.log").string());
  EXPECT_NEAR(r.a0_m * 1e10, 3.615, 0.001);          // Mishin et al. 2001
  EXPECT_NEAR(-r.E0_J_per_atom / kEv, 3.54, 0.001);
}

TEST(ForceField, AdpAlCuAndMishinEamAgreeForPureCopper) {
  const auto dir = annsph::test::temp_dir("ff2");
  const auto eam = cu("eam/alloy", "Cu_mishin1.eam.alloy");
  // AlCu.adp lists Al then Cu; a pure-Cu box uses type 1 mapped to Cu
  const auto adp = cu("adp", "AlCu.adp", {"Cu"});
  for (double strain : {-0.06, -0.02, 0.0, 0.03}) {
    const double a = 3.615e-10 * (1 + strain);
    const double pe = static_pressure(eam, a, (dir / "eam.log").string());
    const double pa = static_pressure(adp, a, (dir / "adp.log").string());
    EXPECT_NEAR(pe, pa, 0.1e9) << "strain " << strain;
  }
}
