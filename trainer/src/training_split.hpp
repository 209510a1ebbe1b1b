#pragma once
// What the trainer fits and what it judges by, read from an md data set: training isotherms,
// whole held-out isotherms (restart choice and early stopping), the validation isotherms (the
// test error, never used for any choice), and the states and Grueneisen targets the
// thermodynamic terms need. Terms the data cannot support are switched off with a warning, or
// refused when the config asked for them by name.
#include <string>
#include <vector>

#include "isotherm_domain.hpp"
#include "train_config.hpp"
#include "train_data.hpp"

namespace annsph::trainer {

struct TrainingData {
  RawSet train, heldout, test;  // SI
  std::vector<double> train_T, heldout_T, test_T;  // nominal temperatures [K] (empty: no isotherm groups)
  bool heldout_by_isotherm = false;  // false: random points (legacy data sets without /isotherms)
  std::vector<IsothermCurve> domain;  // every /isotherms curve: the domain each restart is checked over
  DomainPoints collocation;          // states between neighbouring training isotherms
  DomainPoints gamma;                // Grueneisen targets
  std::string gamma_source;          // "/grueneisen" | "isotherm differences" | ""
  TrainConfig::Physics physics;      // weights in force after the checks
  std::vector<std::string> warnings;
};

TrainingData load_training_data(const std::string& h5_path, const TrainConfig& cfg);

RawSet to_raw(const std::vector<IsothermCurve>& curves);

}  // namespace annsph::trainer
