#include "grueneisen_data.hpp"

#include <algorithm>
#include <stdexcept>

#include "curve_smoothing.hpp"

namespace annsph::md {

GrueneisenData grueneisen_from_isotherms(const std::vector<IsothermView>& iso, int npoints, int degree, int stride) {
  if (stride < 1) throw std::invalid_argument("grueneisen: stride must be >= 1");
  GrueneisenData g;
  for (size_t j = 1; j < iso.size(); ++j) {
    const IsothermView& a = iso[j - 1];
    const IsothermView& b = iso[j];
    if (!(b.T_K > a.T_K)) throw std::invalid_argument("grueneisen: isotherms must be sorted by rising temperature");
    if (a.rho->size() < 2 || b.rho->size() < 2) continue;
    const double lo = std::max(a.rho->front(), b.rho->front()), hi = std::min(a.rho->back(), b.rho->back());
    long taken = 0;
    for (double r : *a.rho) {
      if (r <= lo || r >= hi) continue;
      if (taken++ % stride) continue;
      const double Pa = local_polynomial(*a.rho, *a.P, r, npoints, degree);
      const double Ea = local_polynomial(*a.rho, *a.E, r, npoints, degree);
      const double Pb = local_polynomial(*b.rho, *b.P, r, npoints, degree);
      const double Eb = local_polynomial(*b.rho, *b.E, r, npoints, degree);
      if (!(Eb != Ea)) continue;  // no energy difference: Gamma undefined here
      g.rho.push_back(r);
      g.E.push_back(0.5 * (Ea + Eb));
      g.P.push_back(0.5 * (Pa + Pb));
      g.Gamma.push_back((Pb - Pa) / (r * (Eb - Ea)));
      g.T_low.push_back(a.T_K);
      g.T_high.push_back(b.T_K);
    }
  }
  return g;
}

}  // namespace annsph::md
