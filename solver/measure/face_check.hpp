#pragma once
// Whether the face diameter measures a footprint (model.md §9). The estimators read the lattice
// plane nearest the anvil; when the face's rim jets outwards and lifts off the anvil (without the
// pair viscosity's linear term, bench/results/verify/face_variants.md), that plane is the rod's
// foot under a flange, and a diameter read there can look right on a wrong solution. Two signs,
// from the final profile (footprint.hpp):
//   lifted:  the lowest plane's mean height more than h/8 above the lowest particle
//            (a face flat on the anvil, or level in flight after a rebound, has the two together; a
//            rod tilted in flight reads as lifted, and its face layer is then only part of the face);
//   flanged: a plane wider (mean caliper) than the face by more than 5 %; a Taylor rod's widest
//            section is its face.
#include <span>
#include <string>
#include <vector>

#include "footprint.hpp"

namespace annsph::measure {

inline constexpr double kLiftLimit = 0.125;  // of the particle spacing h
inline constexpr double kFlangeLimit = 1.05;  // widest plane / face, mean caliper

struct FaceCheck {
  double lowest_particle_z = 0;  // m
  double lowest_plane_z = 0;     // m, mean height of the lowest plane
  double widest_diameter = 0;    // m, mean caliper of the widest plane
  double widest_z = 0;           // m, its mean height
  double face_caliper = 0;       // m, the face's mean caliper diameter
  bool checked = false;  // false without particles or profile: nothing was measured
  bool lifted = false, flanged = false;
  bool ok() const { return checked && !lifted && !flanged; }
  // One sentence on what is wrong, empty when ok().
  std::string problem() const;
};

// z: every particle's height; profile: the final profile; face: the face's diameters; h: spacing.
FaceCheck check_face(std::span<const double> z, const std::vector<ProfileRow>& profile, const Diameters& face, double h);

}  // namespace annsph::measure
