#pragma once
// One Taylor shot: the particles, the models, and the step. No I/O here (io/ writes what this
// exposes); the time integrators are in integrators/, the run's clock, accounts and statistics in
// run_state.hpp.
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
#include "integrators/integrator.hpp"
#include "phase_times.hpp"
#include "run_state.hpp"

namespace annsph::run {

struct Failure {  // why the run stopped early
  long step;
  std::size_t particle;
  std::string quantity, detail;
};

// Energy budget of the rod (J): the accounts (run_state.hpp) and the current energies;
// total() - initial total is the integration error.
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

// With more than one rank (parallel/comm.hpp) each rank stores and advances a slab of the rod and
// mirrors its halo; every decision (step size, neighbour rebuilds, stops, failures) is reduced
// exactly, every pair sum runs in global-id order and the energy sums are exact, so the trajectory
// and the energies are the same bit for bit on any rank and thread count. Members marked "collective" must be called by every rank.
class Simulation {
 public:
  explicit Simulation(scene::Scene s, parallel::Comm comm = {});
  const parallel::Comm& comm() const { return comm_; }
  // collective: the current state of every particle on `root` (x, v, rho, E, P, T, u, w, S: what
  // the text snapshot and the shape measurement read), in global-id order; other ranks get an empty
  // set. One rank: its own particles, no copy. O(n) memory on root: for outputs at the end.
  const sph::Particles& whole(int root = 0);
  // collective: hands the particles to the ranks as given, at any step (the trajectory does not change)
  void repartition(const std::vector<parallel::Range>& ranges);
  const std::vector<parallel::Range>& partition() const { return ranges_; }
  std::size_t migrated() const { return stats_migrated_; }  // particles this rank received in hand-overs
  std::size_t placed() const { return stats_placed_; }  // particles this rank placed at the start (its slab)
  const scene::Scene& scene() const { return scene_; }
  // This rank's particles (p.first .. p.last owned, p.halo mirrored; local index = global id - p.base).
  sph::Particles& particles() { return p_; }
  const sph::Particles& particles() const { return p_; }
  material::Material& material() { return *material_; }
  const sph::RodGauge& gauge() const { return gauge_; }
  double rod_length() const;     // m, collective (the gauge over every rank's particles)
  double face_diameter() const;  // m, collective

  // collective: advances one step; returns a Failure if the new state is bad (the caller keeps the
  // last checkpoint)
  std::optional<Failure> step();
  double time() const { return clock_.time; }
  long steps() const { return clock_.steps; }
  double last_dt() const { return clock_.last_dt; }
  double initial_kinetic() const { return energy_.initial_kinetic; }
  double initial_energy() const { return energy_.initial_total; }
  const RunStats& stats() const { return stats_; }
  long eos_out_of_range() const { return stats_.eos_out_of_range; }
  std::string eos_evaluation() const { return eos_->evaluation(); }
  long plastic_substeps() const { return stats_.plastic_substeps; }
  long neighbour_builds() const { return stats_.neighbour_builds; }
  double peak_face_strain_rate() const { return stats_.peak_face_strain_rate; }
  Diagnostics diagnostics() const;     // collective
  EnergyBudget energy_budget() const;  // collective
  double max_temperature() const;      // collective
  double kinetic_energy() const;       // J, collective
  const PhaseTimes& phase_times() const { return times_; }
  bool rod_at_rest() const;     // collective
  bool rod_left_anvil() const;  // collective
  bool rod_touches_anvil() const;  // collective: a particle within 0.05 h of the anvil's standoff plane
  // scene final_state "unloaded" (model.md §9): one free period after the rod left the anvil has passed,
  // and the rod's mean length over it (m)
  bool free_period_done() const {
    return stats_.free_since >= 0 && clock_.time >= stats_.free_until && stats_.free_length_time > 0;
  }
  double free_mean_length() const { return stats_.free_length_integral / stats_.free_length_time; }
  const sph::NeighbourList& neighbours() const { return nl_; }
  // Bytes this rank holds per kind of array (allocated capacity), for the memory accounts.
  std::vector<std::pair<std::string, std::size_t>> storage_bytes() const;

  // the run state; its per-particle fields are this rank's stored particles
  RunState run_state();
  // collective: continues from a run state, once the particle fields and the material's internal
  // variables are restored (io/checkpoint.hpp); the list is rebuilt at its stored build positions
  void restore(RunState s);

 private:
  std::optional<Failure> check_state() const;
  std::optional<Failure> check_eos_box() const;
  std::optional<Failure> agree(std::optional<Failure> local) const;  // the first failure over all ranks
  std::vector<sph::Field*> force_fields();
  StepContext step_context();
  void exchange(const std::vector<sph::Field*>& fields);
  void build_neighbours(sph::Vec3Field& x);
  // Stores the global ids [base, base + n) from here on: every per-particle array is cut or
  // widened to them, keeping the values of the ids stored before (new ones: zero).
  void rebase(std::size_t base, std::size_t n);
  std::vector<sph::Field*> stored_fields();  // every per-particle array
  sph::RodGauge::Reduce reduce_min() const;
  sph::RodGauge::Reduce reduce_max() const;
  void update_neighbours();
  void balance();
  void hand_over(const std::vector<parallel::Range>& ranges);
  std::vector<sph::Field*> state_fields();
  void account_step_energies(double dt);  // collective: the anvil's loss and the stored work
  void record_face_rate();
  void record_peaks();
  void record_free_flight(double dt);  // collective
  double stable_dt() const;

  scene::Scene scene_;
  parallel::Comm comm_;
  std::unique_ptr<parallel::Partitioner> partitioner_ = std::make_unique<parallel::SlabPartitioner>();
  std::vector<parallel::Range> ranges_;
  parallel::Halo halo_;
  sph::Particles p_;
  sph::Rates rates_;
  sph::NeighbourList nl_;
  std::unique_ptr<material::Material> material_;
  std::unique_ptr<material::SolverEos> eos_;
  std::unique_ptr<Integrator> integrator_;
  Anvil anvil_;
  sph::RodGauge gauge_;
  RunClock clock_;
  EnergyAccounts energy_;
  RunStats stats_;
  PhaseTimes times_;
  sph::Particles whole_;  // whole(): the gathered state, on the root
  long whole_at_ = -1;    // the step whole_ holds (the state changes only in step())
  long steps_since_balance_ = 0;     // steps of this process since the slabs were last re-cut (or since the start)
  long substeps_since_balance_ = 0;  // this rank's plasticity sub-steps over those steps
  std::size_t stats_migrated_ = 0;
  std::size_t stats_placed_ = 0;
};

}  // namespace annsph::run
