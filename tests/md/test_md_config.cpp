#include <gtest/gtest.h>

#include "annsph/common/error.hpp"
#include "md_config.hpp"

using namespace annsph;
using nlohmann::json;

namespace {
json base() { return {{"potential", {{"pair_style", "eam/alloy"}, {"file", "Cu_mishin1.eam.alloy"}}}}; }
std::string error_of(const json& j) {
  try {
    md::md_config_from_json(j, "cfg.json", ".");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(MdConfig, DefaultsAndPotentialLookup) {
  const auto c = md::md_config_from_json(base(), "cfg.json", ".");
  EXPECT_EQ(c.temperatures_K.size(), 9u);
  EXPECT_EQ(c.validation_temperatures_K, (std::vector<double>{350, 550}));
  EXPECT_EQ(c.potential_file, "/usr/share/lammps/potentials/Cu_mishin1.eam.alloy");
  EXPECT_NEAR(md::mean_atom_mass_kg(c), 63.546 * 1.66053906660e-27, 1e-40);
}

TEST(MdConfig, ErrorsNameTheJsonPath) {
  auto j = base();
  j["temperture_K"] = 300;
  EXPECT_NE(error_of(j).find("cfg.json: /temperture_K: unknown key"), std::string::npos) << error_of(j);
  j = base();
  j["temperatures_K"] = {300, -5};
  EXPECT_NE(error_of(j).find("/temperatures_K/1: expected a temperature"), std::string::npos) << error_of(j);
  j = base();
  j["potential"]["file"] = "no_such.eam.alloy";
  EXPECT_NE(error_of(j).find("/potential/file: expected an existing potential file"), std::string::npos) << error_of(j);
  j = base();
  j["potential"]["pair_style"] = "lj/cut";
  EXPECT_NE(error_of(j).find("/potential/pair_style"), std::string::npos);
  j = base();
  j["block_steps"] = 100;
  j["sample_every_steps"] = 7;
  EXPECT_NE(error_of(j).find("divisor"), std::string::npos);
  j = base();
  j["smoothing_points"] = 3;
  EXPECT_NE(error_of(j).find("/smoothing_points: expected 0 (the block values) or at least 5"), std::string::npos)
      << error_of(j);
  j = base();
  j["smoothing_points"] = -1;
  EXPECT_NE(error_of(j).find("/smoothing_points"), std::string::npos) << error_of(j);
  j = base();
  j["elements"] = {"Cu", "Al"};
  j["masses_amu"] = {63.546, 26.98};
  j["alloy"] = {{"fractions", {{"Zn", 0.1}}}};
  EXPECT_NE(error_of(j).find("/alloy/fractions/Zn"), std::string::npos) << error_of(j);
}

TEST(MdConfig, ShippedPresetsAreValid) {
  for (const char* name : {"quick", "default", "paper", "alcu_example"}) {
    const auto c = md::load_md_config(std::string(MD_PRESETS_DIR) + "/" + name + ".json");
    EXPECT_FALSE(c.temperatures_K.empty()) << name;
  }
  const auto d = md::load_md_config(std::string(MD_PRESETS_DIR) + "/default.json");
  EXPECT_GE(d.repeat * d.repeat * d.repeat * 4, 2000);  // at least 2000 atoms
  const auto a = md::load_md_config(std::string(MD_PRESETS_DIR) + "/alcu_example.json");
  EXPECT_EQ(a.pair_style, "adp");
  EXPECT_NEAR(md::mean_atom_mass_kg(a), (0.95 * 63.546 + 0.05 * 26.9815) * 1.66053906660e-27, 1e-32);
}
