#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "annsph/common/hdf5_io.hpp"
#include "run_command.hpp"
#include "test_nets.hpp"

using namespace annsph;
using namespace annsph::test;

namespace {
// 108 atoms, fast rate: seconds per run, same protocol as the presets.
const char* kTiny = R"({
  "potential": {"pair_style": "eam/alloy", "file": "Cu_mishin1.eam.alloy"},
  "lattice": {"repeat": 3},
  "temperatures_K": [300, 600],
  "validation_temperatures_K": [],
  "strain_rate_per_s": 5e10,
  "timestep_s": 2e-15,
  "equilibration_s": 2e-12,
  "block_steps": 20,
  "sample_every_steps": 2,
  "seed": 7
})";

std::string md(const std::string& args) { return std::string(MD_ISOTHERMS_EXE) + " " + args; }
}  // namespace

class MdIsotherms : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir = new std::filesystem::path(temp_dir("mdcli"));
    std::ofstream(*dir / "tiny.json") << kTiny;
    const auto r = run(md("--config " + (*dir / "tiny.json").string() + " --out " + (*dir / "a.h5").string()));
    ASSERT_EQ(r.code, 0) << r.output;
    output = new std::string(r.output);
  }
  static std::filesystem::path* dir;
  static std::string* output;
};
std::filesystem::path* MdIsotherms::dir = nullptr;
std::string* MdIsotherms::output = nullptr;

TEST_F(MdIsotherms, TinyIsothermIsPhysicalAndInSI) {
  const auto f = h5::File::open_read((*dir / "a.h5").string());
  const auto rho = f.read("/isotherms/T300K/rho"), P = f.read("/isotherms/T300K/P"), K = f.read("/isotherms/T300K/K"),
             E = f.read("/isotherms/T300K/E");
  ASSERT_GT(rho.size(), 60u);
  for (size_t i = 1; i < rho.size(); ++i) {
    EXPECT_GT(rho[i], rho[i - 1]);
    EXPECT_GT(P[i], P[i - 1] - 0.3e9) << "P must rise with density (block noise aside) at " << i;
  }
  EXPECT_LT(P.front(), -5e9);  // tension down to several GPa before cavitation
  EXPECT_GT(P.back(), 99e9);   // compression to the configured 100 GPa
  // SI: density of copper, energies of order 1e5 J/kg at 300 K
  EXPECT_GT(rho[rho.size() / 3], 6000);
  EXPECT_LT(rho[rho.size() / 3], 12000);
  for (double e : E) EXPECT_GT(e, 0);
  // K against a finite difference of the raw curve (over +-5 blocks, as noisy as the data)
  for (size_t i = 10; i + 10 < rho.size(); i += 15) {
    const double fd = rho[i] * (P[i + 5] - P[i - 5]) / (rho[i + 5] - rho[i - 5]);
    EXPECT_NEAR(K[i], fd, 0.15 * fd + 5e9) << i;
  }
  for (const char* d : {"rho", "E", "P", "T", "K"}) EXPECT_TRUE(f.has_attr(std::string("/dataset/") + d, "units"));
  EXPECT_EQ(f.attr_string("/dataset/rho", "units"), "kg/m^3");
  EXPECT_EQ(f.attr_string("/dataset/E", "units"), "J/kg");
  EXPECT_EQ(f.attr_string("/dataset/P", "units"), "Pa");
  EXPECT_EQ(f.attr_string("/", "potential_file"), "/usr/share/lammps/potentials/Cu_mishin1.eam.alloy");
  EXPECT_NE(output->find("training pairs"), std::string::npos);
}

TEST_F(MdIsotherms, CanonicalIsothermsKeepTheirRawBlocksAndGiveCoppersGrueneisen) {
  const auto f = h5::File::open_read((*dir / "a.h5").string());
  EXPECT_EQ(f.attr_double("/", "format_version"), 2);
  const auto T = f.read("/isotherms/T600K/T"), Traw = f.read("/isotherms/T600K/raw/T");
  ASSERT_EQ(T.size(), Traw.size());
  double mean = 0;
  for (size_t i = 0; i < T.size(); ++i) {
    EXPECT_EQ(T[i], 600);
    mean += Traw[i] / static_cast<double>(T.size());
  }
  EXPECT_NEAR(mean, 600, 30);  // the kinetic temperature scatters about the thermostat's
  for (const char* d : {"P", "P_virial", "E", "PE", "KE"})
    EXPECT_EQ(f.length(std::string("/isotherms/T600K/raw/") + d), static_cast<long>(T.size())) << d;
  // T's block scatter is gone; E's is smaller than the block's total energy's
  EXPECT_NEAR(f.attr_double("/isotherms/T600K", "noise_T_K"), 0.0, 1e-9);
  EXPECT_GT(f.attr_double("/isotherms/T600K", "noise_raw_T_K"), 10.0);
  EXPECT_LT(f.attr_double("/isotherms/T600K", "noise_E_J_per_kg"), f.attr_double("/isotherms/T600K", "noise_raw_E_J_per_kg"));
  // copper's Grueneisen parameter is about 2; 108 atoms scatter, so the median is the test
  auto G = f.read("/grueneisen/Gamma");
  ASSERT_GT(G.size(), 5u);
  EXPECT_EQ(f.attr_string("/grueneisen/Gamma", "units"), "1");
  std::nth_element(G.begin(), G.begin() + G.size() / 2, G.end());
  EXPECT_GT(G[G.size() / 2], 1.5);
  EXPECT_LT(G[G.size() / 2], 2.5);
  for (double t : f.read("/grueneisen/T_low")) EXPECT_EQ(t, 300);
}

