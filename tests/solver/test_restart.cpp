// sph-taylor --restart: a checkpoint continues only the scene and the EOS file it was written from
// (scene/scene_identity.hpp), a run split by restarts writes the unsplit run's summary.json, and a
// corrupt checkpoint is an error naming the file and the dataset, never a crash.
#include <gtest/gtest.h>

#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <nlohmann/json.hpp>

#include "annsph/common/hdf5_io.hpp"
#include "run_command.hpp"
#include "scene/scene_identity.hpp"
#include "test_nets.hpp"

using namespace annsph;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {
// plastic (so that the sub-step count and the strain rate are not trivially zero), leapfrog
json shot_scene(double end_time_s) {
  return {{"rod", {{"length_m", 0.010}, {"diameter_m", 0.006}}},
          {"particles", {{"spacing_m", 1e-3}}},
          {"impact_velocity_m_s", 150},
          {"material", {{"model", "dislocation"}}},
          {"eos", {{"type", "linear"}, {"rho0_kg_m3", 8930}, {"K0_Pa", 140e9}, {"cv_J_kgK", 385}}},
          {"time", {{"integrator", "leapfrog"}, {"cfl", 0.3}, {"end_time_s", end_time_s}}},
          {"output", {{"progress_every_s", 1e6}, {"checkpoint_every_s", 0}, {"timeseries_every_steps", 10}}}};
}
fs::path write_scene(const fs::path& dir, const std::string& name, const json& j) {
  std::ofstream(dir / name) << j.dump(2);
  return dir / name;
}
test::CommandResult run_sph(const fs::path& scene, const fs::path& out, const std::string& extra = "") {
  return test::run(std::string(SPH_TAYLOR_EXE) + " --scene " + scene.string() + " --out " + out.string() + extra);
}
std::string text(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
json summary(const fs::path& out) {
  std::ifstream in(out / "summary.json");
  return json::parse(in);
}
// Everything in summary.json but what measures the machine or names the scene file's end time
void expect_same_summary(const json& unsplit, const json& split) {
  const std::set<std::string> machine{"wall_time_s", "time_per_phase_s", "ns_per_particle_step",
                                      "rank0_time_in_mpi_s", "provenance", "scene"};
  ASSERT_FALSE(unsplit.empty());
  for (auto it = unsplit.begin(); it != unsplit.end(); ++it) {
    if (machine.count(it.key())) continue;
    ASSERT_TRUE(split.contains(it.key())) << it.key();
    EXPECT_EQ(it.value(), split[it.key()]) << it.key() << ": unsplit " << it.value() << ", split " << split[it.key()];
  }
  EXPECT_EQ(unsplit.size(), split.size());
  EXPECT_EQ(scene::canonical_scene(unsplit["scene"]), scene::canonical_scene(split["scene"]));
}

// Overwrites one value of a checkpoint dataset in place
void poke(const fs::path& file, const std::string& dset, std::size_t index, double value) {
  std::vector<double> v;
  {
    const auto f = h5::File::open_read(file.string());
    v = f.read(dset);
  }
  ASSERT_LT(index, v.size());
  v[index] = value;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t d = H5Dopen2(f, dset.c_str(), H5P_DEFAULT);
  ASSERT_GE(d, 0);
  EXPECT_GE(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0);
  H5Dclose(d);
  H5Fclose(f);
}
}  // namespace

TEST(SceneIdentity, CanonicalFormIgnoresKeyOrderNumberSpellingAndRestartMutableKeys) {
  json a = shot_scene(6e-6), b = json::parse(shot_scene(3e-6).dump());
  a["impact_velocity_m_s"] = 150.0;  // 150 and 150.0 are the same scene
  b["output"]["snapshot_every_s"] = 1e-6;
  b["time"]["max_steps"] = 10;
  b["description"] = "second half";
  EXPECT_EQ(scene::canonical_scene(a).dump(), scene::canonical_scene(b).dump());
  EXPECT_FALSE(scene::first_difference(scene::canonical_scene(a), scene::canonical_scene(b)));
  b["time"]["cfl"] = 0.2;
  b["material"]["poisson"] = 0.3;
  const auto d = scene::first_difference(scene::canonical_scene(a), scene::canonical_scene(b));
  ASSERT_TRUE(d);
  EXPECT_EQ(*d, "/material/poisson: not in the checkpoint's scene, 0.3 in the scene");  // sorted: material < time
}

TEST(SphTaylorRestart, ASplitRunWritesTheUnsplitSummaryFieldByField) {
  const auto dir = test::temp_dir("restart_split");
  const auto full = write_scene(dir, "full.json", shot_scene(6e-6));
  auto half_json = shot_scene(3e-6);
  half_json["output"]["snapshot_every_s"] = 1e-6;  // output cadence may differ between the parts
  const auto half = write_scene(dir, "half.json", half_json);
  const auto one = run_sph(full, dir / "one");
  ASSERT_EQ(one.code, 0) << one.output;
  // in three parts: to 3 us, to 4.5 us, to the end
  auto r = run_sph(half, dir / "split");
  ASSERT_EQ(r.code, 0) << r.output;
  r = run_sph(write_scene(dir, "more.json", shot_scene(4.5e-6)), dir / "split", " --restart");
  ASSERT_EQ(r.code, 0) << r.output;
  r = run_sph(full, dir / "split", " --restart");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("resumed at"), std::string::npos) << r.output;
  const json s1 = summary(dir / "one"), s2 = summary(dir / "split");
  EXPECT_GT(s1["plasticity_substeps"].get<double>(), 0);
  EXPECT_GT(s1["peak_radial_strain_rate_face_per_s"].get<double>(), 0);
  expect_same_summary(s1, s2);
  // the time series has the same rows, and so has the final snapshot
  const std::string series = text(dir / "one/timeseries.csv");
  EXPECT_EQ(series, text(dir / "split/timeseries.csv"));
  EXPECT_EQ(text(dir / "one/snapshots/final.xyz"), text(dir / "split/snapshots/final.xyz"));
  // restarting a finished run changes nothing in its summary or time series
  r = run_sph(full, dir / "one", " --restart");
  ASSERT_EQ(r.code, 0) << r.output;
  expect_same_summary(s1, summary(dir / "one"));
  EXPECT_EQ(series, text(dir / "one/timeseries.csv"));
}

