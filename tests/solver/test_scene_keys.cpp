// Every scene key the README documents must change the run, or be refused with an error naming
// it: a key that is read but never reaches a model (as /material/poisson once did not reach the
// dislocation model) fails here. Each case runs a tiny rod for a few steps from the same base scene
// and compares everything the shot writes (summary without timings, time series, snapshots, the
// checkpoint's step), bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <fstream>
#include <map>
#include <sstream>

#include "annsph/common/error.hpp"
#include "annsph/common/hdf5_io.hpp"
#include "scene/scene.hpp"
#include "shot/shot_runner.hpp"
#include "test_nets.hpp"

using namespace annsph;
using nlohmann::json;

namespace {
namespace fs = std::filesystem;

json base_scene() {
  return {{"rod", {{"length_m", 0.003}, {"diameter_m", 0.002}}},
          {"particles", {{"lattice", "bcc"}, {"spacing_m", 5e-4}}},
          {"impact_velocity_m_s", 300},
          {"initial_temperature_K", 300},
          {"material", {{"model", "dislocation"}}},
          {"eos", {{"type", "linear"}, {"rho0_kg_m3", 8930}, {"K0_Pa", 140e9}, {"cv_J_kgK", 385}}},
          {"time", {{"integrator", "leapfrog"}, {"cfl", 0.3}, {"end_time_s", 1e-6}, {"max_steps", 24}}},
          {"output", {{"timeseries_every_steps", 4}, {"snapshot_every_s", 2e-7}, {"checkpoint_every_s", 0},
                      {"progress_every_s", 1e6}}}};
}

std::string text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// what the shot wrote, timings and the scene echo left out
std::string outputs(const json& scene, const std::string& name) {
  const fs::path dir = test::temp_dir("keys_" + name);
  fs::remove_all(dir);
  run::Simulation sim(scene::scene_from_json(scene, "scene.json", "."));
  shot::run_shot(sim, dir.string(), false, true);
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), dir).string();
    if (e.path().extension() == ".json") {
      json j = json::parse(text(e.path()));
      for (const char* k : {"wall_time_s", "time_per_phase_s", "ns_per_particle_step", "provenance",
                            "rank0_time_in_mpi_s", "threads", "scene", "eos_evaluation"})
        j.erase(k);
      files[rel] = j.dump();
    } else if (e.path().extension() == ".h5") {
      const auto f = h5::File::open_read(e.path().string());
      files[rel] = std::to_string(f.attr_double("/", "step"));
    } else {
      files[rel] = text(e.path());
    }
  }
  fs::remove_all(dir);
  std::string all;
  for (const auto& [k, v] : files) all += k + "\n" + v + "\n";
  return all;
}

struct Case {
  std::string pointer;  // JSON pointer of the key
  json value;           // a value other than the default (or a refused one)
  json context = json::object();  // changes to the base scene both runs share (pointer -> value)
};

json with(json j, const std::string& pointer, const json& v) {
  j[json::json_pointer(pointer)] = v;
  return j;
}

const json kJ2 = {{"model", "j2"}};
const json kAnnEos = {{"type", "ann"}, {"file", ANNSPH_SOURCE_DIR "/pipelines/eos/Cu.EOS.ANNp"}, {"policy", "clamp"}};
const json kElastic = {{"model", "elastic"}};

