#pragma once
// One Taylor shot: state, the step, diagnostics. No I/O here (io/ writes what this exposes).
#include <memory>
#include <optional>
#include <string>

#include "../material/eos/solver_eos.hpp"
#include "../material/material.hpp"
#include "../parallel/comm.hpp"
#include "../parallel/halo.hpp"
#include "../scene/scene.hpp"
#include "../sph/neighbour_list.hpp"
#include "../sph/particles.hpp"
#include "../sph/rod_geometry.hpp"

namespace annsph::run {

struct PhaseTimes {  // wall seconds
  double neighbours = 0, eos = 0, sph = 0, material = 0, integrate = 0, output = 0;
};

struct Failure {  // why the run stopped early
  long step;
  std::size_t particle;
  std::string quantity, detail;
};

// Energy budget of the rod (J). Nothing leaves it but the kinetic energy the anvil constraint
// removes from particles that reach it; total() - initial total is the integration error.
struct EnergyBudget {
  double kinetic = 0, internal = 0, elastic = 0;  // elastic: deviatoric, sum m S:(u - w) / (2 rho)
  double stored = 0;      // plastic work not turned into heat (Material::heat_fraction)
  double anvil_loss = 0;  // kinetic energy removed by the anvil constraint
  double total() const { return kinetic + internal + elastic + stored + anvil_loss; }
};

struct Diagnostics {
  double kinetic = 0, internal = 0;  // J
  double max_von_mises = 0, max_temperature = 0, min_density = 0;
};

// With more than one rank (parallel/comm.hpp) each rank advances a slab of the rod and mirrors its
// halo; every decision (step size, neighbour rebuilds, stops, failures) is reduced exactly, so the
// trajectory is the same bit for bit on any rank and thread count. Members marked "collective" must
// be called by every rank; diagnostics() and the gauge read every particle and need sync_state() first.
class Simulation {
 public:
  explicit Simulation(scene::Scene s, parallel::Comm comm = {});
  const parallel::Comm& comm() const { return comm_; }
  // collective: every rank gets the current state of every particle (for outputs and checkpoints)
  void sync_state();
  // collective: hands the particles to the ranks as given, at any step (the trajectory does not change)
  void repartition(const std::vector<parallel::Range>& ranges);
  const std::vector<parallel::Range>& partition() const { return ranges_; }
  const scene::Scene& scene() const { return scene_; }
  sph::Particles& particles() { return p_; }
  const sph::Particles& particles() const { return p_; }
  material::Material& material() { return *material_; }
  const sph::RodGauge& gauge() const { return gauge_; }
  void set_gauge(const sph::RodGauge& g) { gauge_ = g; }

  // Advances one step; returns a Failure if the new state is bad (the caller keeps the last checkpoint).
  std::optional<Failure> step();
  double time() const { return t_; }
  long steps() const { return steps_; }
  double last_dt() const { return dt_; }
  void set_time(double t, long steps) { t_ = t, steps_ = steps; }
  // the leapfrog kick spans the previous and the current step: a restart needs the previous one
  void set_last_dt(double dt) { dt_prev_ = dt_ = dt; }
  double initial_kinetic() const { return ke0_; }
  void set_initial_kinetic(double k) { ke0_ = k; }
  Diagnostics diagnostics() const;   // all particles: after sync_state()
  EnergyBudget energy_budget() const;  // collective
  double max_temperature() const;      // collective
  double initial_energy() const { return e0_; }
  // restart: the accumulated terms of the budget
  void set_energy_accounts(double e0, double stored, double anvil) { e0_ = e0, stored_ = stored, anvil_loss_ = anvil; }
  double kinetic_energy() const;  // J, collective
  const PhaseTimes& phase_times() const { return times_; }
  long eos_out_of_range() const { return eos_outside_; }
  long plastic_substeps() const { return substeps_; }
  long neighbour_builds() const { return nl_.builds(); }
  double peak_face_strain_rate() const { return peak_face_rate_; }
  bool rod_at_rest() const;     // collective
  bool rod_left_anvil() const;  // collective
  void refresh();  // collective: EOS and neighbours after a restart (list rebuilt at its stored build positions)
  const sph::NeighbourList& neighbours() const { return nl_; }
  // per-particle gradient correction the next force pass uses (checkpointed)
  sph::Tensor& gradient_correction() { return rates_.A; }
  sph::Vec3Field& restart_build_positions() { return restart_x_build_; }

 private:
  std::optional<Failure> check_state() const;
  std::optional<Failure> agree(std::optional<Failure> local) const;  // the first failure over all ranks
  std::vector<sph::Field*> force_fields();
  void exchange(std::vector<sph::Field*> fields);
  void build_neighbours(sph::Vec3Field& x);
  void update_neighbours();
  void balance();
  void hand_over(const std::vector<parallel::Range>& ranges);
  bool synced_ = false;  // every rank holds the whole current state (sync_state)
  double busy_ = 0;  // this rank's seconds of work (MPI time excluded) since the last balance
  long balanced_at_ = 0;
  material::StepStats euler_step();
  material::StepStats leapfrog_step();
  void record_face_rate();
  scene::Scene scene_;
  parallel::Comm comm_;
  std::vector<parallel::Range> ranges_;
  parallel::Halo halo_;
  sph::Particles p_;
  sph::Rates rates_;
  sph::NeighbourList nl_;
  sph::Vec3Field restart_x_build_;
  std::unique_ptr<material::Material> material_;
  std::unique_ptr<material::SolverEos> eos_;
  eos::RangePolicy policy_;
  sph::RodGauge gauge_;
  double t_ = 0, dt_ = 0, dt_prev_ = 0, ke0_ = 0, peak_face_rate_ = 0;
  long steps_ = 0, eos_outside_ = 0, substeps_ = 0;
  double z_wall_ = 0;
  double e0_ = 0, stored_ = 0, anvil_loss_ = 0;  // J
  void account_stored_work(double dt);
  PhaseTimes times_;
};

}  // namespace annsph::run
