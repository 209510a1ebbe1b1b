#pragma once
// A smooth, exactly known EOS (Murnaghan cold curve + constant-Grueneisen thermal part) and
// isotherm data sets made from it, for trainer tests before (and independent of) the md stage.
#include <cmath>
#include <string>
#include <vector>

#include "annsph/common/hdf5_io.hpp"

namespace annsph::test {

struct SyntheticEos {
  double rho0 = 8930, K0 = 140e9, Kp = 5, cv = 385, Gamma = 2;
  double Pc(double rho) const { return K0 / Kp * (std::pow(rho / rho0, Kp) - 1); }
  double Ec(double rho) const {
    const double x = rho / rho0;
    return K0 / (Kp * rho0) * ((std::pow(x, Kp - 1) - 1) / (Kp - 1) + (1 / x - 1));
  }
  double E(double rho, double T) const { return Ec(rho) + cv * T; }
  double P(double rho, double T) const { return Pc(rho) + Gamma * rho * cv * T; }
  // isothermal bulk modulus rho dP/drho|_T, which is what the md stage computes
  double K(double rho, double T) const { return K0 * std::pow(rho / rho0, Kp) + Gamma * rho * cv * T; }
};

inline void write_isotherms(h5::File& f, const std::string& group, const SyntheticEos& s,
                            const std::vector<double>& temps, int points) {
  std::vector<double> d[5];
  for (double T : temps)
    for (int i = 0; i < points; ++i) {
      const double rho = s.rho0 * (0.85 + 0.45 * i / (points - 1));
      d[0].push_back(rho), d[1].push_back(s.E(rho, T)), d[2].push_back(s.P(rho, T)), d[3].push_back(T),
          d[4].push_back(s.K(rho, T));
    }
  const char* n[5] = {"rho", "E", "P", "T", "K"};
  const char* u[5] = {"kg/m^3", "J/kg", "Pa", "K", "Pa"};
  for (int q = 0; q < 5; ++q) f.write(group + "/" + n[q], d[q], u[q]);
}

// The same curves as md-isotherms stores them: one group per isotherm, /isotherms/T<T>K (or
// under prefix, e.g. "/validation"), and the flat set under prefix + "/dataset".
inline void write_isotherm_groups(h5::File& f, const std::string& prefix, const SyntheticEos& s,
                                  const std::vector<double>& temps, int points) {
  for (double T : temps) {
    std::vector<double> d[5];
    for (int i = 0; i < points; ++i) {
      const double rho = s.rho0 * (0.85 + 0.45 * i / (points - 1));
      d[0].push_back(rho), d[1].push_back(s.E(rho, T)), d[2].push_back(s.P(rho, T)), d[3].push_back(T),
          d[4].push_back(s.K(rho, T));
    }
    const std::string g = prefix + "/isotherms/T" + std::to_string(static_cast<long>(std::lround(T))) + "K";
    const char* n[5] = {"rho", "E", "P", "T", "K"};
    const char* u[5] = {"kg/m^3", "J/kg", "Pa", "K", "Pa"};
    for (int q = 0; q < 5; ++q) f.write(g + "/" + n[q], d[q], u[q]);
    f.set_attr(g, "T_target_K", T);
  }
  write_isotherms(f, prefix + "/dataset", s, temps, points);
}

}  // namespace annsph::test
