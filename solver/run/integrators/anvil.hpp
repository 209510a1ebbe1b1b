#pragma once
// The rigid, impenetrable, frictionless anvil: the plane z = z_wall under the particle centres
// (half a plane spacing above the anvil face). One constraint with two forms, one per kind of step:
//  - position form, after an explicit drift: a particle below the plane is put back on it, and a
//    particle still moving down stops; the anvil takes the kinetic energy it arrived with (what the
//    step's force added was not paid for by any motion);
//  - velocity form, before a central-difference drift: the step's velocity of a particle that would
//    cross the plane becomes the one that lands it on the plane, so the kinematic pass sees the motion
//    that really happens; the anvil takes the difference of the kinetic energies.
// Both add the specific kinetic energy taken, times 2 (v^2), to lost.
#include <algorithm>

namespace annsph::run {

struct Anvil {
  double z_wall = 0;  // m

  void land_position(double& z, double& vz, double vz_arrival, double& lost) const {
    if (z < z_wall) {
      z = z_wall;
      if (vz < 0) lost += vz_arrival * vz_arrival, vz = 0;
    }
  }
  void land_velocity(double z, double& vz, double vz_arrival, double dt, double& lost) const {
    const double z_next = z + vz * dt;
    if (z_next < z_wall) {
      const double v_new = std::min(0.0, (z_wall - z) / dt);
      lost += std::max(0.0, vz_arrival * vz_arrival - v_new * v_new);
      vz = v_new;
    }
  }
  // after a drift that land_velocity prepared: round-off only
  void clamp(double& z) const {
    if (z < z_wall) z = z_wall;
  }
};

}  // namespace annsph::run