// final_state "unloaded" (model.md §9): a restart inside the free rod's averaging window continues
// the window, so the split run ends where the unsplit one does, with the same mean length.
TEST(SphTaylorRestart, ARestartInsideTheUnloadedWindowGivesTheUnsplitLength) {
  const auto dir = test::temp_dir("restart_unloaded");
  auto scene_to = [&](double end) {
    json j = shot_scene(end);
    j["material"] = {{"model", "elastic"}};
    j["impact_velocity_m_s"] = 40;
    j["time"]["final_state"] = "unloaded";
    return j;
  };
  const auto full = write_scene(dir, "full.json", scene_to(60e-6));
  const auto one = run_sph(full, dir / "one");
  ASSERT_EQ(one.code, 0) << one.output;
  const json s1 = summary(dir / "one");
  ASSERT_EQ(s1["final_length_state"], "unloaded") << one.output;
  const double t_end = s1["stop_time_s"].get<double>(), t_free = s1["free_rod_window_s"][0].get<double>();
  ASSERT_GT(t_free, 0);
  ASSERT_LT(t_free, 0.85 * t_end);
  // the window is the run's last third or more (it left the anvil after one wave transit): stop inside it
  auto r = run_sph(write_scene(dir, "part.json", scene_to(0.85 * t_end)), dir / "split");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(summary(dir / "split")["final_length_state"], "at the stop");
  EXPECT_NE(r.output.find("warning: end time reached before one free period"), std::string::npos) << r.output;
  {  // a window that ends before it opened is refused, not divided by
    fs::copy(dir / "split/checkpoint.h5", dir / "kept.h5");
    auto f = h5::File::open_rw((dir / "split/checkpoint.h5").string());
    f.set_attr("/", "free_until_s", f.attr_double("/", "free_since_s") - 1e-6);
  }
  r = run_sph(full, dir / "split", " --restart");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("checkpoint.h5: attributes /free_since_s, /free_until_s"), std::string::npos) << r.output;
  fs::rename(dir / "kept.h5", dir / "split/checkpoint.h5");
  r = run_sph(full, dir / "split", " --restart");
  ASSERT_EQ(r.code, 0) << r.output;
  expect_same_summary(s1, summary(dir / "split"));
}

