#include "checkpoint.hpp"

#include "annsph/common/atomic_file.hpp"
#include "annsph/common/error.hpp"
#include "annsph/common/hdf5_io.hpp"

namespace annsph::io {
namespace {
struct Named {
  std::string name;
  sph::Field* f;
  const char* units;
};
std::vector<Named> fields(sph::Particles& p, material::Material& m, sph::Tensor& correction) {
  std::vector<Named> v;
  const char* ax = "xyz";
  for (int d = 0; d < 3; ++d) v.push_back({std::string("x_") + ax[d], &p.x[d], "m"});
  for (int d = 0; d < 3; ++d) v.push_back({std::string("v_") + ax[d], &p.v[d], "m/s"});
  v.push_back({"rho", &p.rho, "kg/m^3"});
  v.push_back({"E", &p.E, "J/kg"});
  for (int k = 0; k < 9; ++k) v.push_back({"u_" + std::to_string(k), &p.u[k], "1"});
  for (int k = 0; k < 9; ++k) v.push_back({"w_" + std::to_string(k), &p.w[k], "1"});
  for (int k = 0; k < 9; ++k) v.push_back({"S_" + std::to_string(k), &p.S[k], "Pa"});
  for (int k = 0; k < 9; ++k) v.push_back({"gradient_correction_" + std::to_string(k), &correction[k], "1"});
  auto st = m.state();
  auto names = m.state_names();
  for (size_t k = 0; k < st.size(); ++k) v.push_back({"material/" + names[k], st[k], "SI"});
  return v;
}

void write_state(h5::File& f, const run::RunState& s) {
  f.set_attr("/", "time_s", s.clock.time);
  f.set_attr("/", "step", static_cast<double>(s.clock.steps));
  f.set_attr("/", "last_dt_s", s.clock.last_dt);
  f.set_attr("/", "energy_initial_J", s.energy.initial_total);
  f.set_attr("/", "energy_stored_J", s.energy.stored);
  f.set_attr("/", "energy_anvil_loss_J", s.energy.anvil_loss);
  f.set_attr("/", "initial_kinetic_J", s.energy.initial_kinetic);
  f.set_attr("/", "gauge_dz_m", s.gauge.dz_offset);
  f.set_attr("/", "gauge_dd_m", s.gauge.dd_offset);
  f.set_attr("/", "eos_out_of_range_queries", static_cast<double>(s.stats.eos_out_of_range));
  f.set_attr("/", "plasticity_substeps", static_cast<double>(s.stats.plastic_substeps));
  f.set_attr("/", "neighbour_builds", static_cast<double>(s.stats.neighbour_builds));
  f.set_attr("/", "peak_face_strain_rate_per_s", s.stats.peak_face_strain_rate);
  f.set_attr("/", "peak_temperature_K", s.stats.peak_temperature);
}

// Checkpoints from before the statistics were stored continue with them counted from the restart.
void read_state(const h5::File& f, run::RunState& s) {
  const auto opt = [&](const char* name, double fallback) { return f.has_attr("/", name) ? f.attr_double("/", name) : fallback; };
  s.clock.time = f.attr_double("/", "time_s");
  s.clock.steps = static_cast<long>(f.attr_double("/", "step"));
  s.clock.last_dt = opt("last_dt_s", 0.0);
  s.energy.initial_kinetic = f.attr_double("/", "initial_kinetic_J");
  s.energy.initial_total = opt("energy_initial_J", 0.0);
  s.energy.stored = opt("energy_stored_J", 0.0);
  s.energy.anvil_loss = opt("energy_anvil_loss_J", 0.0);
  s.gauge = {f.attr_double("/", "gauge_dz_m"), f.attr_double("/", "gauge_dd_m")};
  s.stats.eos_out_of_range = static_cast<long>(opt("eos_out_of_range_queries", 0.0));
  s.stats.plastic_substeps = static_cast<long>(opt("plasticity_substeps", 0.0));
  s.stats.neighbour_builds = static_cast<long>(opt("neighbour_builds", 0.0));
  s.stats.peak_face_strain_rate = opt("peak_face_strain_rate_per_s", 0.0);
  s.stats.peak_temperature = opt("peak_temperature_K", 0.0);
}
}  // namespace

// A field is per particle when it has one value per particle; others (empty, or of another length)
// are written whole by every rank alike and read whole.
void write_checkpoint(const std::string& path, const parallel::Comm& c, const OwnedParticles& owned, sph::Particles& p,
                      material::Material& m, const run::RunState& s, const std::string& scene) {
  sph::Tensor correction = s.gradient_correction;
  write_atomically_collective(c, path, [&](const std::string& tmp) {
    auto f = create_shared(tmp, c);
    const auto write = [&](const std::string& name, const sph::Field& v, const char* units) {
      if (v.size() == owned.total)
        write_particle_field(f, c, name, owned, v, units);
      else
        f.write(name, v, units);
    };
    for (const auto& n : fields(p, m, correction)) write("/" + n.name, *n.f, n.units);
    // where the neighbour list was built, so that a restart rebuilds the very same list
    f.ensure_group("/neighbours");
    const char* ax = "xyz";
    for (int d = 0; d < 3; ++d) write(std::string("/neighbours/x_build_") + ax[d], s.build_positions[d], "m");
    write_state(f, s);
    f.set_attr("/", "particles", static_cast<double>(p.n));
    f.set_attr("/", "material", m.name());
    f.set_attr("/", "scene", scene);
  });
}

run::RunState read_checkpoint(const std::string& path, const OwnedParticles& stored, sph::Particles& p,
                              material::Material& m) {
  const auto f = h5::File::open_read(path);
  if (static_cast<std::size_t>(f.attr_double("/", "particles")) != p.n || f.attr_string("/", "material") != m.name())
    throw InputError(path + ": checkpoint was written for another scene (particle count or material differ)");
  const auto read = [&](const std::string& name, sph::Field& v) {
    if (v.size() == p.n && f.length(name) == static_cast<long>(p.n)) {
      read_particle_field(f, name, stored, [&](std::size_t i, double x) { v[i] = x; });
      return;
    }
    auto all = f.read(name);
    if (all.size() != v.size()) throw InputError(path + ": " + name + ": wrong length");
    v = std::move(all);
  };
  run::RunState s;
  for (auto& c : s.gradient_correction) c.assign(p.n, 0.0);
  for (const auto& n : fields(p, m, s.gradient_correction)) read("/" + n.name, *n.f);
  if (f.exists("/neighbours/x_build_z")) {
    const char* ax = "xyz";
    for (int d = 0; d < 3; ++d) {
      s.build_positions[d].assign(p.n, 0.0);
      read(std::string("/neighbours/x_build_") + ax[d], s.build_positions[d]);
    }
  }
  read_state(f, s);
  return s;
}

}  // namespace annsph::io
