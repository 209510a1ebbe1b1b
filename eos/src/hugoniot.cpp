#include "annsph/eos/hugoniot.hpp"

#include <cmath>

namespace annsph::eos {
namespace {
struct State {
  HugoniotPoint h;
  bool ok = false;
};

// E on the Rayleigh-line energy balance at density rho: the root of
// f(E) = E - E0 - (P(rho,E) + P0)/2 (V0 - V), bracketed outward from E0 and bisected (the net is
// piecewise linear in E, so Newton gains little and bisection never leaves the bracket).
State on_hugoniot(const AnnEos& eos, double rho0, double E0, double P0, double rho) {
  const double dV = 1 / rho0 - 1 / rho;
  auto f = [&](double E) { return E - E0 - 0.5 * (eos.evaluate(rho, E).P + P0) * dV; };
  const double span = eos.E_box().span();
  double lo = E0 - 0.5 * span, hi = E0 + 0.1 * span;
  double flo = f(lo), fhi = f(hi);
  for (int k = 0; k < 40 && fhi < 0; ++k) hi += 0.5 * span, fhi = f(hi);
  State s;
  if (!(flo < 0 && fhi > 0)) return s;
  for (int it = 0; it < 200 && hi - lo > 1e-10 * span; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0 ? lo : hi) = mid;
  }
  s.h.rho = rho;
  s.h.E = 0.5 * (lo + hi);
  const EosState st = eos.evaluate(rho, s.h.E);
  s.h.P = st.P;
  s.h.T = st.T;
  s.h.in_range = eos.inside(rho, s.h.E);
  if (!(st.P > P0)) return s;
  s.h.up = std::sqrt((st.P - P0) * dV);
  s.h.Us = s.h.up / (1 - rho0 / rho);
  s.ok = true;
  return s;
}
}  // namespace

std::vector<HugoniotPoint> principal_hugoniot(const AnnEos& eos_in, double rho0, double E0, double P0,
                                              const std::vector<double>& up, double rho_max_factor) {
  AnnEos eos = eos_in;
  eos.set_policy(RangePolicy::Warn);  // extrapolated states are flagged, not refused
  // densities on a fine grid, then linear interpolation in up (monotonic along a stable Hugoniot)
  std::vector<HugoniotPoint> grid;
  const int n = 1200;
  for (int i = 1; i <= n; ++i) {
    const State s = on_hugoniot(eos, rho0, E0, P0, rho0 * (1 + (rho_max_factor - 1) * i / n));
    if (s.ok) grid.push_back(s.h);
  }
  std::vector<HugoniotPoint> out;
  for (double u : up) {
    for (size_t k = 1; k < grid.size(); ++k) {
      const HugoniotPoint &a = grid[k - 1], &b = grid[k];
      if ((a.up - u) * (b.up - u) > 0 || a.up == b.up) continue;
      const double w = (u - a.up) / (b.up - a.up);
      auto lerp = [&](double x, double y) { return x + w * (y - x); };
      out.push_back({u, lerp(a.Us, b.Us), lerp(a.rho, b.rho), lerp(a.E, b.E), lerp(a.P, b.P), lerp(a.T, b.T),
                     a.in_range && b.in_range});
      break;
    }
  }
  return out;
}

}  // namespace annsph::eos