std::vector<Case> documented_keys() {
  std::vector<Case> c = {
      {"/rod/length_m", 0.0035},
      {"/rod/diameter_m", 0.0025},
      {"/particles/spacing_m", 4.5e-4},
      {"/particles/lattice", "fcc"},
      {"/impact_velocity_m_s", 250},
      {"/initial_temperature_K", 400},
      {"/material/model", "j2"},
      {"/material/model", "elastic"},
      {"/material/poisson", 0.3},
      {"/material/poisson", 0.3, {{"/material", kElastic}}},
      {"/material/poisson", 0.3, {{"/material", kJ2}}},
      {"/material/j2/youngs_modulus_Pa", 100e9, {{"/material", kJ2}}},
      {"/material/j2/poisson", 0.3, {{"/material", kJ2}}},
      {"/material/j2/yield_Pa", 0.2e9, {{"/material", kJ2}}},
      {"/material/j2/hardening_Pa", 0.3e9, {{"/material", kJ2}}},
      {"/material/j2/heating_fraction", 0.5, {{"/material", kJ2}}},
      {"/material/j2/yield_Pa", 0.2e9},  // a block of a model not chosen: refused
      {"/material/dislocation/A_I", 5.0, {{"/material", kElastic}}},
      {"/eos/type", "ann"},
      {"/eos/policy", "clamp"},  // not a key of the linear EOS: refused
      {"/eos/table_nodes", 0, {{"/eos", kAnnEos}}},   // the net itself instead of its table
      {"/eos/table_nodes", 17, {{"/eos", kAnnEos}}},  // a coarser table
      {"/eos/table_nodes", 1, {{"/eos", kAnnEos}}},   // refused
      {"/eos/table_nodes", 1026, {{"/eos", kAnnEos}}},  // refused
      {"/eos/table_nodes", 17},  // not a key of the linear EOS: refused
      {"/eos/rho0_kg_m3", 8900},
      {"/eos/K0_Pa", 130e9},
      {"/eos/cv_J_kgK", 400},
      {"/time/integrator", "euler"},
      {"/time/integrator", "symplectic"},
      {"/time/cfl", 0.2},
      {"/time/end_time_s", 2e-7},
      {"/time/stop_kinetic_fraction", 0.999},
      {"/time/final_state", "unloaded", {{"/time/stop_kinetic_fraction", 0.999}}},  // no longer stops at "rest"
      {"/time/final_state", "relaxed"},  // refused
      {"/time/max_energy_error", 0.0},
      {"/time/max_steps", 20},
      {"/orientation_seed", 2},
      {"/neighbour_skin_fraction", 0.3},
      {"/velocity_gradient", "corrected"},
      {"/velocity_gradient", "consistent"},
      {"/kernel_normalisation", "none"},
      {"/artificial_viscosity/alpha", 0.5},
      {"/artificial_viscosity/beta", 1.0},
      {"/artificial_viscosity/alpha", -0.5},  // refused
      {"/artificial_viscosity/gamma", 1.0},   // refused
      {"/artificial_viscosity/bulk_linear", 0.06},
      {"/artificial_viscosity/bulk_quadratic", 1.5},
      {"/artificial_viscosity/bulk_linear", -0.06},  // refused
      {"/artificial_viscosity/bulk_linear", 2.0},    // refused: beyond what the time step allows for
      {"/artificial_viscosity/velocities", "reconstructed"},
      {"/artificial_viscosity/velocities", "midpoint"},  // refused
      {"/anvil/standoff_h", 0.1},
      {"/anvil/standoff_h", 0.3},  // refused: the rod would start below the plane
      {"/anvil/friction", "stick"},
      {"/anvil/friction", "coulomb"},  // refused
      {"/anvil/separation", "none", {{"/time/max_steps", 200}, {"/time/end_time_s", 2e-5}}},  // the face is held
      {"/anvil/separation", "none", {{"/time/integrator", "symplectic"}}},  // refused: leapfrog only
      {"/anvil/separation", "none", {{"/time/final_state", "unloaded"}, {"/time/stop_kinetic_fraction", 0.999}}},  // refused
      {"/anvil/separation", "glued"},  // refused
      {"/anvil/boundary", "mirror", {{"/anvil/separation", "none"}, {"/time/max_steps", 200}, {"/time/end_time_s", 2e-5}}},
      {"/anvil/boundary", "mirror"},  // refused: the mirror holds the face, so the face must be held
      {"/anvil/boundary", "mirror", {{"/anvil/separation", "none"}, {"/anvil/friction", "stick"}}},  // refused
      {"/anvil/boundary", "mirror", {{"/anvil/separation", "none"}, {"/anvil/standoff_h", 0.1}}},  // refused
      {"/anvil/boundary", "rigid"},   // refused
      {"/formulation", "total_lagrangian"},
      {"/formulation", "total_lagrangian", {{"/time/integrator", "symplectic"}}},  // refused: leapfrog only
      {"/formulation", "total_lagrangian", {{"/velocity_gradient", "corrected"}}},  // refused
      {"/formulation", "eulerian"},  // refused
      {"/hourglass_control", 0.3, {{"/formulation", "total_lagrangian"}}},
      {"/hourglass_control", 0.3},  // refused: only with the total-Lagrangian sums
      {"/hourglass_form", "viscous_when_plastic", {{"/formulation", "total_lagrangian"}, {"/hourglass_control", 0.3}}},
      {"/hourglass_form", "viscous_when_plastic"},  // refused: only with the total-Lagrangian sums
      {"/hourglass_form", "viscous", {{"/formulation", "total_lagrangian"}}},  // refused
      {"/output/timeseries_every_steps", 5},
      {"/output/snapshot_every_s", 3e-7},
      {"/output/snapshot_fields", json::array({"density", "pressure"})},
      {"/output/snapshot_formats", json::array({"xyz"})},
      {"/output/snapshot_formats", json::array({"hdf5"})},
      {"/output/snapshot_formats", json::array({"vtk"})},  // refused
      {"/output/checkpoint_every_s", 1e-9, {{"/time/max_energy_error", 0.0}}},  // seen when a run stops
  };
  const std::vector<std::pair<std::string, json>> dislocation = {
      {"B0_Pa_s", 0.9e-5},      {"B1_Pa_s_per_K", 5e-8},  {"Ys0_Pa", 60e6},          {"A_I", 5.0},
      {"V_I_m_s", 4.0},         {"k_D_per_J", 1.5e17},    {"k_A", 10.0},             {"eta", 0.2},
      {"rho_free_m2", 1e12},    {"rhoD0_m2", 1e12},       {"rhoI0_m2", 1e14},        {"rhoI0_per_system", false},
      {"multiplication_force", "full"}, {"atom_mass_kg", 1e-25}, {"substep_fraction", 0.2}, {"max_substeps", 1}};
  for (const auto& [k, v] : dislocation) c.push_back({"/material/dislocation/" + k, v});
  const json hot = {{"/material/dislocation/softening_melt_K", 1356.0}};  // on: the rod starts 6 K above T_ref
  c.push_back({"/material/dislocation/softening_melt_K", 1356.0});
  c.push_back({"/material/dislocation/softening_melt_K", 200.0});  // refused: below T_ref (294 K)
  c.push_back({"/material/dislocation/softening_reference_K", 250.0, hot});
  c.push_back({"/material/dislocation/softening_exponent", 0.5, hot});
  return c;
}
}  // namespace

