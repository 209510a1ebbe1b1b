#include "checkpoint.hpp"

#include <cmath>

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
  // the viscous pressure the next step's sums add to P (model.md eq. (34b)); only a scene with it has it
  if (!p.q.empty()) v.push_back({"bulk_viscous_pressure", &p.q, "Pa"});
  // F's smallest stretch, which the next step's size depends on (model.md §6.10); only a total-Lagrangian scene
  if (!p.stretch.empty()) v.push_back({"smallest_stretch", &p.stretch, "1"});
  // the strain rates the next step's viscosity reconstructs with (model.md eq. (34c)); only a scene with it
  if (!p.strain_rate[0].empty())
    for (int k = 0; k < 6; ++k) v.push_back({"viscosity_strain_rate_" + std::to_string(k), &p.strain_rate[k], "1/s"});
  auto st = m.state();
  auto names = m.state_names();
  for (size_t k = 0; k < st.size(); ++k) v.push_back({"material/" + names[k], st[k], "SI"});
  return v;
}
// The EOS's answers at its last evaluation (the start of the last step): a restart restores them
// rather than evaluating again, so that every output of a resumed run (the diagnostics' temperature
// too) is the unsplit run's; K and c are evaluated again before the next step uses them. A
// checkpoint without them is evaluated on restore.
std::vector<Named> eos_fields(sph::Particles& p) {
  return {{"P", &p.P, "Pa"}, {"T", &p.T, "K"}};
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
  f.set_attr("/", "free_since_s", s.stats.free_since);
  f.set_attr("/", "free_until_s", s.stats.free_until);
  f.set_attr("/", "free_length_integral_m_s", s.stats.free_length_integral);
  f.set_attr("/", "free_length_time_s", s.stats.free_length_time);
}

// Every value is checked before it reaches the run: a corrupt or hand-edited checkpoint is an error
// naming the file and the attribute, never a run from NaN. Checkpoints from before the statistics
// were stored continue with them counted from the restart.
void read_state(const h5::File& f, run::RunState& s) {
  const auto value = [&](const char* name, double lo, double hi) {
    const double v = f.attr_double("/", name);
    if (!(v >= lo && v <= hi))  // also NaN
      throw InputError(f.path() + ": attribute /" + name + " = " + std::to_string(v) + ": expected a number in [" +
                       std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  };
  const auto opt = [&](const char* name, double lo, double hi) {
    return f.has_attr("/", name) ? value(name, lo, hi) : 0.0;
  };
  constexpr double big = 1e300, count = 9e15;  // counts are stored as doubles: exact below 2^53
  s.clock.time = value("time_s", 0, big);
  s.clock.steps = static_cast<long>(value("step", 0, count));
  s.clock.last_dt = opt("last_dt_s", 0, big);
  s.energy.initial_kinetic = value("initial_kinetic_J", 0, big);
  s.energy.initial_total = opt("energy_initial_J", -big, big);
  s.energy.stored = opt("energy_stored_J", -big, big);
  s.energy.anvil_loss = opt("energy_anvil_loss_J", -big, big);
  s.gauge = {value("gauge_dz_m", -big, big), value("gauge_dd_m", -big, big)};
  s.stats.eos_out_of_range = static_cast<long>(opt("eos_out_of_range_queries", 0, count));
  s.stats.plastic_substeps = static_cast<long>(opt("plasticity_substeps", 0, count));
  s.stats.neighbour_builds = static_cast<long>(opt("neighbour_builds", 0, count));
  s.stats.peak_face_strain_rate = opt("peak_face_strain_rate_per_s", -big, big);
  s.stats.peak_temperature = opt("peak_temperature_K", 0, big);
  if (f.has_attr("/", "free_since_s")) {  // absent before model.md §9's "unloaded" existed: not left yet
    s.stats.free_since = value("free_since_s", -1, big);
    s.stats.free_until = value("free_until_s", -1, big);
    s.stats.free_length_integral = value("free_length_integral_m_s", 0, big);
    s.stats.free_length_time = value("free_length_time_s", 0, big);
    const auto& st = s.stats;
    const bool free = st.free_since >= 0;
    if (free ? !(st.free_since <= s.clock.time && st.free_until > st.free_since &&
                 st.free_length_time <= (s.clock.time - st.free_since) * (1 + 1e-9))  // sums of the same steps
             : !(st.free_until < 0 && st.free_length_integral == 0 && st.free_length_time == 0))
      throw InputError(f.path() + ": attributes /free_since_s, /free_until_s, /free_length_time_s, /free_length_integral_m_s: "
                       "expected a window that opened before /time_s, ends after it opened and has not run longer "
                       "than it has been open (or, before the rod left the anvil, -1, -1, 0, 0)");
  }
}

// A field: its length is checked before anything is read, then every value is finite. A field with one
// value per particle is read for this rank's stored particles only (io/particle_h5.hpp); any other
// (empty, or of another length) whole.
sph::Field read_field(const h5::File& f, const std::string& name, const OwnedParticles& stored,
                               std::size_t n_local, std::size_t n) {
  const long len = f.length(name);
  const bool per_particle = n == n_local;
  const std::size_t want = per_particle ? static_cast<std::size_t>(stored.total) : n;
  if (len < 0 || static_cast<std::size_t>(len) != want)
    throw InputError(f.path() + ": " + name + ": " + std::to_string(len) + " values, expected " + std::to_string(want));
  sph::Field v;
  if (per_particle) {
    v.assign(n, 0.0);
    read_particle_field(f, name, stored, [&](std::size_t i, double x) { v[i] = x; });
  } else {
    const std::vector<double> whole = f.read(name);
    v.assign(whole.begin(), whole.end());
  }
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw InputError(f.path() + ": " + name + "[" + std::to_string(i) + "] = " + std::to_string(v[i]) +
                       ": expected a finite number");
  return v;
}
}  // namespace

