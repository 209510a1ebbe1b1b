// eos-query as a careless or hostile user runs it: special files, outputs onto inputs, devices.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "annsph/eos/annp_format.hpp"
#include "run_command.hpp"
#include "test_nets.hpp"

using namespace annsph;
using namespace annsph::test;
namespace fs = std::filesystem;

namespace {
std::string text(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
}  // namespace

class EosQueryHostile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = temp_dir("eosqh");
    eos = (dir / "Cu.EOS.ANNp").string();
    eos::write_annp_file(eos, KnownNet().net());
    in = (dir / "pts.csv").string();
    std::ofstream(in) << "rho,E\n8930,1e5\n";
  }
  CommandResult q(const std::string& args) const {
    return run("timeout 60 " + std::string(EOS_QUERY_EXE) + " --eos " + eos + " " + args);
  }
  fs::path dir;
  std::string eos, in;
};

TEST_F(EosQueryHostile, OutOntoDevNullIsRefusedAndDevNullStaysADevice) {
  const auto r = q("--in " + in + " --out /dev/null");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("not a regular file"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST_F(EosQueryHostile, OutEqualToAnInputIsRefusedAndTheInputKept) {
  const std::string before = text(in), eos_before = text(eos);
  auto r = q("--in " + in + " --out " + in);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("same file as the input --in"), std::string::npos) << r.output;
  r = q("--in " + in + " --out " + eos);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(text(in), before);
  EXPECT_EQ(text(eos), eos_before);
}

TEST_F(EosQueryHostile, OutADirectoryIsAnErrorNotAnAbort) {
  const auto r = q("--in " + in + " --out " + dir.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("is a directory"), std::string::npos) << r.output;
}

TEST_F(EosQueryHostile, EosFromADeviceIsRefusedNotReadForever) {
  const auto r = run("timeout 60 " + std::string(EOS_QUERY_EXE) + " --eos /dev/zero --rho 8930 --E 1e5");
  EXPECT_EQ(r.code, 2) << r.output;  // timeout would give 124
  EXPECT_NE(r.output.find("/dev/zero"), std::string::npos) << r.output;
}

TEST_F(EosQueryHostile, NonFiniteValuesAreRefusedUnderEveryPolicy) {
  for (const char* policy : {"error", "warn", "clamp"})
    for (const char* v : {"nan", "inf", "-inf"}) {
      const auto r = q(std::string("--rho ") + v + " --E 1e5 --policy " + policy);
      EXPECT_EQ(r.code, 2) << policy << " " << v << ": " << r.output;
      EXPECT_NE(r.output.find("--rho: expected a finite number"), std::string::npos) << r.output;
    }
}

TEST_F(EosQueryHostile, SidecarWiderThanTheFilesBoxIsRefused) {
  const auto box = KnownNet().net().input_ranges();
  std::ofstream(eos + ".json") << nlohmann::json{{"format", "Cu.EOS.ANNp"},
                                                 {"format_version", 1},
                                                 {"training_ranges", {{"rho", {box[0].min, box[0].max * 2}},
                                                                      {"E", {box[1].min, box[1].max}}}}}.dump();
  const auto r = q("--rho 8930 --E 1e5");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("/training_ranges/rho"), std::string::npos) << r.output;
}

TEST_F(EosQueryHostile, BatchInverseWithoutSolutionIsAnErrorUnderTheDefaultPolicy) {
  std::ofstream(dir / "rt.csv") << "rho,T\n8930,99999\n";
  const std::string out = (dir / "res.csv").string();
  auto r = q("--in " + (dir / "rt.csv").string() + " --out " + out);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("1 of 1 points have no solution"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  r = q("--in " + (dir / "rt.csv").string() + " --out " + out + " --policy warn");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(text(out).find("nan"), std::string::npos);
}

TEST_F(EosQueryHostile, AHugeTokenIsNotEchoedWhole) {
  std::ofstream(dir / "big.csv") << "rho,E\n" << std::string(200000, '7') << "x,1e5\n";
  const auto r = q("--in " + (dir / "big.csv").string() + " --out " + (dir / "o.csv").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_LT(r.output.size(), 2000u) << r.output.substr(0, 300);
}
