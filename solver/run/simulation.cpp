#include "simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "../material/dislocation/dislocation_material.hpp"
#include "../material/elastic.hpp"
#include "../material/j2.hpp"
#include "../material/tensor3.hpp"
#include "../sph/kernel_normalisation.hpp"
#include "../sph/rates.hpp"

namespace annsph::run {
namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

Simulation::Simulation(scene::Scene s, parallel::Comm comm)
    : scene_(std::move(s)), comm_(comm), nl_(scene_.skin_fraction * scene_.spacing) {
  if (scene_.eos == "ann") {
    policy_ = eos::parse_range_policy(scene_.eos_policy);
    // the kernel never throws inside a parallel loop: out-of-range states are counted and the
    // "error" policy acts on the count after the call
    auto e = eos::AnnEos::load(scene_.eos_file, policy_ == eos::RangePolicy::Clamp ? eos::RangePolicy::Clamp
                                                                                 : eos::RangePolicy::Warn);
    eos_ = std::make_unique<material::AnnSolverEos>(std::move(e));
  } else {
    policy_ = eos::RangePolicy::Warn;
    eos_ = std::make_unique<material::LinearEos>(scene_.linear_rho0, scene_.linear_K0, scene_.linear_cv, scene_.T0);
  }
  if (scene_.material == "dislocation") material_ = std::make_unique<material::DislocationMaterial>(scene_.dislocation);
  else if (scene_.material == "j2") material_ = std::make_unique<material::J2>(scene_.j2);
  else material_ = std::make_unique<material::Elastic>(scene_.poisson);

  sph::place_rod(p_, scene_.length, scene_.diameter, scene_.spacing);  // every rank places all, identically
  ranges_ = parallel::block_partition(p_.n, comm_.size());
  p_.first = ranges_[comm_.rank()].first;
  p_.last = ranges_[comm_.rank()].last;
  p_.kernel_scale = scene_.kernel_normalisation ? 1.0 / sph::bcc_gradient_normalisation() : 1.0;
  const material::InitialState init = eos_->zero_pressure_state(scene_.T0);  // P = 0 at T0
  p_.mass = init.rho * std::pow(scene_.spacing, 3) / 2;
  std::fill(p_.rho.begin(), p_.rho.end(), init.rho);
  std::fill(p_.E.begin(), p_.E.end(), init.E);
  std::fill(p_.v[2].begin(), p_.v[2].end(), -scene_.impact_velocity);
  z_wall_ = scene_.spacing / 4;  // particle centres stay half a plane spacing above the anvil
  rates_.resize(p_.n);
  material_->initialise(p_, scene_.orientation_seed);
  eos_outside_ += eos_->evaluate(p_);
  gauge_ = sph::RodGauge::calibrate(p_, scene_.length, scene_.diameter);
  ke0_ = diagnostics().kinetic;  // every rank holds the whole initial state
  e0_ = energy_budget().total();
  build_neighbours(p_.x);
  exchange(force_fields());
  // the first force pass needs the correction of the initial geometry
  sph::compute_kinematics(p_, nl_, scene_.gradient_correction, 0.0, rates_);
}

void Simulation::refresh() {
  synced_ = false;  // a checkpoint was just read; P and T are evaluated for the owned particles only
  eos_->evaluate(p_);
  if (restart_x_build_[0].size() == p_.n) build_neighbours(restart_x_build_);
  else build_neighbours(p_.x);  // checkpoint without build positions: same physics, round-off differs
  restart_x_build_ = {};
}

Diagnostics Simulation::diagnostics() const {
  Diagnostics d;  // every particle: after sync_state() on more than one rank
  d.min_density = 1e300;
  for (std::size_t i = 0; i < p_.n; ++i) {
    const double v2 = p_.v[0][i] * p_.v[0][i] + p_.v[1][i] * p_.v[1][i] + p_.v[2][i] * p_.v[2][i];
    d.kinetic += 0.5 * p_.mass * v2;
    d.internal += p_.mass * p_.E[i];
    double S[9];
    for (int k = 0; k < 9; ++k) S[k] = p_.S[k][i];
    d.max_von_mises = std::max(d.max_von_mises, material::von_mises(S));
    d.max_temperature = std::max(d.max_temperature, p_.T[i]);
    d.min_density = std::min(d.min_density, p_.rho[i]);
  }
  return d;
}

EnergyBudget Simulation::energy_budget() const {
  EnergyBudget b;
  double el = 0, ie = 0;
#pragma omp parallel for schedule(static) reduction(+ : el, ie)
  for (std::size_t i = p_.first; i < p_.last; ++i) {
    ie += p_.E[i];
    if (p_.S[0].empty()) continue;
    double s = 0;
    for (int k = 0; k < 9; ++k) s += p_.S[k][i] * (p_.u[k][i] - p_.w[k][i]);
    el += s / (2 * p_.rho[i]);
  }
  b.kinetic = kinetic_energy();
  b.internal = p_.mass * comm_.sum(ie);
  b.elastic = p_.mass * comm_.sum(el);
  b.stored = stored_;
  b.anvil_loss = anvil_loss_;
  return b;
}

void Simulation::account_stored_work(double dt) {
  const double hf = material_->heat_fraction();
  if (hf <= 0 || hf >= 1) return;  // all heat (nothing stored), or not tracked
  double s = 0;
#pragma omp parallel for schedule(static) reduction(+ : s)
  for (std::size_t i = p_.first; i < p_.last; ++i) s += p_.wdot_work[i];
  stored_ += p_.mass * comm_.sum(s) * (1 / hf - 1) * dt;
}

double Simulation::kinetic_energy() const {
  double k = 0;
  for (std::size_t i = p_.first; i < p_.last; ++i)
    k += p_.v[0][i] * p_.v[0][i] + p_.v[1][i] * p_.v[1][i] + p_.v[2][i] * p_.v[2][i];
  return 0.5 * p_.mass * comm_.sum(k);
}

double Simulation::max_temperature() const {
  double t = 0;
  for (std::size_t i = p_.first; i < p_.last; ++i) t = std::max(t, p_.T[i]);
  return comm_.max(t);
}

// checked every step: only the kinetic energy, not the full diagnostics
bool Simulation::rod_at_rest() const { return kinetic_energy() < scene_.stop_kinetic_fraction * ke0_; }

bool Simulation::rod_left_anvil() const {
  double zmin = 1e300;
  bool falling = false;
  for (std::size_t i = p_.first; i < p_.last; ++i) zmin = std::min(zmin, p_.x[2][i]), falling |= p_.v[2][i] < 0;
  if (comm_.min(zmin) < z_wall_ + 0.05 * scene_.spacing) return false;
  if (comm_.any(falling)) return false;
  return steps_ > 0;
}

std::optional<Failure> Simulation::check_state() const {
  const double rho_floor = 0.2 * p_.mass * 2 / std::pow(scene_.spacing, 3);
  const double far = 20 * std::max(scene_.length, scene_.diameter);
  for (std::size_t i = p_.first; i < p_.last; ++i) {
    auto bad = [&](const char* q, double v) {
      std::ostringstream s;
      s << q << " = " << v;
      return Failure{steps_, i, q, s.str()};
    };
    if (!std::isfinite(p_.rho[i])) return bad("density", p_.rho[i]);
    if (p_.rho[i] < rho_floor) return bad("density", p_.rho[i]);
    if (!std::isfinite(p_.E[i])) return bad("specific energy", p_.E[i]);
    if (!std::isfinite(p_.P[i])) return bad("pressure", p_.P[i]);
    for (int d = 0; d < 3; ++d) {
      if (!std::isfinite(p_.v[d][i])) return bad("velocity", p_.v[d][i]);
      if (!std::isfinite(p_.x[d][i]) || std::fabs(p_.x[d][i]) > far) return bad("position", p_.x[d][i]);
    }
    if (p_.x[2][i] < z_wall_ - 1e-12) return bad("height above the anvil", p_.x[2][i]);
  }
  return std::nullopt;
}

std::optional<Failure> Simulation::step() {
  synced_ = false;
  const auto step0 = Clock::now();
  const double mpi0 = comm_.seconds_in_mpi();
  struct Busy {  // this rank's work in the step, for balance()
    Simulation& s;
    Clock::time_point t0;
    double mpi0;
    ~Busy() { s.busy_ += since(t0) - (s.comm_.seconds_in_mpi() - mpi0); }
  } busy{*this, step0, mpi0};
  auto t0 = Clock::now();
  update_neighbours();
  times_.neighbours += since(t0);

  t0 = Clock::now();
  const long outside = comm_.sum(eos_->evaluate(p_));
  eos_outside_ += outside;
  times_.eos += since(t0);
  if (outside && scene_.eos_policy == "error") {
    const auto& box = dynamic_cast<material::AnnSolverEos&>(*eos_).eos();
    std::optional<Failure> f;
    for (std::size_t i = p_.first; i < p_.last && !f; ++i)
      if (!box.inside(p_.rho[i], p_.E[i])) {
        std::ostringstream s;
        s << "EOS queried outside its training box: rho = " << p_.rho[i] << " kg/m^3, E = " << p_.E[i] << " J/kg";
        f = Failure{steps_, i, "EOS state", s.str()};
      }
    if ((f = agree(f))) return f;
  }
  double cmax = 0;
  for (std::size_t i = p_.first; i < p_.last; ++i) cmax = std::max(cmax, p_.c[i]);
  dt_ = scene_.cfl * p_.h / comm_.max(cmax);  // (38)

  material::StepStats ms = scene_.integrator == "leapfrog" ? leapfrog_step() : euler_step();
  ms.substeps = comm_.sum(ms.substeps);
  ms.unconverged = comm_.sum(ms.unconverged);
  substeps_ += ms.substeps;
  dt_prev_ = dt_;
  t_ += dt_;
  ++steps_;
  if (ms.unconverged) {
    return Failure{steps_, 0, "plasticity sub-steps",
                   std::to_string(ms.unconverged) + " particles hit the sub-step cap (max_substeps)"};
  }
  return agree(check_state());
}


// The article's explicit Euler, or the symplectic Euler (positions with the new velocity). Both
// advance stress and density with the velocity of the start of the step, which is why neither is
// stable much beyond CFL 0.2 (the stress-velocity pair is integrated by explicit Euler).
material::StepStats Simulation::euler_step() {
  auto t0 = Clock::now();
  exchange(force_fields());
  sph::compute_rates(p_, nl_, material_->deviatoric(), scene_.gradient_correction, rates_);
  times_.sph += since(t0);

  t0 = Clock::now();
  const material::StepStats ms = material_->update(p_, rates_.L, dt_);
  times_.material += since(t0);

  t0 = Clock::now();
  const bool euler = scene_.integrator == "euler";
  const double zw = z_wall_, dt = dt_;
  account_stored_work(dt);
  double lost = 0;
#pragma omp parallel for schedule(static) reduction(+ : lost)
  for (std::size_t i = p_.first; i < p_.last; ++i) {
    const double vz_arrival = p_.v[2][i];
    for (int d = 0; d < 3; ++d) {
      const double v_old = p_.v[d][i];
      p_.v[d][i] += rates_.dv[d][i] * dt;
      p_.x[d][i] += (euler ? v_old : p_.v[d][i]) * dt;  // explicit Euler (article) or symplectic
    }
    p_.rho[i] += rates_.drho[i] * dt;                    // (32)
    p_.E[i] += (rates_.dE[i] + p_.wdot_work[i]) * dt;    // (36)
    if (p_.x[2][i] < zw) {  // rigid, impenetrable, frictionless anvil
      p_.x[2][i] = zw;
      // the anvil takes the kinetic energy the particle arrived with; what this step's force added
      // was not paid for by any motion
      if (p_.v[2][i] < 0) lost += vz_arrival * vz_arrival, p_.v[2][i] = 0;
    }
  }
  anvil_loss_ += 0.5 * p_.mass * comm_.sum(lost);
  record_face_rate();
  times_.integrate += since(t0);
  return ms;
}

// Central difference (leapfrog): p.v holds the velocity of the half step. Kick with the forces of
// the current state, then evaluate (32), (36), (37) with that new velocity on the mid-step
// geometry and advance density, energy and stress with them, then drift. The stress-velocity
// pair is then integrated like a symplectic oscillator: stable up to CFL ~ 0.5 for the bulk
// wave, at the price of a second pass over the neighbours.
material::StepStats Simulation::leapfrog_step() {
  auto t0 = Clock::now();
  exchange(force_fields());
  sph::compute_forces(p_, nl_, material_->deviatoric(), scene_.gradient_correction, rates_);
  times_.sph += since(t0);

  t0 = Clock::now();
  // v_{n+1/2} = v_{n-1/2} + a_n (dt_{n-1} + dt_n)/2; the first step starts from v_0 (half kick)
  const double dt = dt_, kick = steps_ == 0 ? 0.5 * dt : 0.5 * (dt_prev_ + dt), zw = z_wall_;
  double lost = 0;
#pragma omp parallel for schedule(static) reduction(+ : lost)
  for (std::size_t i = p_.first; i < p_.last; ++i) {
    const double vz_arrival = p_.v[2][i];
    for (int d = 0; d < 3; ++d) p_.v[d][i] += rates_.dv[d][i] * kick;
    // the anvil as a kinematic constraint on the step's velocity: a particle that would cross it
    // lands on it, and the kinematic pass sees the motion that really happens
    const double z_next = p_.x[2][i] + p_.v[2][i] * dt;
    if (z_next < zw) {
      const double v_new = std::min(0.0, (zw - p_.x[2][i]) / dt);
      lost += std::max(0.0, vz_arrival * vz_arrival - v_new * v_new);  // as in euler_step
      p_.v[2][i] = v_new;
    }
  }
  anvil_loss_ += 0.5 * p_.mass * comm_.sum(lost);
  times_.integrate += since(t0);

  t0 = Clock::now();
  exchange({&p_.v[0], &p_.v[1], &p_.v[2]});  // the halo's half-step velocities
  sph::compute_kinematics(p_, nl_, scene_.gradient_correction, 0.5 * dt, rates_);
  times_.sph += since(t0);

  t0 = Clock::now();
  const material::StepStats ms = material_->update(p_, rates_.L, dt);
  times_.material += since(t0);

  t0 = Clock::now();
  account_stored_work(dt);
#pragma omp parallel for schedule(static)
  for (std::size_t i = p_.first; i < p_.last; ++i) {
    for (int d = 0; d < 3; ++d) p_.x[d][i] += p_.v[d][i] * dt;
    p_.rho[i] += rates_.drho[i] * dt;                  // (32)
    p_.E[i] += (rates_.dE[i] + p_.wdot_work[i]) * dt;  // (36)
    if (p_.x[2][i] < zw) p_.x[2][i] = zw;              // round-off only: the kick put it on the anvil
  }
  record_face_rate();
  times_.integrate += since(t0);
  return ms;
}

void Simulation::record_face_rate() {
  const double zw = z_wall_;
  double face_rate = 0;
#pragma omp parallel for schedule(static) reduction(max : face_rate)
  for (std::size_t i = p_.first; i < p_.last; ++i) {
    if (p_.x[2][i] < zw + 0.5 * p_.h) {  // radial strain rate at the impact face, d v_r / d r ~ (L_xx + L_yy)/2
      face_rate = std::max(face_rate, 0.5 * (rates_.L[0][i] + rates_.L[4][i]));
    }
  }
  peak_face_rate_ = std::max(peak_face_rate_, comm_.max(face_rate));
}

}  // namespace annsph::run
