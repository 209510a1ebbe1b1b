// Strings from an md config reach LAMMPS commands; LAMMPS runs `shell` lines and expands `$`.
// Hostile or broken input must be refused before LAMMPS sees it, or, where only LAMMPS can tell,
// be reported with the run, the command and LAMMPS's own message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "annsph/common/error.hpp"
#include "isotherm_run.hpp"
#include "lammps_input.hpp"
#include "md_config.hpp"
#include "run_command.hpp"
#include "test_nets.hpp"

using namespace annsph;
using namespace annsph::test;
namespace fs = std::filesystem;

namespace {
std::string md_cli(const std::string& args) { return std::string(MD_ISOTHERMS_EXE) + " " + args; }
nlohmann::json tiny() {
  return {{"potential", {{"pair_style", "eam/alloy"}, {"file", "Cu_mishin1.eam.alloy"}}},
          {"lattice", {{"repeat", 2}}},
          {"temperatures_K", {300}},
          {"validation_temperatures_K", nlohmann::json::array()}};
}
std::string error_of(const nlohmann::json& j, const std::string& base = ".") {
  try {
    md::md_config_from_json(j, "cfg.json", base);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(MdHostileInput, ElementWithNewlineIsRefusedAndRunsNoShellCommand) {
  const auto dir = temp_dir("mdinject");
  auto j = tiny();
  j["elements"] = {"Cu\nshell touch " + (dir / "PWNED").string() + "\nx"};
  std::ofstream(dir / "inj.json") << j.dump();
  const auto r = run("cd " + dir.string() + " && " + md_cli("--config inj.json --out i.h5"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("inj.json: /elements/0: expected a chemical symbol"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Cu\\nshell"), std::string::npos) << "the newline is shown escaped: " << r.output;
  EXPECT_FALSE(fs::exists(dir / "PWNED"));
}

TEST(MdHostileInput, OnlyPeriodicTableSymbolsAndListedPairStyles) {
  EXPECT_TRUE(md::is_element_symbol("Cu"));
  EXPECT_TRUE(md::is_element_symbol("Og"));
  for (const char* bad : {"cu", "Xx", "", "Cu Cu", "Cu;", "$x"}) EXPECT_FALSE(md::is_element_symbol(bad)) << bad;
  auto j = tiny();
  j["elements"] = {"Zz"};
  EXPECT_NE(error_of(j).find("/elements/0"), std::string::npos);
  j = tiny();
  j["potential"]["pair_style"] = "eam/alloy\nshell id";
  EXPECT_NE(error_of(j).find("/potential/pair_style"), std::string::npos);
}

TEST(MdHostileInput, PathsAreQuotedAndControlCharactersRefused) {
  EXPECT_EQ(md::lammps_quoted_path("/a b/$x#y.eam"), "\"/a b/$x#y.eam\"");
  EXPECT_THROW(md::lammps_quoted_path("/a\nshell id"), InputError);
  EXPECT_THROW(md::lammps_quoted_path("/a\"b"), InputError);
  EXPECT_THROW(md::check_single_command("pair_coeff * * x Cu\nshell id"), std::invalid_argument);
  auto j = tiny();
  j["potential"]["file"] = "Cu_mishin1.eam.alloy\nshell touch X";
  EXPECT_NE(error_of(j).find("/potential/file"), std::string::npos);
  // the command LAMMPS receives carries the path as one quoted word
  const auto c = md::md_config_from_json(tiny(), "cfg.json", ".");
  EXPECT_NE(md::lammps_setup_commands(c, 3.6e-10).find("pair_coeff * * \"/usr/share/lammps/potentials/Cu_mishin1.eam.alloy\" Cu"),
            std::string::npos);
}

TEST(MdHostileInput, PotentialWithoutTheElementsOrEmptyIsRefusedBeforeLammps) {
  const auto dir = temp_dir("mdpot");
  std::ofstream(dir / "empty.eam.alloy");
  std::ofstream(dir / "garbage.eam.alloy") << "garbage\n";
  auto j = tiny();
  j["potential"]["file"] = "empty.eam.alloy";
  EXPECT_NE(error_of(j, dir.string()).find("empty.eam.alloy:1: expected a setfl"), std::string::npos) << error_of(j, dir.string());
  j["potential"]["file"] = "garbage.eam.alloy";
  EXPECT_NE(error_of(j, dir.string()).find("garbage.eam.alloy:2:"), std::string::npos);
  j = tiny();
  j["elements"] = {"Al"};
  EXPECT_NE(error_of(j).find("Cu_mishin1.eam.alloy:4: element Al (from /elements) is not in this potential"),
            std::string::npos) << error_of(j);
}

TEST(MdHostileInput, LammpsFailureNamesRunCommandAndLammpsMessage) {
  const auto dir = temp_dir("mdlmpfail");
  // a valid header over truncated tables: only LAMMPS's reader finds this
  std::ofstream(dir / "trunc.eam.alloy") << "c\nc\nc\n1 Cu\n10 0.1 10 0.1 5.0\n29 63.5 3.6 fcc\n1 2 3\n";
  auto j = tiny();
  j["potential"]["file"] = "trunc.eam.alloy";
  std::ofstream(dir / "t.json") << j.dump();
  const auto r = run("cd " + dir.string() + " && " + md_cli("--config t.json --out t.h5"));
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("md-isotherms: error: LAMMPS failed in run reference, command 'pair_coeff * * \""),
            std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Incorrect format in eam/alloy potential file"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("reference.log"), std::string::npos) << r.output;
}

TEST(MdHostileInput, NumberBeyondADoubleAndDuplicateKeysNameTheFile) {
  const auto dir = temp_dir("mdjson");
  std::ofstream(dir / "big.json") << R"({"temperatures_K": [1e999]})";
  auto r = run(md_cli("--config " + (dir / "big.json").string() + " --out " + (dir / "b.h5").string()));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("big.json: invalid JSON"), std::string::npos) << r.output;
  std::ofstream(dir / "dup.json") << R"({"lattice": {"repeat": 2, "repeat": 3}})";
  r = run(md_cli("--config " + (dir / "dup.json").string() + " --out " + (dir / "b.h5").string()));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("dup.json: /lattice/repeat: key given twice"), std::string::npos) << r.output;
}

TEST(MdHostileInput, PlantedReferenceLogSymlinkIsNotWrittenThrough) {
  // LAMMPS fopen()s its log itself: a symlink planted at OUT.parts/reference.log must be refused
  // before LAMMPS starts, and its target kept.
  const auto dir = temp_dir("mdlogsymlink");
  std::ofstream(dir / "trunc.eam.alloy") << "c\nc\nc\n1 Cu\n10 0.1 10 0.1 5.0\n29 63.5 3.6 fcc\n1 2 3\n";
  auto j = tiny();
  j["potential"]["file"] = "trunc.eam.alloy";
  std::ofstream(dir / "t.json") << j.dump();
  std::ofstream(dir / "victim") << "precious\n";
  fs::create_directories(dir / "t.h5.parts");
  fs::create_symlink(dir / "victim", dir / "t.h5.parts" / "reference.log");
  const auto r = run("cd " + dir.string() + " && " + md_cli("--config t.json --out t.h5"));
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("reference.log"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("Incorrect format in eam/alloy potential file"), std::string::npos)
      << "LAMMPS must not have started: " << r.output;
  std::ifstream in(dir / "victim");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "precious\n");
}
