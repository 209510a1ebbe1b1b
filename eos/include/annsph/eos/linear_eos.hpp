#pragma once
// An analytic equation of state for verification: P = K0 (rho/rho0 - 1), K = rho dP/drho =
// K0 rho/rho0, T = T0 + E/cv. Defined everywhere (no training box), same calls as AnnEos.
#include <span>

#include "annsph/eos/ann_eos.hpp"

namespace annsph::eos {

struct LinearEosParams {
  double rho0 = 8930;  // kg/m^3, reference density (P = 0)
  double K0 = 140e9;   // Pa, bulk modulus at rho0
  double cv = 385;     // J/(kg K)
};

class LinearEos {
 public:
  LinearEos(LinearEosParams prm, double T0) : prm_(prm), T0_(T0) {}
  const LinearEosParams& params() const { return prm_; }
  EosState evaluate(double rho, double E) const {
    const double x = rho / prm_.rho0;
    return {prm_.K0 * (x - 1), T0_ + E / prm_.cv, prm_.K0 * x, true};
  }
  // Fills P, T, K; returns 0 (no state is outside).
  long evaluate(std::span<const double> rho, std::span<const double> E, const EosBatchOut& out) const;

 private:
  LinearEosParams prm_;
  double T0_;  // K, temperature at E = 0
};

}  // namespace annsph::eos