TEST(SceneKeys, EveryDocumentedKeyChangesTheRunOrIsRefused) {
  std::map<std::string, std::string> base_outputs;  // per context
  int k = 0;
  for (const Case& c : documented_keys()) {
    SCOPED_TRACE(c.pointer + " = " + c.value.dump() + " with " + c.context.dump());
    json base = base_scene();
    for (const auto& [p, v] : c.context.items()) base = with(base, p, v);
    const std::string ctx = c.context.dump();
    if (!base_outputs.count(ctx)) base_outputs[ctx] = outputs(base, "base" + std::to_string(k));
    const json changed = with(base, c.pointer, c.value);
    std::string out;
    try {
      out = outputs(changed, "case" + std::to_string(k++));
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.pointer.substr(0, c.pointer.find('/', 1))), std::string::npos) << e.what();
      continue;  // refused, naming where
    }
    EXPECT_NE(out, base_outputs[ctx]) << "the key changed nothing";
  }
}

TEST(SceneKeys, OnePoissonRatioReachesEveryModel) {
  json j = base_scene();
  const auto dislocation = [&](const json& s) { return scene::scene_from_json(s, "s.json", ".").material; };
  EXPECT_EQ(dislocation(j).dislocation.poisson, 0.34);  // the default: Table 1
  j["material"]["poisson"] = 0.3;
  EXPECT_EQ(dislocation(j).dislocation.poisson, 0.3);
  j["material"]["model"] = "elastic";
  EXPECT_EQ(dislocation(j).elastic.poisson, 0.3);
  j["material"]["model"] = "j2";
  EXPECT_EQ(dislocation(j).j2.poisson, 0.3);
  j["material"]["j2"] = {{"poisson", 0.32}};
  EXPECT_THROW(dislocation(j), InputError);  // given twice
  j["material"].erase("poisson");
  EXPECT_EQ(dislocation(j).j2.poisson, 0.32);
}

