#pragma once
// Everything about a run beyond the particle fields and the material's internal variables: the
// clock, the energy accounts, the gauge calibration, the gradient correction the next force pass
// uses, where the neighbour list was built, and the run's statistics. A checkpoint (io/checkpoint.hpp)
// writes and reads it whole, so a restart continues the same trajectory and the same statistics.
#include "../sph/particles.hpp"
#include "../sph/rod_geometry.hpp"

namespace annsph::run {

struct RunClock {
  double time = 0;     // s
  long steps = 0;
  double last_dt = 0;  // s; the leapfrog kick spans the previous and the current step
};

// Energy accounts of the rod (J). Nothing leaves it but the kinetic energy the anvil constraint
// removes; the budget (simulation.hpp) adds the current kinetic, internal and elastic energies.
struct EnergyAccounts {
  double initial_kinetic = 0;
  double initial_total = 0;
  double stored = 0;      // plastic work not turned into heat (Material::heat_fraction)
  double anvil_loss = 0;  // kinetic energy removed by the anvil constraint
};

struct RunStats {
  long eos_out_of_range = 0;          // EOS queries outside the training box, summed over steps
  long plastic_substeps = 0;          // material sub-steps summed over particles and steps
  long neighbour_builds = 0;
  double peak_face_strain_rate = 0;   // 1/s, radial strain rate at the impact face
  double peak_temperature = 0;        // K, sampled every kPeakSampleSteps steps
  // The free rod (scene final_state "unloaded", model.md §9): when it left the anvil (< 0: not yet),
  // when its averaging window of one longitudinal period ends, the integral of its length over the
  // window so far and the time that integral spans.
  double free_since = -1;             // s
  double free_until = -1;             // s
  double free_length_integral = 0;    // m s
  double free_length_time = 0;        // s
  static constexpr long kPeakSampleSteps = 20;
};

struct RunState {
  RunClock clock;
  EnergyAccounts energy;
  RunStats stats;
  sph::RodGauge gauge;
  sph::Tensor gradient_correction;  // per particle, from the last kinematic pass (sph/rates.hpp)
  sph::Vec3Field build_positions;   // m, where the neighbour list was built (empty: build at x)
  bool eos_state = false;           // restored: the particles' P and T (else evaluated at restore)
};

}  // namespace annsph::run
