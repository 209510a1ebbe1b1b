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
//   flared:  the face wider (mean caliper) than the plane D0/4 above it by more than 1.75 times: a thin
//            disc on a barely deformed rod, which is how a face held on the anvil (anvil/separation
//            "none", the mirror) jets, flat, so that it neither lifts nor has a wider plane above it.
//            Measured (model.md §9): Taylor mushrooms 1.02-1.10 (copper shots), 1.18-1.52 (the j2
//            bar, h = 0.8-0.2 mm); jetting faces 1.81-2.90.
#include <span>
#include <string>
#include <vector>

#include "footprint.hpp"

namespace annsph::measure {

inline constexpr double kLiftLimit = 0.125;  // of the particle spacing h
inline constexpr double kFlangeLimit = 1.05;  // widest plane / face, mean caliper
inline constexpr double kFlareLimit = 1.75;   // face / the plane kFlareHeight D0 above it, mean caliper
inline constexpr double kFlareHeight = 0.25;  // of the initial diameter D0

struct FaceCheck {
  double lowest_particle_z = 0;  // m
  double lowest_plane_z = 0;     // m, mean height of the lowest plane
  double widest_diameter = 0;    // m, mean caliper of the widest plane
  double widest_z = 0;           // m, its mean height
  double face_caliper = 0;       // m, the face's mean caliper diameter
  double above_diameter = 0;     // m, mean caliper of the plane nearest kFlareHeight D0 above the lowest plane
  double above_z = 0;            // m, its mean height
  bool checked = false;  // false without particles or profile: nothing was measured
  bool lifted = false, flanged = false, flared = false;
  bool ok() const { return checked && !lifted && !flanged && !flared; }
  // One sentence on what is wrong, empty when ok().
  std::string problem() const;
};

// z: every particle's height; profile: the final profile; face: the face's diameters; h: spacing; D0: the
// rod's initial diameter.
FaceCheck check_face(std::span<const double> z, const std::vector<ProfileRow>& profile, const Diameters& face, double h,
                     double D0);

}  // namespace annsph::measure