// The viscosity coefficients refuse what is not a finite, non-negative number, naming the key; the defaults
// written out give the same run as the key left out.
TEST(SceneKeys, ArtificialViscosityIsValidatedAndItsDefaultsAreTheArticles) {
  for (const double bad : {-1.0, std::nan(""), std::numeric_limits<double>::infinity()})
    for (const char* key : {"alpha", "beta", "bulk_linear", "bulk_quadratic"}) {
      json j = base_scene();
      j["artificial_viscosity"][key] = bad;
      try {
        scene::scene_from_json(j, "s.json", ".");
        ADD_FAILURE() << key << " = " << bad << " accepted";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(std::string("/artificial_viscosity/") + key), std::string::npos) << e.what();
      }
    }
  const scene::Scene d = scene::scene_from_json(base_scene(), "s.json", ".");
  EXPECT_EQ(d.av_alpha, 1.0);
  EXPECT_EQ(d.av_beta, 2.0);
  EXPECT_FALSE(d.bulk_viscosity.on());
  EXPECT_EQ(d.anvil_standoff, 0.25);
  EXPECT_FALSE(d.anvil_stick);
  EXPECT_FALSE(d.anvil_hold);
  EXPECT_FALSE(d.anvil_mirror);
  json explicit_defaults = base_scene();
  explicit_defaults["artificial_viscosity"] = {{"alpha", 1}, {"beta", 2}, {"bulk_linear", 0}, {"bulk_quadratic", 0}};
  explicit_defaults["anvil"] = {{"standoff_h", 0.25}, {"friction", "none"}, {"separation", "free"}, {"boundary", "kinematic"}};
  EXPECT_EQ(outputs(explicit_defaults, "av_defaults"), outputs(base_scene(), "av_base"));
}

// The mirror anvil holds the face (model.md §6.7): without the hold, with sticking, or with the centres not a quarter
// spacing above its plane it is refused, naming /anvil/boundary; with the hold it is accepted.
TEST(SceneKeys, TheMirrorAnvilIsRefusedWhereItCannotHoldTheFace) {
  const auto error_of = [](const json& anvil) -> std::string {
    json j = base_scene();
    j["time"]["integrator"] = "leapfrog";
    j["anvil"] = anvil;
    try {
      const scene::Scene s = scene::scene_from_json(j, "s.json", ".");
      EXPECT_TRUE(s.anvil_mirror && s.anvil_hold);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error_of({{"boundary", "mirror"}, {"separation", "none"}}), "");
  for (const json& bad : {json{{"boundary", "mirror"}}, json{{"boundary", "mirror"}, {"separation", "free"}},
                          json{{"boundary", "mirror"}, {"separation", "none"}, {"friction", "stick"}},
                          json{{"boundary", "mirror"}, {"separation", "none"}, {"standoff_h", 0.2}}}) {
    const std::string e = error_of(bad);
    EXPECT_NE(e.find("/anvil/boundary"), std::string::npos) << bad.dump() << ": " << e;
  }
}