TEST(SphTaylorRestart, AnotherSceneIsRefusedNamingTheFirstDifferingKeyUnlessForced) {
  const auto dir = test::temp_dir("restart_other");
  const auto half = write_scene(dir, "half.json", shot_scene(2e-6));
  ASSERT_EQ(run_sph(half, dir / "out").code, 0);
  auto fast_json = shot_scene(4e-6);
  fast_json["impact_velocity_m_s"] = 200;
  const auto fast = write_scene(dir, "fast.json", fast_json);
  const auto r = run_sph(fast, dir / "out", " --restart");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("checkpoint.h5: written for another scene: /impact_velocity_m_s: 150.0 in the checkpoint's "
                          "scene, 200.0 in the scene"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("--restart-force"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "out/summary.json"));  // a refused restart keeps the run's outputs
  // another material block, nested
  auto j2 = shot_scene(4e-6);
  j2["material"]["poisson"] = 0.3;
  const auto r2 = run_sph(write_scene(dir, "poisson.json", j2), dir / "out", " --restart");
  EXPECT_EQ(r2.code, 2) << r2.output;
  EXPECT_NE(r2.output.find("/material/poisson"), std::string::npos) << r2.output;
  // forced: a warning naming the key, then it runs
  const auto f = run_sph(fast, dir / "out", " --restart --restart-force");
  EXPECT_EQ(f.code, 0) << f.output;
  EXPECT_NE(f.output.find("warning: --restart-force"), std::string::npos) << f.output;
  EXPECT_NE(f.output.find("/impact_velocity_m_s"), std::string::npos) << f.output;
  // --restart-force alone is a usage error
  EXPECT_NE(run_sph(fast, dir / "out", " --restart-force").code, 0);
}

TEST(SphTaylorRestart, AnotherEosFileIsRefusedTheSameFileElsewhereIsNot) {
  const auto dir = test::temp_dir("restart_eos");
  const fs::path shipped = fs::path(ANNSPH_SOURCE_DIR) / "pipelines/eos/Cu.EOS.ANNp";
  fs::copy_file(shipped, dir / "a.ANNp", fs::copy_options::overwrite_existing);
  fs::create_directories(dir / "moved");
  fs::copy_file(shipped, dir / "moved/a.ANNp", fs::copy_options::overwrite_existing);
  {  // the same net with one more trailing newline: another file's content
    std::ifstream in(shipped);
    std::ofstream(dir / "b.ANNp") << in.rdbuf() << "\n";
  }
  auto j = shot_scene(1e-6);
  j["eos"] = {{"type", "ann"}, {"file", "a.ANNp"}, {"policy", "clamp"}};
  const auto half = write_scene(dir, "half.json", j);
  const auto a = run_sph(half, dir / "out");
  ASSERT_EQ(a.code, 0) << a.output;
  j["time"]["end_time_s"] = 2e-6;
  const auto full = write_scene(dir, "full.json", j);
  const auto other = run_sph(full, dir / "out", " --restart --eos " + (dir / "b.ANNp").string());
  EXPECT_EQ(other.code, 2) << other.output;
  EXPECT_NE(other.output.find("the EOS file differs"), std::string::npos) << other.output;
  EXPECT_NE(other.output.find("b.ANNp"), std::string::npos) << other.output;
  const auto moved = run_sph(full, dir / "out", " --restart --eos " + (dir / "moved/a.ANNp").string());
  EXPECT_EQ(moved.code, 0) << moved.output;
}

