#include "scene.hpp"

#include <filesystem>

#include "annsph/common/error.hpp"
#include "annsph/common/json_reader.hpp"

namespace annsph::scene {
namespace fs = std::filesystem;

Scene scene_from_json(const nlohmann::json& j, const std::string& name, const std::string& base_dir) {
  const JsonReader r(j, name);
  r.reject_unknown({"description", "rod", "particles", "impact_velocity_m_s", "initial_temperature_K", "material",
                    "eos", "time", "orientation_seed", "neighbour_skin_fraction", "kernel_normalisation", "velocity_gradient", "artificial_viscosity", "anvil",
                    "formulation", "hourglass_control", "hourglass_form", "output"});
  Scene s;
  const JsonReader rod = r.child("rod");
  rod.reject_unknown({"length_m", "diameter_m"});
  s.length = rod.in_range("length_m", 1e-4, 10.0, s.length);
  s.diameter = rod.in_range("diameter_m", 1e-4, 10.0, s.diameter);
  if (auto p = r.optional_child("particles")) {
    p->reject_unknown({"lattice", "spacing_m"});
    p->one_of("lattice", {"bcc"}, "bcc");
    s.spacing = p->positive("spacing_m", s.spacing);
  }
  if (s.spacing > s.diameter / 2) r.child("particles").fail("spacing_m", "a spacing (= smoothing length) no larger than the rod radius");
  if (s.length / s.spacing * (s.diameter / s.spacing) * (s.diameter / s.spacing) > 2e8)
    r.child("particles").fail("spacing_m", "a spacing giving fewer than about 1e8 particles");
  s.impact_velocity = r.in_range("impact_velocity_m_s", 0.0, 5000.0, s.impact_velocity);
  s.T0 = r.in_range("initial_temperature_K", 1.0, 3000.0, s.T0);
  s.material = material::parse_material(r.child("material"));
  s.eos = material::parse_eos(r.child("eos"), base_dir);
  if (auto t = r.optional_child("time")) {
    t->reject_unknown({"integrator", "cfl", "end_time_s", "stop_kinetic_fraction", "final_state", "max_steps",
                      "max_energy_error"});
    const std::string integrator = t->one_of("integrator", {"euler", "symplectic", "leapfrog"}, "euler");
    for (int k = 0; k < static_cast<int>(run::kIntegratorNames.size()); ++k)
      if (integrator == run::kIntegratorNames[k]) s.integrator = static_cast<run::IntegratorKind>(k);
    s.cfl = t->in_range("cfl", 1e-4, 1.0, s.cfl);
    s.end_time = t->positive("end_time_s", s.end_time);
    s.stop_kinetic_fraction = t->in_range("stop_kinetic_fraction", 0.0, 1.0, s.stop_kinetic_fraction);
    s.final_state = t->one_of("final_state", {"rest", "unloaded"}, "rest") == "unloaded" ? FinalState::unloaded
                                                                                          : FinalState::rest;
    s.max_steps = t->integer("max_steps", 1, 1000000000000L, s.max_steps);
    s.max_energy_error = t->in_range("max_energy_error", 0.0, 1e6, s.max_energy_error);
  }
  s.orientation_seed = static_cast<std::uint64_t>(r.integer("orientation_seed", 0, 4000000000L, 1));
  s.skin_fraction = r.in_range("neighbour_skin_fraction", 0.0, 1.0, s.skin_fraction);
  {
    const std::string g = r.one_of("velocity_gradient", {"corrected", "consistent", "article"}, "article");
    s.gradient_correction = g == "corrected"    ? sph::Correction::velocity_gradient
                            : g == "consistent" ? sph::Correction::consistent
                                                : sph::Correction::none;
  }
  s.kernel_normalisation = r.one_of("kernel_normalisation", {"lattice", "none"}, "lattice") == "lattice"
                               ? sph::KernelNormalisation::lattice
                               : sph::KernelNormalisation::none;
  if (auto av = r.optional_child("artificial_viscosity")) {
    av->reject_unknown({"alpha", "beta", "bulk_linear", "bulk_quadratic", "velocities"});
    s.av_alpha = av->in_range("alpha", 0.0, 100.0, s.av_alpha);
    s.av_beta = av->in_range("beta", 0.0, 100.0, s.av_beta);
    // the time step (38) does not include q's diffusion (about C_l c h): bounded where CFL 0.3 stays stable
    s.bulk_viscosity.linear = av->in_range("bulk_linear", 0.0, 1.0, s.bulk_viscosity.linear);
    s.bulk_viscosity.quadratic = av->in_range("bulk_quadratic", 0.0, 4.0, s.bulk_viscosity.quadratic);
    s.av_reconstruct = av->one_of("velocities", {"pair", "reconstructed"}, "pair") == "reconstructed";
  }
  if (auto an = r.optional_child("anvil")) {
    an->reject_unknown({"standoff_h", "friction", "separation", "boundary"});
    // at most where the lowest lattice plane starts (h/4), so the rod starts on or above the plane
    s.anvil_standoff = an->in_range("standoff_h", 0.0, 0.25, s.anvil_standoff);
    s.anvil_stick = an->one_of("friction", {"none", "stick"}, "none") == "stick";
    s.anvil_hold = an->one_of("separation", {"free", "none"}, "free") == "none";
    // the hold acts on the velocity before the drift (run/integrators/anvil.hpp), which only the central-difference
    // step has; and a rod held on the anvil never becomes the free rod an unloaded length is taken from
    if (s.anvil_hold && s.integrator != run::IntegratorKind::leapfrog)
      an->fail("separation", "\"free\" with time/integrator " + std::string(run::kIntegratorNames[static_cast<int>(s.integrator)]) +
                                 " (\"none\" needs the leapfrog integrator)");
    if (s.anvil_hold && s.final_state == FinalState::unloaded)
      an->fail("separation", "\"free\" with time/final_state unloaded (a rod held on the anvil never leaves it)");
    // the image is the rod's reflection, which holds the face as the rod holds itself: a bilateral wall, so the
    // face must not be free to leave it (model.md §6.7)
    s.anvil_mirror = an->one_of("boundary", {"kinematic", "mirror"}, "kinematic") == "mirror";
    if (s.anvil_mirror && !s.anvil_hold)
      an->fail("boundary", "\"kinematic\" unless anvil/separation is \"none\" (the mirror holds the face on the plane)");
    if (s.anvil_mirror && s.anvil_stick)
      an->fail("boundary", "\"kinematic\" with anvil/friction stick (the mirror is a frictionless plane)");
    // the image plane is the anvil face, z = 0: a quarter spacing below the centres' plane keeps the images of the
    // face layer a plane spacing (h/2) away; nearer, the face layer would meet (at 0: coincide with) its own images
    if (s.anvil_mirror && s.anvil_standoff != 0.25)
      an->fail("boundary", "\"kinematic\" with anvil/standoff_h other than 0.25 (the mirror's plane is h/4 below the centres)");
  }
  s.total_lagrangian = r.one_of("formulation", {"updated_lagrangian", "total_lagrangian"}, "updated_lagrangian") ==
                       "total_lagrangian";
  if (r.has("hourglass_control") && !s.total_lagrangian)
    r.fail("hourglass_control", "no hourglass_control unless formulation is \"total_lagrangian\"");
  s.hourglass = r.in_range("hourglass_control", 0.0, 100.0, 0.0);
  if (r.has("hourglass_form") && !s.total_lagrangian)
    r.fail("hourglass_form", "no hourglass_form unless formulation is \"total_lagrangian\"");
  s.hourglass_viscous = r.one_of("hourglass_form", {"stiffness", "viscous_when_plastic"}, "stiffness") == "viscous_when_plastic";
  if (s.total_lagrangian) {  // what the reference-configuration sums do not have (sph/total_lagrangian.hpp)
    const auto refuse = [&](const std::string& other) {
      r.fail("formulation", "\"updated_lagrangian\" with " + other + " (the total-Lagrangian sums need leapfrog, carry their "
                            "own gradient correction and have neither (34c) nor the mirror)");
    };
    if (s.integrator != run::IntegratorKind::leapfrog)
      refuse("time/integrator " + std::string(run::kIntegratorNames[static_cast<int>(s.integrator)]));
    if (s.gradient_correction != sph::Correction::none) refuse("a velocity_gradient other than \"article\"");
    if (s.av_reconstruct) refuse("artificial_viscosity/velocities \"reconstructed\"");
    if (s.anvil_mirror) refuse("anvil/boundary \"mirror\"");
  }
  if (auto o = r.optional_child("output")) {
    o->reject_unknown({"timeseries_every_steps", "snapshot_every_s", "snapshot_fields", "snapshot_formats",
                       "checkpoint_every_s", "progress_every_s"});
    s.timeseries_every = o->integer("timeseries_every_steps", 1, 1000000000, s.timeseries_every);
    s.snapshot_every = o->in_range("snapshot_every_s", 0.0, 1.0, s.snapshot_every);
    s.checkpoint_every = o->in_range("checkpoint_every_s", 0.0, 1.0, s.checkpoint_every);
    s.progress_every_s = o->in_range("progress_every_s", 0.0, 1e6, s.progress_every_s);
    if (o->has("snapshot_fields")) {
      s.snapshot_fields.clear();
      const auto& a = j["output"]["snapshot_fields"];
      if (!a.is_array()) o->fail("snapshot_fields", "an array of field names");
      for (size_t i = 0; i < a.size(); ++i) {
        const std::string f = a[i].is_string() ? a[i].get<std::string>() : "";
        int k = 0;
        while (k < 6 && f != io::kSnapshotFieldNames[k]) ++k;
        if (k == 6)
          throw InputError(o->where("snapshot_fields") + "/" + std::to_string(i) +
                           ": expected one of velocity, von_mises, plastic_strain, temperature, density, pressure");
        s.snapshot_fields.push_back(static_cast<io::SnapshotField>(k));
      }
    }
  }
  if (auto o = r.optional_child("output"); o && o->has("snapshot_formats")) {  // which files a snapshot is
    const auto& a = j["output"]["snapshot_formats"];
    if (!a.is_array() || a.empty()) o->fail("snapshot_formats", "a non-empty array of \"hdf5\", \"xyz\"");
    s.snapshot_xyz = s.snapshot_hdf5 = false;
    for (size_t i = 0; i < a.size(); ++i) {
      const std::string f = a[i].is_string() ? a[i].get<std::string>() : "";
      if (f != "hdf5" && f != "xyz")
        throw InputError(o->where("snapshot_formats") + "/" + std::to_string(i) + ": expected \"hdf5\" or \"xyz\"");
      (f == "xyz" ? s.snapshot_xyz : s.snapshot_hdf5) = true;
    }
  }
  s.source = j;
  s.path = name;
  return s;
}

Scene load_scene(const std::string& path) {
  return scene_from_json(JsonReader::parse_file(path), path, fs::absolute(path).parent_path().string());
}

}  // namespace annsph::scene
