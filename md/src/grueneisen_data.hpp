#pragma once
// The Grueneisen parameter the MD data imply, Gamma = (1/rho) dP/dE at fixed rho (model.md §8),
// by differences between neighbouring isotherms at the same density: the data for the
// trainer's thermal-pressure check. Pure functions, SI.
#include <vector>

namespace annsph::md {

struct IsothermView {  // one isotherm ordered by density
  double T_K = 0;
  const std::vector<double>* rho = nullptr;  // kg/m^3, ascending
  const std::vector<double>* E = nullptr;    // J/kg
  const std::vector<double>* P = nullptr;    // Pa
};

struct GrueneisenData {   // one entry per (pair of neighbouring isotherms, density)
  std::vector<double> rho;         // kg/m^3
  std::vector<double> E, P;        // J/kg, Pa: mean of the two isotherms there
  std::vector<double> Gamma;       // 1
  std::vector<double> T_low, T_high;  // K
};

// Isotherms sorted by T. For each neighbouring pair, at the densities of every `stride`-th point
// of the colder one inside both density ranges: P and E of each isotherm there by a local
// polynomial of `degree` over its `npoints` nearest blocks (npoints 2, degree 1: linear
// interpolation between blocks, no smoothing), and Gamma = (P_hi - P_lo) / (rho (E_hi - E_lo)).
GrueneisenData grueneisen_from_isotherms(const std::vector<IsothermView>& iso, int npoints, int degree, int stride);

}  // namespace annsph::md
