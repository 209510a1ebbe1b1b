#pragma once
// The equation of state as the solver uses it (model.md eq. (4)): batched over the particles a rank owns.
// The EOS value types are in eos/ (annsph/eos/); eos_config.hpp reads the scene's /eos block.
#include <cstddef>
#include <optional>
#include <string>

#include "../../sph/particles.hpp"
#include "annsph/eos/ann_eos.hpp"
#include "annsph/eos/ann_table_eos.hpp"
#include "annsph/eos/linear_eos.hpp"

namespace annsph::material {

struct InitialState {
  double rho = 0, E = 0;  // P = 0 at the initial temperature
};

class SolverEos {
 public:
  virtual ~SolverEos() = default;
  virtual std::string name() const = 0;
  // Fills p.P, p.T, p.K, p.c from p.rho, p.E; returns the number of states outside the
  // EOS's valid box (always 0 for an analytic EOS).
  virtual long evaluate(sph::Particles& p) = 0;
  virtual InitialState zero_pressure_state(double T0) const = 0;
  // true when a state outside the valid box must stop the run (the scene's policy "error")
  virtual bool outside_is_error() const { return false; }
  // the first owned particle whose state is outside the valid box
  virtual std::optional<std::size_t> first_outside(const sph::Particles&) const { return std::nullopt; }
  // how a state is evaluated, for the log and summary.json ("net", or the table and its measured error)
  virtual std::string evaluation() const { return "analytic"; }
};

class LinearSolverEos : public SolverEos {
 public:
  explicit LinearSolverEos(eos::LinearEos e) : eos_(e) {}
  std::string name() const override { return "linear"; }
  long evaluate(sph::Particles& p) override;
  InitialState zero_pressure_state(double) const override { return {eos_.params().rho0, 0.0}; }

 private:
  eos::LinearEos eos_;
};

// The ANN EOS of a Cu.EOS.ANNp file with the scene's out-of-range policy, evaluated by the net or, with
// table_nodes > 0, by its bicubic table inside the training box (model.md §7.7). The kernel never throws
// inside a parallel loop: states outside are counted (evaluated clamped or as given) and the
// "error" policy acts on the count after the call.
class AnnSolverEos : public SolverEos {
 public:
  AnnSolverEos(eos::AnnEos e, eos::RangePolicy policy, int table_nodes = 0);
  std::string name() const override { return "ann"; }
  long evaluate(sph::Particles& p) override;
  InitialState zero_pressure_state(double T0) const override;
  bool outside_is_error() const override { return policy_ == eos::RangePolicy::Error; }
  std::optional<std::size_t> first_outside(const sph::Particles& p) const override;
  std::string evaluation() const override { return evaluation_; }

 private:
  eos::AnnEos eos_;
  eos::RangePolicy policy_;
  std::optional<eos::AnnTableEos> table_;
  std::string evaluation_ = "net";
};

}  // namespace annsph::material
