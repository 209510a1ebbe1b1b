#include "scene.hpp"

#include <filesystem>

#include "annsph/common/error.hpp"
#include "annsph/common/json_reader.hpp"

namespace annsph::scene {
namespace fs = std::filesystem;

Scene scene_from_json(const nlohmann::json& j, const std::string& name, const std::string& base_dir) {
  const JsonReader r(j, name);
  r.reject_unknown({"description", "rod", "particles", "impact_velocity_m_s", "initial_temperature_K", "material",
                    "eos", "time", "orientation_seed", "neighbour_skin_fraction", "kernel_normalisation", "velocity_gradient", "output"});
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
  const JsonReader m = r.child("material");
  m.reject_unknown({"model", "poisson", "dislocation", "j2"});
  s.material = m.one_of("model", {"dislocation", "j2", "elastic"});
  s.poisson = m.in_range("poisson", 0.0, 0.4999, s.poisson);
  if (auto d = m.optional_child("dislocation")) {
    auto& p = s.dislocation;
    d->reject_unknown({"B0_Pa_s", "B1_Pa_s_per_K", "Ys0_Pa", "A_I", "V_I_m_s", "k_D_per_J", "k_A", "eta", "rho_free_m2",
                       "rhoD0_m2", "rhoI0_m2", "rhoI0_per_system", "multiplication_force", "atom_mass_kg",
                       "substep_fraction", "max_substeps"});
    p.B0 = d->positive("B0_Pa_s", p.B0);
    p.B1 = d->in_range("B1_Pa_s_per_K", 0.0, 1.0, p.B1);
    p.Ys0 = d->in_range("Ys0_Pa", 0.0, 1e11, p.Ys0);
    p.A_I = d->in_range("A_I", 0.0, 100.0, p.A_I);
    p.V_I = d->in_range("V_I_m_s", 0.0, 1e4, p.V_I);
    p.k_D = d->in_range("k_D_per_J", 0.0, 1e25, p.k_D);
    p.k_A = d->in_range("k_A", 0.0, 1e4, p.k_A);
    p.eta = d->in_range("eta", 0.0, 1.0, p.eta);
    p.rho_free = d->in_range("rho_free_m2", 0.0, 1e20, p.rho_free);
    p.rhoD0 = d->in_range("rhoD0_m2", 0.0, 1e20, p.rhoD0);
    p.rhoI0 = d->in_range("rhoI0_m2", 0.0, 1e20, p.rhoI0);
    p.rhoI0_per_system = d->boolean("rhoI0_per_system", p.rhoI0_per_system);
    p.multiplication_effective_force = d->one_of("multiplication_force", {"effective", "full"}, "effective") == "effective";
    p.atom_mass = d->positive("atom_mass_kg", p.atom_mass);
    p.substep_fraction = d->in_range("substep_fraction", 1e-4, 0.5, p.substep_fraction);
    p.max_substeps = static_cast<int>(d->integer("max_substeps", 1, 100000000, p.max_substeps));
  }
  if (auto d = m.optional_child("j2")) {
    d->reject_unknown({"youngs_modulus_Pa", "poisson", "yield_Pa", "hardening_Pa", "heating_fraction"});
    const double E = d->positive("youngs_modulus_Pa", 117e9), nu = d->in_range("poisson", 0.0, 0.4999, 0.35);
    s.j2.shear_modulus = E / (2 * (1 + nu));
    s.j2.yield = d->positive("yield_Pa", s.j2.yield);
    s.j2.hardening = d->in_range("hardening_Pa", 0.0, 1e12, s.j2.hardening);
    s.j2.heating_fraction = d->in_range("heating_fraction", 0.0, 1.0, s.j2.heating_fraction);
  }
  const JsonReader e = r.child("eos");
  e.reject_unknown({"type", "file", "policy", "rho0_kg_m3", "K0_Pa", "cv_J_kgK"});
  s.eos = e.one_of("type", {"ann", "linear"});
  s.eos_policy = e.one_of("policy", {"error", "warn", "clamp"}, s.eos_policy);
  if (s.eos == "ann") {
    const fs::path f = e.string("file");
    const fs::path full = f.is_absolute() ? f : fs::path(base_dir) / f;
    if (!fs::is_regular_file(full)) e.fail("file", "an existing EOS file (relative paths are relative to the scene)");
    s.eos_file = full.lexically_normal().string();
  } else {
    s.linear_rho0 = e.in_range("rho0_kg_m3", 100.0, 1e5, s.linear_rho0);
    s.linear_K0 = e.positive("K0_Pa", s.linear_K0);
    s.linear_cv = e.positive("cv_J_kgK", s.linear_cv);
  }
  if (auto t = r.optional_child("time")) {
    t->reject_unknown({"integrator", "cfl", "end_time_s", "stop_kinetic_fraction", "max_steps", "max_energy_error"});
    const std::string integrator = t->one_of("integrator", {"euler", "symplectic", "leapfrog"}, "euler");
    for (int k = 0; k < static_cast<int>(run::kIntegratorNames.size()); ++k)
      if (integrator == run::kIntegratorNames[k]) s.integrator = static_cast<run::IntegratorKind>(k);
    s.cfl = t->in_range("cfl", 1e-4, 1.0, s.cfl);
    s.end_time = t->positive("end_time_s", s.end_time);
    s.stop_kinetic_fraction = t->in_range("stop_kinetic_fraction", 0.0, 1.0, s.stop_kinetic_fraction);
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
  s.kernel_normalisation = r.one_of("kernel_normalisation", {"lattice", "none"}, "lattice") == "lattice";
  if (auto o = r.optional_child("output")) {
    o->reject_unknown({"timeseries_every_steps", "snapshot_every_s", "snapshot_fields", "checkpoint_every_s",
                       "progress_every_s"});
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
        if (f != "velocity" && f != "von_mises" && f != "plastic_strain" && f != "temperature" && f != "density" &&
            f != "pressure")
          throw InputError(o->where("snapshot_fields") + "/" + std::to_string(i) +
                           ": expected one of velocity, von_mises, plastic_strain, temperature, density, pressure");
        s.snapshot_fields.push_back(f);
      }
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
