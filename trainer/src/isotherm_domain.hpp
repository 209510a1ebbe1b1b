#pragma once
// The data's (rho, E) domain as its isotherms span it: the isotherm curves themselves and the
// states between neighbouring isotherms at the same density, where the data also give the
// Grueneisen parameter Gamma = (1/rho) dP/dE|_rho by the fixed-density difference of P and E
// across the two isotherms (model.md §7). The trainer fits there and the check tool measures there,
// so both see the same domain and never the empty corners of the min/max box.
#include <string>
#include <vector>

namespace annsph::trainer {

struct IsothermCurve {  // SI, sorted by rho
  double T_nominal = 0;  // K
  std::vector<double> rho, E, P, T, K;
};

// /isotherms/T<T>K groups of an md data set (or under `prefix`, e.g. "/validation"), sorted by
// temperature. Empty when the file has none (older or synthetic sets). Errors name file and dataset.
std::vector<IsothermCurve> read_isotherm_curves(const std::string& h5_path, const std::string& prefix = "");

struct DomainPoints {  // SI
  std::vector<double> rho, E, gamma;  // gamma: the data's Grueneisen at that density (NaN if none)
  long size() const { return static_cast<long>(rho.size()); }
};

// States between each pair of neighbouring isotherms at `per_gap` densities spread over the
// pair's common density range (0 = as many as the two curves have points on average), at the
// energy fractions `fractions` of the way from the colder to the hotter curve. Linear
// interpolation along each curve; gamma is the pair's secant (P_hot - P_cold)/(rho (E_hot - E_cold)).
DomainPoints between_isotherms(const std::vector<IsothermCurve>& curves, const std::vector<double>& fractions,
                               int per_gap = 0);

// /grueneisen/{rho,E,Gamma} of the data set when present (empty otherwise).
DomainPoints read_grueneisen(const std::string& h5_path);

// Linear interpolation of y(x) on sorted x; x outside is clamped to the ends.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at);

}  // namespace annsph::trainer
