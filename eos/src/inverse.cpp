#include "annsph/eos/inverse.hpp"

#include <cmath>
#include <functional>
#include <optional>
#include <sstream>

namespace annsph::eos {
namespace {

constexpr int kMaxIter = 200;

// Root of f on [a, b] where f(a), f(b) differ in sign; f returns (value, derivative).
double bracketed_newton(const std::function<std::pair<double, double>(double)>& f, double a, double fa,
                        double b, double tol_x, double tol_f, int& iters) {
  double x = 0.5 * (a + b);
  for (iters = 1; iters <= kMaxIter; ++iters) {
    auto [fx, dfx] = f(x);
    if (std::fabs(fx) <= tol_f) return x;
    if ((fx < 0) == (fa < 0)) {
      a = x;
      fa = fx;
    } else {
      b = x;
    }
    double xn = (dfx != 0) ? x - fx / dfx : a - 1;  // forces bisection when dfx == 0
    if (!(xn > std::min(a, b) && xn < std::max(a, b))) xn = 0.5 * (a + b);
    if (std::fabs(xn - x) <= tol_x) return xn;
    x = xn;
  }
  return x;
}

// Inverse searches stay inside the training box by construction, so the caller's policy
// never fires in them.

std::optional<InverseResult> try_E_given_rho_T(const AnnEos& eos, double rho, double T) {
  const Range Eb = eos.E_box();
  EosDerivatives d;
  const double ta = eos.evaluate(rho, Eb.min, nullptr).T - T;
  const double tb = eos.evaluate(rho, Eb.max, nullptr).T - T;
  if ((ta < 0) == (tb < 0)) return std::nullopt;
  InverseResult r;
  r.rho = rho;
  const auto f = [&](double E) {
    const EosState s = eos.evaluate(rho, E, &d);
    return std::pair{s.T - T, d.dT_dE};
  };
  r.E = bracketed_newton(f, Eb.min, ta, Eb.max, 1e-13 * Eb.span(), 1e-11 * std::fabs(T) + 1e-12, r.iterations);
  r.state = eos.evaluate(rho, r.E, nullptr);
  return r;
}

}  // namespace

InverseResult solve_E_given_rho_T(const AnnEos& eos, double rho, double T) {
  if (!eos.rho_box().contains(rho)) {
    std::ostringstream s;
    s << "no solution: rho = " << rho << " kg/m^3 is outside the training box " << eos.rho_box().min << " .. "
      << eos.rho_box().max;
    throw NoSolutionError(s.str());
  }
  if (auto r = try_E_given_rho_T(eos, rho, T)) return *r;
  const Range Eb = eos.E_box();
  std::ostringstream s;
  s << "no solution: at rho = " << rho << " kg/m^3 no E in the training box " << Eb.min << " .. " << Eb.max
    << " J/kg gives T = " << T << " K (T there spans " << eos.evaluate(rho, Eb.min).T << " .. "
    << eos.evaluate(rho, Eb.max).T << " K)";
  throw NoSolutionError(s.str());
}

InverseResult solve_rho_E_given_P_T(const AnnEos& eos, double P, double T) {
  // Outer problem g(rho) = P(rho, E(rho, T)) - P, with dg/drho along the isotherm:
  // dP/drho|_T = P_rho + P_E dE/drho|_T, dE/drho|_T = -T_rho / T_E.
  const Range rb = eos.rho_box();
  constexpr int kScan = 64;  // a scan first finds a bracket; isotherms need not span the box
  bool have_prev = false;
  double prev_rho = 0, prev_g = 0;
  int total = 0;
  for (int i = 0; i <= kScan; ++i) {
    const double rho = rb.min + rb.span() * i / kScan;
    auto r = try_E_given_rho_T(eos, rho, T);
    if (!r) {
      have_prev = false;
      continue;
    }
    total += r->iterations;
    const double g = r->state.P - P;
    if (g == 0) return *r;
    if (have_prev && ((g < 0) != (prev_g < 0))) {
      const auto f = [&](double x) {
        auto q = try_E_given_rho_T(eos, x, T);
        if (!q) return std::pair{prev_g, 0.0};  // isotherm leaves the box here: bisect
        total += q->iterations;
        EosDerivatives d;
        const EosState s = eos.evaluate(x, q->E, &d);
        const double dEdrho = d.dT_dE != 0 ? -d.dT_drho / d.dT_dE : 0.0;
        return std::pair{s.P - P, d.dP_drho + d.dP_dE * dEdrho};
      };
      int it = 0;
      const double rho_sol =
          bracketed_newton(f, prev_rho, prev_g, rho, 1e-13 * rb.span(), 1e-11 * std::fabs(P) + 1e-3, it);
      InverseResult out = *try_E_given_rho_T(eos, rho_sol, T);
      out.iterations = total + it;
      return out;
    }
    have_prev = true;
    prev_rho = rho;
    prev_g = g;
  }
  std::ostringstream s;
  s << "no solution: no state in the training box (rho " << rb.min << " .. " << rb.max << " kg/m^3, E "
    << eos.E_box().min << " .. " << eos.E_box().max << " J/kg) has P = " << P << " Pa and T = " << T << " K";
  throw NoSolutionError(s.str());
}

}  // namespace annsph::eos