TEST(SphTaylorRestart, ACorruptCheckpointIsAnErrorNamingTheFileAndDataset) {
  const auto dir = test::temp_dir("restart_corrupt");
  const auto scene = write_scene(dir, "s.json", shot_scene(1e-6));
  ASSERT_EQ(run_sph(scene, dir / "good").code, 0);
  const auto cp = [&](const std::string& name) {
    fs::create_directories(dir / name);
    fs::copy_file(dir / "good/checkpoint.h5", dir / name / "checkpoint.h5", fs::copy_options::overwrite_existing);
    return dir / name / "checkpoint.h5";
  };
  const auto later = write_scene(dir, "later.json", shot_scene(2e-6));
  poke(cp("nan_x"), "/x_z", 5, std::nan(""));
  auto r = run_sph(later, dir / "nan_x", " --restart");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("nan_x/checkpoint.h5: /x_z[5] = nan: expected a finite number"), std::string::npos)
      << r.output;
  poke(cp("inf_build"), "/neighbours/x_build_y", 0, INFINITY);
  r = run_sph(later, dir / "inf_build", " --restart");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("/neighbours/x_build_y[0]"), std::string::npos) << r.output;
  {  // a dataset of the wrong length
    const auto f = cp("short");
    std::vector<double> v;
    { v = h5::File::open_read(f.string()).read("/rho"); }
    v.pop_back();
    const hid_t h = H5Fopen(f.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    H5Ldelete(h, "/rho", H5P_DEFAULT);
    H5Fclose(h);
    h5::File::open_rw(f.string()).write("/rho", v, "kg/m^3");
  }
  r = run_sph(later, dir / "short", " --restart");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("short/checkpoint.h5: /rho: "), std::string::npos) << r.output;
  {  // a NaN clock
    auto f = h5::File::open_rw(cp("nan_time").string());
    f.set_attr("/", "time_s", std::nan(""));
  }
  r = run_sph(later, dir / "nan_time", " --restart");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("nan_time/checkpoint.h5: attribute /time_s"), std::string::npos) << r.output;
  {  // not a checkpoint at all
    fs::create_directories(dir / "garbage");
    std::ofstream(dir / "garbage/checkpoint.h5") << "not HDF5\n";
  }
  r = run_sph(later, dir / "garbage", " --restart");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("garbage/checkpoint.h5"), std::string::npos) << r.output;
}

// libhdf5 1.10.8 decodes a file's metadata before any check of ours and trusts the sizes it finds
// (tests/fuzz/findings/README.md). A checkpoint's metadata carry checksums, so damage is refused by
// HDF5's own verification; a file without them (superblock version 0 or 1) is refused unread.
TEST(SphTaylorRestart, ACheckpointsMetadataCarryChecksumsAndOneWithoutIsRefusedUnread) {
  const auto dir = test::temp_dir("restart_checksums");
  ASSERT_EQ(run_sph(write_scene(dir, "s.json", shot_scene(1e-6)), dir / "good").code, 0);
  const auto later = write_scene(dir, "later.json", shot_scene(2e-6));
  const std::string good = text(dir / "good/checkpoint.h5");
  ASSERT_GT(good.size(), 9u);
  EXPECT_GE(static_cast<unsigned char>(good[8]), 2) << "superblock version";
  ASSERT_NE(good.find("OHDR"), std::string::npos) << "version-2 object headers";

  {  // one damaged byte in the root group's header: HDF5's checksum refuses it before decoding it
    std::string damaged = good;
    const auto at = damaged.find("OHDR");
    damaged[at + 12] = static_cast<char>(damaged[at + 12] ^ 0x5a);
    fs::create_directories(dir / "damaged");
    std::ofstream(dir / "damaged/checkpoint.h5", std::ios::binary) << damaged;
    const auto r = run_sph(later, dir / "damaged", " --restart");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("damaged/checkpoint.h5: /: its attributes cannot be read (damaged metadata"),
              std::string::npos)
        << r.output;
  }
  {  // the same content in HDF5's oldest format (no checksums)
    fs::create_directories(dir / "old");
    const auto old = dir / "old/checkpoint.h5";
    const hid_t src = H5Fopen((dir / "good/checkpoint.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t f = H5Fcreate(old.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(src, 0);
    ASSERT_GE(f, 0);
    EXPECT_GE(H5Ocopy(src, "/x_z", f, "/x_z", H5P_DEFAULT, H5P_DEFAULT), 0);
    H5Fclose(f);
    H5Fclose(src);
    EXPECT_EQ(static_cast<unsigned char>(text(old)[8]), 0);
    const auto r = run_sph(later, dir / "old", " --restart");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("old/checkpoint.h5: HDF5 superblock version 0, whose metadata carry no checksums"),
              std::string::npos)
        << r.output;
  }
}

TEST(SphTaylorRestart, FarAwayFinitePositionsAreAnErrorNotACrash) {
  const auto dir = test::temp_dir("restart_far");
  const auto scene = write_scene(dir, "s.json", shot_scene(1e-6));
  ASSERT_EQ(run_sph(scene, dir / "out").code, 0);
  for (const char* d : {"/x_x", "/neighbours/x_build_x"}) poke(dir / "out/checkpoint.h5", d, 3, 1e300);
  const auto r = run_sph(write_scene(dir, "later.json", shot_scene(2e-6)), dir / "out", " --restart");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("checkpoint.h5: the checkpoint's particle positions cannot be resumed"), std::string::npos)
      << r.output;
}
