#include "thermo_check.hpp"

#include <algorithm>
#include <cmath>

#include "annsph/eos/inverse.hpp"

namespace annsph::trainer {

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double x = q * (v.size() - 1);
  const size_t i = static_cast<size_t>(x);
  return i + 1 < v.size() ? v[i] + (x - i) * (v[i + 1] - v[i]) : v.back();
}

ThermoCheck thermo_check(const eos::AnnEos& eos_in, const std::vector<IsothermCurve>& curves) {
  eos::AnnEos eos = eos_in;
  eos.set_policy(eos::RangePolicy::Warn);
  ThermoCheck c;
  auto add = [&](double rho, double E, double gamma_data, bool mid) {
    eos::EosDerivatives d;
    const eos::EosState s = eos.evaluate(rho, E, &d);
    const double KT = rho * (d.dP_drho - d.dP_dE * d.dT_drho / d.dT_dE);
    c.points.push_back({rho, E, s.P, s.T, s.K, d.dP_drho, d.dP_dE, d.dT_dE, KT, d.dP_dE / rho, gamma_data, mid});
  };
  for (const auto& cv : curves)
    for (size_t i = 0; i < cv.rho.size(); ++i) add(cv.rho[i], cv.E[i], std::nan(""), false);
  const DomainPoints mid = between_isotherms(curves, {0.5});
  for (long i = 0; i < mid.size(); ++i) add(mid.rho[i], mid.E[i], mid.gamma[i], true);

  std::vector<double> grel, krel, gnet, gdat;
  for (const auto& p : c.points) {
    c.folds += !(p.dP_drho_E > 0);
    c.negative_cv += !(p.dT_dE > 0);
    krel.push_back(std::fabs(p.K - p.K_T) / std::fabs(p.K));
    if (p.midpoint && std::isfinite(p.gamma_data)) {
      grel.push_back(std::fabs(p.gamma_net - p.gamma_data) / std::fabs(p.gamma_data));
      gnet.push_back(p.gamma_net), gdat.push_back(p.gamma_data);
    }
  }
  c.k_rel_median = percentile(krel, 0.5), c.k_rel_p95 = percentile(krel, 0.95);
  c.gamma_rel_median = percentile(grel, 0.5), c.gamma_rel_p95 = percentile(grel, 0.95);
  if (!gnet.empty()) {
    c.gamma_net_min = *std::min_element(gnet.begin(), gnet.end());
    c.gamma_net_max = *std::max_element(gnet.begin(), gnet.end());
    c.gamma_data_min = *std::min_element(gdat.begin(), gdat.end());
    c.gamma_data_max = *std::max_element(gdat.begin(), gdat.end());
  }

  c.P_at_1kms = std::nan("");
  try {
    const eos::InverseResult r0 = eos::solve_rho_E_given_P_T(eos, 0.0, 300.0);
    c.rho0 = r0.rho, c.E0 = r0.E;
    std::vector<double> up;
    for (int i = 1; i <= 40; ++i) up.push_back(50.0 * i);  // 0.05 .. 2 km/s
    c.hugoniot = eos::principal_hugoniot(eos, c.rho0, c.E0, 0.0, up);
    for (const auto& h : c.hugoniot) {
      if (std::fabs(h.up - 1000) < 1e-9) c.P_at_1kms = h.P;
      c.hugoniot_in_range = c.hugoniot_in_range && (h.up > 1000 + 1e-9 || h.in_range);
    }
  } catch (const eos::NoSolutionError& e) {
    c.hugoniot_error = e.what();  // no 300 K, P = 0 state: no Hugoniot to compare, said so
    c.rho0 = c.E0 = std::nan("");
  }
  c.P_at_1kms_experiment = kCuRho0 * (kCuC0 + kCuS * 1000) * 1000;
  return c;
}

}  // namespace annsph::trainer
