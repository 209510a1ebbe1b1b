#include "simulation.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <sstream>

#include "../material/eos/eos_config.hpp"
#include "../material/material_config.hpp"
#include "../material/tensor3.hpp"
#include "../sph/bulk_viscosity.hpp"
#include "../sph/kernel_normalisation.hpp"
#include "../sph/rates.hpp"
#include "../sph/total_lagrangian.hpp"
#include "../sph/viscosity_reconstruction.hpp"

namespace annsph::run {
Simulation::Simulation(scene::Scene s, parallel::Comm comm)
    : scene_(std::move(s)), comm_(comm), nl_(scene_.skin_fraction * scene_.spacing) {
  eos_ = material::make_solver_eos(scene_.eos, scene_.T0);
  material_ = material::make_material(scene_.material);
  integrator_ = make_integrator(scene_.integrator, scene_.total_lagrangian);
  // each rank places its own slab only, with the ids and coordinates of the whole rod (the halo
  // joins at the list build)
  const sph::RodLattice lattice(scene_.length, scene_.diameter, scene_.spacing);
  ranges_ = partitioner_->initial(lattice.total(), comm_.size());
  lattice.place(p_, ranges_[comm_.rank()].first, ranges_[comm_.rank()].last);
  stats_placed_ = p_.n;
  p_.kernel_scale =
      scene_.kernel_normalisation == sph::KernelNormalisation::lattice ? 1.0 / sph::bcc_gradient_normalisation() : 1.0;
  const material::InitialState init = eos_->zero_pressure_state(scene_.T0);  // P = 0 at T0
  p_.mass = init.rho * std::pow(scene_.spacing, 3) / 2;
  std::fill(p_.rho.begin(), p_.rho.end(), init.rho);
  std::fill(p_.E.begin(), p_.E.end(), init.E);
  std::fill(p_.v[2].begin(), p_.v[2].end(), -scene_.impact_velocity);
  p_.av_alpha = scene_.av_alpha, p_.av_beta = scene_.av_beta;
  p_.mirror_anvil = scene_.anvil_mirror;
  if (scene_.bulk_viscosity.on()) p_.q.assign(p_.n, 0.0);  // the rod starts in rigid motion: no compression
  p_.av_reconstruct = scene_.av_reconstruct;
  p_.hourglass = scene_.hourglass;
  p_.hourglass_viscous = scene_.hourglass_viscous;
  if (scene_.total_lagrangian) p_.stretch.assign(p_.n, 1.0);  // the reference configuration
  if (p_.av_reconstruct)
    for (auto& d : p_.strain_rate) d.assign(p_.n, 0.0);  // rigid motion
  anvil_.z_wall = scene_.anvil_standoff * scene_.spacing;  // default h/4: half a plane spacing above the anvil face
  anvil_.stick = scene_.anvil_stick;
  anvil_.hold = scene_.anvil_hold;
  rates_.resize(p_.n, scene_.gradient_correction != sph::Correction::none);
  material_->initialise(p_, scene_.orientation_seed);
  stats_.eos_out_of_range += eos_->evaluate(p_);
  gauge_ = sph::RodGauge::calibrate(p_, scene_.length, scene_.diameter, reduce_min(), reduce_max());
  energy_.initial_kinetic = diagnostics().kinetic;
  energy_.initial_total = energy_budget().total();
  build_neighbours(p_.x);
  exchange(force_fields());
  // the first force pass needs the correction of the initial geometry
  sph::compute_kinematics(p_, nl_, scene_.gradient_correction, 0.0, rates_);
}

RunState Simulation::run_state() {
  return {clock_, energy_, stats_, gauge_, rates_.A, nl_.build_positions()};
}

void Simulation::restore(RunState s) {
  clock_ = s.clock;
  energy_ = s.energy;
  gauge_ = s.gauge;
  if (s.gradient_correction[0].size() == p_.n && scene_.gradient_correction != sph::Correction::none)
    rates_.A = std::move(s.gradient_correction);
  whole_at_ = -1;
  if (!s.eos_state) eos_->evaluate(p_);  // an older checkpoint: for the owned particles only
  if (s.build_positions[0].size() == p_.n) {
    nl_.build_positions() = std::move(s.build_positions);  // stored with the particles from here on
    build_neighbours(nl_.build_positions());
  } else {
    build_neighbours(p_.x);  // state without build positions: same physics, round-off differs
  }
  stats_ = s.stats;             // the rebuild reconstructs the stored list: not a build of the run
}

// Collective; the sums exact (Comm::sum of ExactSum), the same on any rank and thread count.
Diagnostics Simulation::diagnostics() const {
  Diagnostics d;
  d.min_density = 1e300;
  parallel::ExactSum acc[2];  // kinetic, internal
  for (std::size_t i = p_.first; i < p_.last; ++i) {
    const double v2 = p_.v[0][i] * p_.v[0][i] + p_.v[1][i] * p_.v[1][i] + p_.v[2][i] * p_.v[2][i];
    acc[0].add(0.5 * p_.mass * v2);
    acc[1].add(p_.mass * p_.E[i]);
  }
  comm_.sum(acc);
  d.kinetic = acc[0].value(), d.internal = acc[1].value();
  for (std::size_t i = p_.first; i < p_.last; ++i) {
    double S[9];
    for (int k = 0; k < 9; ++k) S[k] = p_.S[k][i];
    d.max_von_mises = std::max(d.max_von_mises, material::von_mises(S));
    d.max_temperature = std::max(d.max_temperature, p_.T[i]);
    d.min_density = std::min(d.min_density, p_.rho[i]);
  }
  d.max_von_mises = comm_.max(d.max_von_mises);
  d.max_temperature = comm_.max(d.max_temperature);
  d.min_density = comm_.min(d.min_density);
  return d;
}

sph::RodGauge::Reduce Simulation::reduce_min() const {
  if (comm_.serial()) return {};
  return [this](double v) { return comm_.min(v); };
}
sph::RodGauge::Reduce Simulation::reduce_max() const {
  if (comm_.serial()) return {};
  return [this](double v) { return comm_.max(v); };
}
double Simulation::rod_length() const { return gauge_.length(p_, reduce_min(), reduce_max()); }
double Simulation::face_diameter() const { return gauge_.face_diameter(p_, reduce_min(), reduce_max()); }

// The sums below are exact and rounded once (Comm::sum of ExactSum, docs/model.md §6.8), so the
// energies, and the stop decision taken on the kinetic energy, are the same bit for bit on any rank
// and thread count, whatever order the particles are added in.
EnergyBudget Simulation::energy_budget() const {
  EnergyBudget b;
  parallel::ExactSum acc[3];  // internal, elastic, kinetic (as kinetic_energy(), in the same collective)
  for (std::size_t i = p_.first; i < p_.last; ++i) {
    acc[0].add(p_.E[i]);
    acc[2].add(p_.v[0][i] * p_.v[0][i] + p_.v[1][i] * p_.v[1][i] + p_.v[2][i] * p_.v[2][i]);
    if (p_.S[0].empty()) continue;
    double s = 0;
    for (int k = 0; k < 9; ++k) s += p_.S[k][i] * (p_.u[k][i] - p_.w[k][i]);
    acc[1].add(s / (2 * p_.rho[i]));
  }
  comm_.sum(acc);
  b.kinetic = 0.5 * p_.mass * acc[2].value();
  b.internal = p_.mass * acc[0].value();
  b.elastic = p_.mass * acc[1].value();
  b.stored = energy_.stored;
  b.anvil_loss = energy_.anvil_loss;
  return b;
}

// Both sums of a step in one collective. The stored share of the plastic work is tracked for a heat
// fraction strictly between 0 and 1 (1: all heat, nothing stored; 0 or below: not tracked).
void Simulation::account_step_energies(double dt) {
  const double hf = material_->heat_fraction();
  const bool stored = hf > 0 && hf < 1;
  parallel::ExactSum acc[2];  // v^2 the anvil took, plastic work rate
  for (std::size_t i = p_.first; i < p_.last; ++i) acc[0].add(rates_.anvil_v2[i]);
  if (stored)
    for (std::size_t i = p_.first; i < p_.last; ++i) acc[1].add(p_.wdot_work[i]);
  comm_.sum(std::span(acc, stored ? 2 : 1));
  energy_.anvil_loss += 0.5 * p_.mass * acc[0].value();
  if (stored) energy_.stored += p_.mass * acc[1].value() * (1 / hf - 1) * dt;
}

double Simulation::kinetic_energy() const {
  parallel::ExactSum acc[1];
  for (std::size_t i = p_.first; i < p_.last; ++i)
    acc[0].add(p_.v[0][i] * p_.v[0][i] + p_.v[1][i] * p_.v[1][i] + p_.v[2][i] * p_.v[2][i]);
  comm_.sum(acc);
  return 0.5 * p_.mass * acc[0].value();
}

double Simulation::max_temperature() const {
  double t = 0;
  for (std::size_t i = p_.first; i < p_.last; ++i) t = std::max(t, p_.T[i]);
  return comm_.max(t);
}

// checked every step: only the kinetic energy, not the full diagnostics
bool Simulation::rod_at_rest() const {
  return kinetic_energy() < scene_.stop_kinetic_fraction * energy_.initial_kinetic;
}

bool Simulation::rod_touches_anvil() const {
  double zmin = 1e300;
  for (std::size_t i = p_.first; i < p_.last; ++i) zmin = std::min(zmin, p_.x[2][i]);
  return comm_.min(zmin) < anvil_.z_wall + 0.05 * scene_.spacing;
}

bool Simulation::rod_left_anvil() const {
  bool falling = false;
  for (std::size_t i = p_.first; i < p_.last; ++i) falling |= p_.v[2][i] < 0;
  if (rod_touches_anvil()) return false;
  if (comm_.any(falling)) return false;
  return clock_.steps > 0;
}

std::optional<Failure> Simulation::check_state() const {
  const double rho_floor = 0.2 * p_.mass * 2 / std::pow(scene_.spacing, 3);
  const double far = 20 * std::max(scene_.length, scene_.diameter);
  for (std::size_t i = p_.first; i < p_.last; ++i) {
    auto bad = [&](const char* q, double v) {
      std::ostringstream s;
      s << q << " = " << v;
      return Failure{clock_.steps, i, q, s.str()};
    };
    if (!std::isfinite(p_.rho[i])) return bad("density", p_.rho[i]);
    if (p_.rho[i] < rho_floor) return bad("density", p_.rho[i]);
    if (!std::isfinite(p_.E[i])) return bad("specific energy", p_.E[i]);
    if (!std::isfinite(p_.P[i])) return bad("pressure", p_.P[i]);
    for (int d = 0; d < 3; ++d) {
      if (!std::isfinite(p_.v[d][i])) return bad("velocity", p_.v[d][i]);
      if (!std::isfinite(p_.x[d][i]) || std::fabs(p_.x[d][i]) > far) return bad("position", p_.x[d][i]);
    }
    if (p_.x[2][i] < anvil_.z_wall - 1e-12) return bad("height above the anvil", p_.x[2][i]);
  }
  return std::nullopt;
}

std::optional<Failure> Simulation::check_eos_box() const {
  const std::optional<std::size_t> i = eos_->first_outside(p_);
  if (!i) return std::nullopt;
  std::ostringstream s;
  s << "EOS queried outside its training box: rho = " << p_.rho[*i] << " kg/m^3, E = " << p_.E[*i] << " J/kg";
  return Failure{clock_.steps, *i, "EOS state", s.str()};
}

double Simulation::stable_dt() const {
  double cmax = 0;
  if (scene_.total_lagrangian) {
    cmax = sph::tl_max_wave_rate(p_);  // (38) on the deformed spacing (model.md §6.10)
  } else {
    for (std::size_t i = p_.first; i < p_.last; ++i) cmax = std::max(cmax, p_.c[i]);
  }
  return scene_.cfl * p_.h / comm_.max(cmax);  // (38)
}

StepContext Simulation::step_context() {
  return {p_, rates_, nl_, *material_, scene_.gradient_correction, anvil_,
          [this](const std::vector<sph::Field*>& f) { exchange(f); }, force_fields(), times_};
}

std::optional<Failure> Simulation::step() {
  whole_at_ = -1;
  {
    PhaseTimer t(times_.neighbours);
    update_neighbours();
  }
  long outside = 0;
  {
    PhaseTimer t(times_.eos);
    outside = comm_.sum(eos_->evaluate(p_));
    stats_.eos_out_of_range += outside;
  }
  if (outside && eos_->outside_is_error())
    if (auto f = agree(check_eos_box())) return f;
  const double dt = stable_dt();
  StepContext c = step_context();
  StepResult r = integrator_->advance(c, dt, clock_.last_dt, clock_.steps);
  {
    PhaseTimer t(times_.integrate);
    account_step_energies(dt);
    record_face_rate();
    // from the divergence the step's kinematic pass found, for the next step's sums
    if (!p_.q.empty()) sph::bulk_viscous_pressure(p_, rates_.L, scene_.bulk_viscosity, p_.q);
    if (p_.av_reconstruct) sph::store_strain_rate(p_, rates_.L, p_.strain_rate);
  }
  material::StepStats& ms = r.material;
  substeps_since_balance_ += ms.substeps, ++steps_since_balance_;
  ms.substeps = comm_.sum(ms.substeps);
  ms.unconverged = comm_.sum(ms.unconverged);
  stats_.plastic_substeps += ms.substeps;
  clock_.last_dt = dt;
  clock_.time += dt;
  ++clock_.steps;
  if (ms.unconverged) {
    return Failure{clock_.steps, 0, "plasticity sub-steps",
                   std::to_string(ms.unconverged) + " particles hit the sub-step cap (max_substeps)"};
  }
  std::optional<Failure> f = agree(check_state());
  if (!f) record_peaks();
  if (!f) record_free_flight(dt);
  return f;
}

// model.md §9, "unloaded": the free rod vibrates about its unloaded length; its mean over one period of
// the fundamental longitudinal mode, 2 L / c, is that length. c is the bulk sound speed sqrt(K / rho)
// (its largest value, an exact reduction), within 3 % of the bar speed sqrt(E / rho) for Poisson
// ratios near 1/3 (copper 0.34: 2 %); the overtones, of periods T/3, T/5, ..., average out too.
void Simulation::record_free_flight(double dt) {
  if (scene_.final_state != scene::FinalState::unloaded) return;
  if (stats_.free_since >= 0 && rod_touches_anvil()) {  // back on the anvil: not free, the window starts again
    stats_.free_since = stats_.free_until = -1;
    stats_.free_length_integral = stats_.free_length_time = 0;
  }
  if (stats_.free_since < 0) {
    if (clock_.steps <= 10 || !rod_left_anvil()) return;
    double cmax = 0;
    for (std::size_t i = p_.first; i < p_.last; ++i) cmax = std::max(cmax, p_.c[i]);
    stats_.free_since = clock_.time;
    stats_.free_until = clock_.time + 2 * rod_length() / comm_.max(cmax);
    return;
  }
  if (clock_.time - dt < stats_.free_until) {
    stats_.free_length_integral += rod_length() * dt;
    stats_.free_length_time += dt;
  }
}

void Simulation::record_face_rate() {
  const double zw = anvil_.z_wall;
  double face_rate = 0;
#pragma omp parallel for schedule(static) reduction(max : face_rate)
  for (std::size_t i = p_.first; i < p_.last; ++i) {
    if (p_.x[2][i] < zw + 0.5 * p_.h) {  // radial strain rate at the impact face, d v_r / d r ~ (L_xx + L_yy)/2
      face_rate = std::max(face_rate, 0.5 * (rates_.L[0][i] + rates_.L[4][i]));
    }
  }
  stats_.peak_face_strain_rate = std::max(stats_.peak_face_strain_rate, comm_.max(face_rate));
}

void Simulation::record_peaks() {
  if (clock_.steps % RunStats::kPeakSampleSteps == 0)
    stats_.peak_temperature = std::max(stats_.peak_temperature, max_temperature());
}

}  // namespace annsph::run
