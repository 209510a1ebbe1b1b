#include "face_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace annsph::measure {

FaceCheck check_face(std::span<const double> z, const std::vector<ProfileRow>& profile, const Diameters& face, double h,
                     double D0) {
  FaceCheck c;
  c.face_caliper = face.caliper;
  if (z.empty() || profile.empty()) return c;
  c.checked = true;
  c.lowest_particle_z = *std::min_element(z.begin(), z.end());
  const auto low = std::min_element(profile.begin(), profile.end(), [](const auto& a, const auto& b) { return a.z < b.z; });
  const auto wide = std::max_element(profile.begin(), profile.end(),
                                     [](const auto& a, const auto& b) { return a.d.caliper < b.d.caliper; });
  c.lowest_plane_z = low->z;
  c.widest_diameter = wide->d.caliper;
  c.widest_z = wide->z;
  c.lifted = c.lowest_plane_z - c.lowest_particle_z > kLiftLimit * h;
  // a face of one particle (caliper 0) has no width to compare; its lift is what shows
  c.flanged = c.face_caliper > 0 && c.widest_diameter > kFlangeLimit * c.face_caliper;
  const double z_above = c.lowest_plane_z + kFlareHeight * D0;
  const auto above = std::min_element(profile.begin(), profile.end(), [z_above](const auto& a, const auto& b) {
    return std::fabs(a.z - z_above) < std::fabs(b.z - z_above);
  });
  c.above_diameter = above->d.caliper;
  c.above_z = above->z;
  c.flared = c.above_diameter > 0 && c.face_caliper > kFlareLimit * c.above_diameter;
  return c;
}

std::string FaceCheck::problem() const {
  char b[400];
  std::string s;
  if (!checked) return "not checked: no particles or no profile";
  if (lifted) {
    std::snprintf(b, sizeof b, "the lowest lattice plane's mean height is %.3g mm above the lowest particle (the face has lifted off)",
                  (lowest_plane_z - lowest_particle_z) * 1e3);
    s = b;
  }
  if (flanged) {
    std::snprintf(b, sizeof b, "%sa plane at z = %.3g mm is %.3g mm across, %.0f %% wider than the face (a flange)",
                  s.empty() ? "" : "; ", widest_z * 1e3, widest_diameter * 1e3, 100 * (widest_diameter / face_caliper - 1));
    s += b;
  }
  if (flared) {
    std::snprintf(b, sizeof b, "%sthe face is %.3g mm across, %.2f times the plane %.3g mm above it (a disc on a narrower rod: the face has jetted)",
                  s.empty() ? "" : "; ", face_caliper * 1e3, face_caliper / above_diameter, (above_z - lowest_plane_z) * 1e3);
    s += b;
  }
  return s;
}

}  // namespace annsph::measure
