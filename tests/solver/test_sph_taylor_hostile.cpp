// sph-taylor as a careless or hostile user runs it: odd --out values, numbers beyond a double,
// reused output folders and planted symlinks. Every case ends with a message and rc 2, never an
// abort (rc 134), and never writes outside --out.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "test_nets.hpp"

using namespace annsph;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {
json tiny_scene() {
  return {{"rod", {{"length_m", 0.008}, {"diameter_m", 0.004}}},
          {"particles", {{"spacing_m", 1e-3}}},
          {"impact_velocity_m_s", 50},
          {"material", {{"model", "elastic"}}},
          {"eos", {{"type", "linear"}, {"rho0_kg_m3", 8930}, {"K0_Pa", 140e9}, {"cv_J_kgK", 385}}},
          {"time", {{"integrator", "symplectic"}, {"cfl", 0.2}, {"end_time_s", 2e-6}}},
          {"output", {{"progress_every_s", 1e6}, {"checkpoint_every_s", 0}, {"snapshot_every_s", 0.5e-6}}}};
}
test::CommandResult sph(const fs::path& scene, const std::string& out) {
  return test::run(std::string(SPH_TAYLOR_EXE) + " --scene " + scene.string() + " --out " + out);
}
int count_snapshots(const fs::path& d) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(d / "snapshots")) n += e.path().filename().string().rfind("snap_", 0) == 0;
  return n;
}
}  // namespace

TEST(SphTaylorHostile, OutThatIsNoWritableDirectoryIsAnError) {
  const auto dir = test::temp_dir("sphout");
  std::ofstream(dir / "s.json") << tiny_scene().dump();
  std::ofstream(dir / "a_file") << "x\n";
  for (const std::string& out : {(dir / "a_file").string(), std::string("''"), std::string("/proc/annsph_out"),
                                std::string("/sys/annsph_out")}) {
    const auto r = sph(dir / "s.json", out);
    EXPECT_EQ(r.code, 2) << out << ": " << r.output;
    EXPECT_NE(r.output.find("sph-taylor: error:"), std::string::npos) << out << ": " << r.output;
  }
  std::ifstream in(dir / "a_file");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "x\n");
}

TEST(SphTaylorHostile, EndTimeBeyondADoubleNamesTheFile) {
  const auto dir = test::temp_dir("sph1e999");
  auto text = tiny_scene().dump();
  text.replace(text.find("2e-06"), 5, "1e999");
  std::ofstream(dir / "s.json") << text;
  const auto r = sph(dir / "s.json", (dir / "out").string());
  EXPECT_EQ(r.code, 2) << text << r.output;
  EXPECT_NE(r.output.find("s.json: invalid JSON"), std::string::npos) << r.output;
}

TEST(SphTaylorHostile, NewRunReplacesTheOutputsOfAnOldOneAndFailureLeavesNoOldSummary) {
  const auto dir = test::temp_dir("sphreuse");
  std::ofstream(dir / "s.json") << tiny_scene().dump();
  const std::string out = (dir / "out").string();
  auto r = sph(dir / "s.json", out);
  ASSERT_EQ(r.code, 0) << r.output;
  const int first = count_snapshots(out);
  ASSERT_GT(first, 0);
  std::ofstream(fs::path(out) / "snapshots" / "snap_00042.xyz") << "old\n";
  r = sph(dir / "s.json", out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(count_snapshots(out), first);
  EXPECT_TRUE(fs::exists(fs::path(out) / "snapshots" / "snap_00000.xyz"));
  EXPECT_FALSE(fs::exists(fs::path(out) / "snapshots" / "snap_00042.xyz"));
  // the same folder, a run that fails: failure.json alone
  auto j = tiny_scene();
  j["time"]["max_energy_error"] = 0.0;
  j["impact_velocity_m_s"] = 300;
  std::ofstream(dir / "fail.json") << j.dump();
  r = sph(dir / "fail.json", out);
  ASSERT_EQ(r.code, 3) << r.output;
  EXPECT_TRUE(fs::exists(fs::path(out) / "failure.json"));
  EXPECT_FALSE(fs::exists(fs::path(out) / "summary.json"));
}

TEST(SphTaylorHostile, PlantedTimeseriesSymlinkIsNotWrittenThrough) {
  const auto dir = test::temp_dir("sphlink");
  std::ofstream(dir / "s.json") << tiny_scene().dump();
  std::ofstream(dir / "victim") << "precious\n";
  fs::create_directories(dir / "out");
  fs::create_symlink(dir / "victim", dir / "out" / "timeseries.csv");
  const auto r = sph(dir / "s.json", (dir / "out").string());
  EXPECT_EQ(r.code, 0) << r.output;
  std::ifstream in(dir / "victim");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "precious\n");
  EXPECT_FALSE(fs::is_symlink(dir / "out" / "timeseries.csv"));
}

TEST(SphTaylorHostile, ASpacingTooFineForTheMemoryIsRefusedWithTheEstimate) {
  const auto dir = test::temp_dir("sphmem");
  auto j = tiny_scene();
  j["rod"] = {{"length_m", 0.040}, {"diameter_m", 0.008}};
  j["particles"]["spacing_m"] = 2.4e-5;  // about 3e8 particles
  std::ofstream(dir / "s.json") << j.dump();
  auto r = sph(dir / "s.json", (dir / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("particles need an estimated"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("of this machine's memory"), std::string::npos) << r.output;
  // a small shot under a limit below its estimate is refused too: --max-memory decides
  r = sph(dir / "s.json", (dir / "out").string() + " --max-memory 1e6");
  EXPECT_EQ(r.code, 2) << r.output;
  std::ofstream(dir / "small.json") << tiny_scene().dump();
  r = sph(dir / "small.json", (dir / "out2").string() + " --max-memory 1e6");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("allowed by --max-memory"), std::string::npos) << r.output;
  r = sph(dir / "small.json", (dir / "out2").string() + " --max-memory 1e9");
  EXPECT_EQ(r.code, 0) << r.output;
}
