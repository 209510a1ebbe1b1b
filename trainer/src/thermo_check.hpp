#pragma once
// Thermodynamic figures of an EOS over a data set's domain (isotherm_domain.hpp): mechanical
// folds (dP/drho|_E <= 0), negative heat capacity (dT/dE|_rho <= 0), the net's Grueneisen
// parameter (1/rho) dP/dE|_rho against the data's, consistency of the K output with
// rho (dP/drho)_T = rho (P_rho - P_E T_rho / T_E), and the principal Hugoniot from the 300 K,
// P = 0 state against copper's measured Us = 3.94 km/s + 1.489 up. Analytic derivatives of the net.
#include <string>
#include <vector>

#include "annsph/eos/ann_eos.hpp"
#include "annsph/eos/hugoniot.hpp"
#include "isotherm_domain.hpp"

namespace annsph::trainer {

struct ThermoPoint {  // SI
  double rho, E, P, T, K, dP_drho_E, dP_dE, dT_dE, K_T, gamma_net, gamma_data;  // gamma_data NaN off the midpoints
  bool midpoint;
};

struct ThermoCheck {
  std::vector<ThermoPoint> points;
  long folds = 0, negative_cv = 0;
  double gamma_rel_median = 0, gamma_rel_p95 = 0, gamma_net_min = 0, gamma_net_max = 0;
  double gamma_data_min = 0, gamma_data_max = 0;
  double k_rel_median = 0, k_rel_p95 = 0;
  double rho0 = 0, E0 = 0;  // the 300 K, P = 0 state of the EOS
  std::vector<eos::HugoniotPoint> hugoniot;
  double P_at_1kms = 0, P_at_1kms_experiment = 0;  // Pa
  bool hugoniot_in_range = true;
  std::string hugoniot_error;  // set when the EOS has no 300 K, P = 0 state
};

// Copper's measured principal Hugoniot (Us = c0 + s up from rho0 = 8930 kg/m^3).
inline constexpr double kCuRho0 = 8930, kCuC0 = 3940, kCuS = 1.489;

ThermoCheck thermo_check(const eos::AnnEos& eos, const std::vector<IsothermCurve>& curves);

double percentile(std::vector<double> v, double q);  // q in [0, 1], linear between order statistics

}  // namespace annsph::trainer
