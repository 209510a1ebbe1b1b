#include "face_check.hpp"

#include <algorithm>
#include <cstdio>

namespace annsph::measure {

FaceCheck check_face(std::span<const double> z, const std::vector<ProfileRow>& profile, const Diameters& face, double h) {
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
  return s;
}

}  // namespace annsph::measure
