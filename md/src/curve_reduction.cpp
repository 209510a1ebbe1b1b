#include "curve_reduction.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace annsph::md {

std::vector<double> bulk_modulus_least_squares(const std::vector<double>& rho, const std::vector<double>& P,
                                               int npoints) {
  const long n = static_cast<long>(rho.size());
  if (static_cast<long>(P.size()) != n) throw std::invalid_argument("rho and P differ in length");
  std::vector<double> K(n, 0.0);
  if (n < 2) return K;
  const long w = std::min<long>(npoints, n);
  for (long i = 0; i < n; ++i) {
    // the w nearest points along the curve: a window centred on i, shifted at the ends
    long lo = std::clamp<long>(i - w / 2, 0, n - w);
    // centred sums: ln rho varies by ~1e-3 over a window, so raw normal equations cancel
    double mx = 0, my = 0;
    for (long k = lo; k < lo + w; ++k) mx += std::log(rho[k]), my += P[k];
    mx /= w, my /= w;
    double sxx = 0, sxy = 0;
    for (long k = lo; k < lo + w; ++k) {
      const double dx = std::log(rho[k]) - mx;
      sxx += dx * dx, sxy += dx * (P[k] - my);
    }
    K[i] = sxx > 0 ? sxy / sxx : 0.0;
  }
  return K;
}

long cavitation_cut(const std::vector<double>& P, const CavitationRule& rule) {
  long imin = 0;
  for (long k = 0; k < static_cast<long>(P.size()); ++k) {
    if (rule.released(P[imin], P[k])) return imin;
    if (P[k] < P[imin]) imin = k;
  }
  return static_cast<long>(P.size());
}

}  // namespace annsph::md
