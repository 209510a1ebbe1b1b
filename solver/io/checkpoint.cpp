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
std::vector<Named> fields(run::Simulation& sim) {
  auto& p = sim.particles();
  std::vector<Named> v;
  const char* ax = "xyz";
  for (int d = 0; d < 3; ++d) v.push_back({std::string("x_") + ax[d], &p.x[d], "m"});
  for (int d = 0; d < 3; ++d) v.push_back({std::string("v_") + ax[d], &p.v[d], "m/s"});
  v.push_back({"rho", &p.rho, "kg/m^3"});
  v.push_back({"E", &p.E, "J/kg"});
  for (int k = 0; k < 9; ++k) v.push_back({"u_" + std::to_string(k), &p.u[k], "1"});
  for (int k = 0; k < 9; ++k) v.push_back({"w_" + std::to_string(k), &p.w[k], "1"});
  for (int k = 0; k < 9; ++k) v.push_back({"S_" + std::to_string(k), &p.S[k], "Pa"});
  for (int k = 0; k < 9; ++k) v.push_back({"gradient_correction_" + std::to_string(k), &sim.gradient_correction()[k], "1"});
  auto st = sim.material().state();
  auto names = sim.material().state_names();
  for (size_t k = 0; k < st.size(); ++k) v.push_back({"material/" + names[k], st[k], "SI"});
  return v;
}
}  // namespace

void write_checkpoint(const std::string& path, run::Simulation& sim) {
  const auto eb = sim.energy_budget();  // collective, like the gather: every rank calls this function
  sim.sync_state();
  if (sim.comm().rank() != 0) return;
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    auto f = h5::File::create(tmp.string());
    for (const auto& n : fields(sim)) f.write("/" + n.name, *n.f, n.units);
    // where the neighbour list was built, so that a restart rebuilds the very same list
    f.ensure_group("/neighbours");
    const char* ax = "xyz";
    for (int d = 0; d < 3; ++d)
      f.write(std::string("/neighbours/x_build_") + ax[d], sim.neighbours().build_positions()[d], "m");
    f.set_attr("/", "time_s", sim.time());
    f.set_attr("/", "step", static_cast<double>(sim.steps()));
    f.set_attr("/", "last_dt_s", sim.last_dt());
    f.set_attr("/", "energy_initial_J", sim.initial_energy());
    f.set_attr("/", "energy_stored_J", eb.stored);
    f.set_attr("/", "energy_anvil_loss_J", eb.anvil_loss);
    f.set_attr("/", "initial_kinetic_J", sim.initial_kinetic());
    f.set_attr("/", "gauge_dz_m", sim.gauge().dz_offset);
    f.set_attr("/", "gauge_dd_m", sim.gauge().dd_offset);
    f.set_attr("/", "particles", static_cast<double>(sim.particles().n));
    f.set_attr("/", "material", sim.material().name());
    f.set_attr("/", "scene", sim.scene().source.dump());
  });
}

void read_checkpoint(const std::string& path, run::Simulation& sim) {
  const auto f = h5::File::open_read(path);
  if (static_cast<std::size_t>(f.attr_double("/", "particles")) != sim.particles().n ||
      f.attr_string("/", "material") != sim.material().name())
    throw InputError(path + ": checkpoint was written for another scene (particle count or material differ)");
  for (const auto& n : fields(sim)) {
    auto v = f.read("/" + n.name);
    if (v.size() != n.f->size()) throw InputError(path + ": /" + n.name + ": wrong length");
    *n.f = std::move(v);
  }
  if (f.exists("/neighbours/x_build_z")) {
    const char* ax = "xyz";
    for (int d = 0; d < 3; ++d) {
      auto v = f.read(std::string("/neighbours/x_build_") + ax[d]);
      if (v.size() != sim.particles().n) throw InputError(path + ": /neighbours: wrong length");
      sim.restart_build_positions()[d] = std::move(v);
    }
  }
  sim.set_time(f.attr_double("/", "time_s"), static_cast<long>(f.attr_double("/", "step")));
  if (f.has_attr("/", "last_dt_s")) sim.set_last_dt(f.attr_double("/", "last_dt_s"));
  sim.set_initial_kinetic(f.attr_double("/", "initial_kinetic_J"));
  if (f.has_attr("/", "energy_initial_J"))
    sim.set_energy_accounts(f.attr_double("/", "energy_initial_J"), f.attr_double("/", "energy_stored_J"),
                            f.attr_double("/", "energy_anvil_loss_J"));
  sim.set_gauge({f.attr_double("/", "gauge_dz_m"), f.attr_double("/", "gauge_dd_m")});
  sim.refresh();
}

}  // namespace annsph::io