TEST_F(MdIsotherms, InterruptedRunResumesToTheSameData) {
  const std::string cfg = (*dir / "tiny.json").string(), out = (*dir / "b.h5").string();
  // kill -9 once the first run's part file exists
  const auto k = run("( " + md("--config " + cfg + " --out " + out) + " > " + (*dir / "b.log").string() +
                     " 2>&1 & pid=$!; for i in $(seq 600); do [ -f " + out + ".parts/T300K_compression.h5 ] && break; "
                     "sleep 0.1; done; kill -9 $pid; wait $pid ) ");
  EXPECT_FALSE(std::filesystem::exists(out));
  const auto r = run(md("--config " + cfg + " --out " + out));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("done earlier"), std::string::npos) << r.output;
  const auto a = h5::File::open_read((*dir / "a.h5").string()), b = h5::File::open_read(out);
  for (const char* d : {"/dataset/rho", "/dataset/E", "/dataset/P", "/dataset/T", "/dataset/K"}) EXPECT_EQ(a.read(d), b.read(d)) << d;
}

// smoothing_points only changes the merge: the finished runs are reused, E and P become the local
// quadratic through the per-block estimators (kept under block/), which lie about it with the stored noise
TEST_F(MdIsotherms, SmoothingReusesTheRunsAndKeepsTheBlockValues) {
  const auto parts = *dir / "s.h5.parts";
  std::filesystem::copy(*dir / "a.h5.parts", parts);
  auto cfg = nlohmann::json::parse(kTiny);
  cfg["smoothing_points"] = 21;
  std::ofstream(*dir / "smooth.json") << cfg.dump();
  const auto r = run(md("--config " + (*dir / "smooth.json").string() + " --out " + (*dir / "s.h5").string()));
  ASSERT_EQ(r.code, 0) << r.output;
  long reused = 0;
  for (size_t at = r.output.find("done earlier"); at != std::string::npos; at = r.output.find("done earlier", at + 1)) ++reused;
  EXPECT_EQ(reused, 4) << r.output;  // both temperatures, both branches: no LAMMPS run
  const auto a = h5::File::open_read((*dir / "a.h5").string()), s = h5::File::open_read((*dir / "s.h5").string());
  const std::string g = "/isotherms/T600K";
  EXPECT_EQ(s.read(g + "/block/E"), a.read(g + "/E"));
  EXPECT_EQ(s.read(g + "/block/P"), a.read(g + "/P"));
  EXPECT_EQ(s.read(g + "/K"), a.read(g + "/K"));  // K from the per-block pressures in both
  EXPECT_EQ(s.attr_double(g, "noise_E_J_per_kg"), a.attr_double(g, "noise_E_J_per_kg"));
  EXPECT_EQ(s.attr_double(g, "smoothing_points"), 21);
  const auto rho = s.read(g + "/rho"), E = s.read(g + "/E"), Eb = s.read(g + "/block/E");
  ASSERT_EQ(E.size(), Eb.size());
  double ss = 0, rough_s = 0, rough_b = 0;
  for (size_t i = 0; i < E.size(); ++i) ss += (E[i] - Eb[i]) * (E[i] - Eb[i]);
  for (size_t i = 1; i + 1 < E.size(); ++i)  // second differences: the smoothed curve has almost none of the noise's
    rough_s += std::fabs(E[i + 1] - 2 * E[i] + E[i - 1]), rough_b += std::fabs(Eb[i + 1] - 2 * Eb[i] + Eb[i - 1]);
  const double rms = std::sqrt(ss / static_cast<double>(E.size())), noise = s.attr_double(g, "noise_E_J_per_kg");
  EXPECT_GT(rms, 0.3 * noise);
  EXPECT_LT(rms, 1.5 * noise);
  EXPECT_LT(rough_s, 0.2 * rough_b);
  // the training pairs are the smoothed curves
  const auto dE = s.read("/dataset/E");
  EXPECT_NE(std::find(dE.begin(), dE.end(), E[E.size() / 2]), dE.end());
}

TEST_F(MdIsotherms, ConfigErrorsStopBeforeLammps) {
  std::ofstream(*dir / "bad.json") << R"({"potential": {"file": "Cu_mishin1.eam.alloy"}, "temperatures_K": [-1]})";
  const auto r = run(md("--config " + (*dir / "bad.json").string() + " --out " + (*dir / "c.h5").string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/temperatures_K/0"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(*dir / "c.h5.parts"));
}
