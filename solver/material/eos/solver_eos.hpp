#pragma once
// The equation of state as the solver uses it (MODEL.md 4): batched over all particles.
#include <memory>
#include <string>

#include "../../sph/particles.hpp"
#include "annsph/eos/ann_eos.hpp"

namespace annsph::material {

struct InitialState {
  double rho = 0, E = 0;  // P = 0 at the initial temperature
};

class SolverEos {
 public:
  virtual ~SolverEos() = default;
  virtual std::string name() const = 0;
  // Fills p.P, p.T, p.K, p.c from p.rho, p.E; returns the number of states outside the
  // EOS's valid box (always 0 for analytic EOS).
  virtual long evaluate(sph::Particles& p) = 0;
  virtual InitialState zero_pressure_state(double T0) const = 0;
};

// P = K0 (rho/rho0 - 1), K = rho dP/drho = K0 rho/rho0, T = T0 + E / cv: for verification.
class LinearEos : public SolverEos {
 public:
  LinearEos(double rho0, double K0, double cv, double T0) : rho0_(rho0), K0_(K0), cv_(cv), T0_(T0) {}
  std::string name() const override { return "linear"; }
  long evaluate(sph::Particles& p) override;
  InitialState zero_pressure_state(double) const override { return {rho0_, 0.0}; }

 private:
  double rho0_, K0_, cv_, T0_;
};

// The ANN EOS of a Cu.EOS.ANNp file, with the scene's out-of-range policy.
class AnnSolverEos : public SolverEos {
 public:
  explicit AnnSolverEos(eos::AnnEos e) : eos_(std::move(e)) {}
  std::string name() const override { return "ann"; }
  long evaluate(sph::Particles& p) override;
  InitialState zero_pressure_state(double T0) const override;
  const eos::AnnEos& eos() const { return eos_; }

 private:
  eos::AnnEos eos_;
};

}  // namespace annsph::material
