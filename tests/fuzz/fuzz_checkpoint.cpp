// sph-taylor's checkpoint reader (io/checkpoint.hpp) and the restart's checks (shot/restart.hpp).
// An input that starts with HDF5's signature is the checkpoint file itself; any other input is a
// list of edits to a valid checkpoint of a small shot (so that the fuzzer reaches the reader's
// checks, not only HDF5's own), see apply_edits. Either way the result is read back, checked against
// the scene and restored into a simulation of that scene.
#include <hdf5.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "annsph/common/hdf5_io.hpp"
#include "fuzz_target.hpp"
#include "io/checkpoint.hpp"
#include "scene/scene.hpp"
#include "shot/restart.hpp"

namespace {
namespace fs = std::filesystem;
using annsph::scene::Scene;

Scene small_scene() {
  const nlohmann::json j = {
      {"rod", {{"length_m", 0.004}, {"diameter_m", 0.003}}},
      {"particles", {{"spacing_m", 1e-3}}},
      {"impact_velocity_m_s", 100},
      {"material", {{"model", "dislocation"}}},
      {"eos", {{"type", "linear"}, {"rho0_kg_m3", 8930}, {"K0_Pa", 140e9}, {"cv_J_kgK", 385}}},
      {"time", {{"integrator", "leapfrog"}, {"cfl", 0.3}, {"end_time_s", 1e-6}}},
      {"output", {{"progress_every_s", 1e6}, {"checkpoint_every_s", 0}}}};
  return annsph::scene::scene_from_json(j, "fuzz_scene.json", ".");
}

struct Setup {
  fs::path dir = fs::temp_directory_path() / ("annsph_fuzz_checkpoint_" + std::to_string(::getpid()));
  fs::path valid = dir / "valid.h5", work = dir / "checkpoint.h5";
  Scene scene = small_scene();
  // one simulation for every input: a resume that succeeds replaces all of its state, one that fails
  // nothing (io/checkpoint.hpp)
  annsph::run::Simulation target{scene};
  std::vector<std::string> datasets, attributes;
  Setup() {
    fs::create_directories(dir);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // failures are expected: no error stacks on stderr
    annsph::run::Simulation sim(scene);
    for (int s = 0; s < 5; ++s) (void)sim.step();
    annsph::shot::save_checkpoint(valid.string(), sim);
    const auto f = annsph::h5::File::open_read(valid.string());
    for (const auto& c : f.children("/")) {
      if (c == "neighbours" || c == "material" || c == "eos") {
        for (const auto& b : f.children("/" + c)) datasets.push_back("/" + c + "/" + b);
      } else {
        datasets.push_back("/" + c);
      }
    }
    attributes = {"time_s", "step", "last_dt_s", "energy_initial_J", "energy_stored_J", "energy_anvil_loss_J",
                  "initial_kinetic_J", "gauge_dz_m", "gauge_dd_m", "eos_out_of_range_queries", "plasticity_substeps",
                  "neighbour_builds", "peak_face_strain_rate_per_s", "peak_temperature_K", "free_since_s", "free_until_s",
                  "free_length_integral_m_s", "free_length_time_s", "particles", "material",
                  "scene", "scene_canonical", "scene_sha256", "eos_file", "eos_sha256"};
  }
  ~Setup() { fs::remove_all(dir); }
};

// Edits of 12 bytes each: op, target, a 16-bit index or length, a double (any bit pattern).
void apply_edits(const Setup& s, const std::string& in) {
  fs::copy_file(s.valid, s.work, fs::copy_options::overwrite_existing);
  auto f = annsph::h5::File::open_rw(s.work.string());
  for (std::size_t at = 0; at + 12 <= in.size(); at += 12) {
    const auto op = static_cast<unsigned char>(in[at]) % 6;
    const auto target = static_cast<unsigned char>(in[at + 1]);
    const std::size_t index = static_cast<unsigned char>(in[at + 2]) | static_cast<unsigned char>(in[at + 3]) << 8;
    double value;
    std::memcpy(&value, in.data() + at + 4, 8);
    const std::string& d = s.datasets[target % s.datasets.size()];
    const std::string& a = s.attributes[target % s.attributes.size()];
    switch (op) {
      case 0: {  // one value of a dataset
        if (!f.exists(d)) break;
        auto v = f.read(d);
        if (v.empty()) break;
        v[index % v.size()] = value;
        H5Ldelete(f.id(), d.c_str(), H5P_DEFAULT);
        f.write(d, v, "SI");
        break;
      }
      case 1:  // a dataset of another length
        if (f.exists(d)) H5Ldelete(f.id(), d.c_str(), H5P_DEFAULT);
        f.write(d, std::vector<double>(index % 512, value), "SI");
        break;
      case 2:  // a dataset missing
        if (f.exists(d)) H5Ldelete(f.id(), d.c_str(), H5P_DEFAULT);
        break;
      case 3:  // a number where an attribute was
        f.set_attr("/", a, value);
        break;
      case 4: {  // a string where an attribute was: the rest of the input
        f.set_attr("/", a, in.substr(at + 4));
        at = in.size();
        break;
      }
      case 5: {  // a 2-D dataset
        if (f.exists(d)) H5Ldelete(f.id(), d.c_str(), H5P_DEFAULT);
        const hsize_t dims[2] = {index % 64 + 1, 2};
        const hid_t space = H5Screate_simple(2, dims, nullptr);
        const hid_t ds = H5Dcreate2(f.id(), d.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        if (ds >= 0) H5Dclose(ds);
        H5Sclose(space);
        break;
      }
    }
  }
}
}  // namespace

void annsph::fuzz::fuzz_one(const std::string& input) {
  static Setup s;
  if (input.rfind("\x89HDF\r\n\x1a\n", 0) == 0) {
    std::ofstream(s.work, std::ios::binary | std::ios::trunc) << input;
  } else {
    apply_edits(s, input);
  }
  shot::check_restart(s.work.string(), s.scene, /*force=*/true, /*warn=*/false);
  shot::resume_from_checkpoint(s.work.string(), s.target);
}