// A field is per particle when it has one value per particle; others (empty, or of another length)
// are written whole by every rank alike and read whole.
void write_checkpoint(const std::string& path, const parallel::Comm& c, const OwnedParticles& owned, sph::Particles& p,
                      material::Material& m, const run::RunState& s, const std::string& scene,
                      const scene::SceneIdentity& id) {
  sph::Tensor correction = s.gradient_correction;
  write_atomically_collective(c, path, [&](const std::string& tmp) {
    auto f = create_shared(tmp, c);
    const auto write = [&](const std::string& name, const sph::Field& v, const char* units) {
      if (v.size() == p.n)  // one value per stored particle
        write_particle_field(f, c, name, owned, v, units);
      else
        f.write(name, v, units);
    };
    for (const auto& n : fields(p, m, correction)) write("/" + n.name, *n.f, n.units);
    f.ensure_group("/eos");
    for (const auto& n : eos_fields(p)) write("/eos/" + n.name, *n.f, n.units);
    // where the neighbour list was built, so that a restart rebuilds the very same list
    f.ensure_group("/neighbours");
    const char* ax = "xyz";
    for (int d = 0; d < 3; ++d) write(std::string("/neighbours/x_build_") + ax[d], s.build_positions[d], "m");
    write_state(f, s);
    f.set_attr("/", "particles", static_cast<double>(p.total));
    f.set_attr("/", "material", m.name());
    f.set_attr("/", "scene", scene);
    f.set_attr("/", "scene_canonical", id.canonical_json);
    f.set_attr("/", "scene_sha256", id.scene_sha256);
    f.set_attr("/", "eos_file", id.eos_file);
    f.set_attr("/", "eos_sha256", id.eos_sha256);
  });
}

namespace {

CheckpointRecord record_of(const h5::File& f) {
  const std::string& path = f.path();
  CheckpointRecord r;
  const double n = f.attr_double("/", "particles");
  if (!(n >= 0 && n < 9e15)) throw InputError(path + ": attribute /particles: expected a particle count");
  r.particles = static_cast<std::size_t>(n);
  r.material = f.attr_string("/", "material");
  const auto text = [&](const char* name) { return f.has_attr("/", name) ? f.attr_string("/", name) : std::string(); };
  r.scene_canonical = text("scene_canonical");
  r.scene_sha256 = text("scene_sha256");
  r.eos_file = text("eos_file");
  r.eos_sha256 = text("eos_sha256");
  return r;
}
}  // namespace

CheckpointRecord read_checkpoint_record(const std::string& path) { return record_of(h5::File::open_read(path)); }

run::RunState read_checkpoint(const std::string& path, const OwnedParticles& stored, sph::Particles& p,
                              material::Material& m) {
  const auto f = h5::File::open_read(path);
  const CheckpointRecord r = record_of(f);
  if (r.particles != p.total || r.material != m.name())
    throw InputError(path + ": checkpoint was written for another scene: " + std::to_string(r.particles) + " " +
                     r.material + " particles, the scene has " + std::to_string(p.total) + " " + m.name());
  run::RunState s;
  // per particle, or empty when the scene has no gradient correction (Rates::A)
  const bool correction = f.length("/gradient_correction_0") > 0;
  for (auto& c : s.gradient_correction) c.assign(correction ? p.n : 0, 0.0);
  // read everything before replacing anything: an error leaves the simulation as it was built
  auto named = fields(p, m, s.gradient_correction);
  // a run without the bulk viscosity continued with it (--restart-force): q starts at 0, as a fresh run's does
  if (!p.q.empty() && !f.exists("/bulk_viscous_pressure"))
    std::erase_if(named, [&](const Named& n) { return n.f == &p.q; });
  // likewise for the reconstructed viscosity: D starts at 0 and is the next kinematic pass's after one step
  if (!p.strain_rate[0].empty() && !f.exists("/viscosity_strain_rate_0"))
    std::erase_if(named, [&](const Named& n) { return n.name.starts_with("viscosity_strain_rate_"); });
  // and for the total-Lagrangian step's stretch: 1 (the reference configuration) until the next kinematic pass
  if (!p.stretch.empty() && !f.exists("/smallest_stretch"))
    std::erase_if(named, [&](const Named& n) { return n.f == &p.stretch; });
  s.eos_state = f.exists("/eos/T");
  if (s.eos_state)
    for (auto& n : eos_fields(p)) named.push_back({"eos/" + n.name, n.f, n.units});
  std::vector<sph::Field> values;
  for (const auto& n : named) values.push_back(read_field(f, "/" + n.name, stored, p.n, n.f->size()));
  if (f.exists("/neighbours/x_build_z")) {
    const char* ax = "xyz";
    for (int d = 0; d < 3; ++d) s.build_positions[d] = read_field(f, std::string("/neighbours/x_build_") + ax[d], stored, p.n, p.n);
  }
  read_state(f, s);
  for (std::size_t k = 0; k < named.size(); ++k) *named[k].f = std::move(values[k]);
  return s;
}

}  // namespace annsph::io
