#pragma once
// eos-train's configuration (JSON, validated; unknown keys are errors naming the JSON path).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "annsph/eos/ann_net.hpp"

namespace annsph::trainer {

struct TrainConfig {
  std::vector<int> architecture{2, 16, 16, 16, 16, 3};
  // hidden layers' transfer function: the article's Leaky ReLU, or opt-in the smooth
  // "leaky_softplus" (model.md eq. (26s), §11 D11); the EOS file marks the latter
  eos::HiddenActivation hidden_activation = eos::HiddenActivation::kLeakyRelu;
  std::string optimizer = "lm";  // "lm" | "lbfgs" | "adam"; LM chosen by measurement (README)
  std::uint64_t seed = 1;
  int restarts = 1;              // independent seeds; the best on the held-out split is kept
  double heldout_fraction = 0.1;  // random points, only for data sets without isotherm groups
  // Whole isotherms held out to choose among restarts and stop early; empty = every third
  // interior isotherm of the data set (its 4th, 7th, ...), so they are never near-duplicates of training points.
  std::vector<double> heldout_temperatures_K;
  // Weights of the thermodynamic terms of the objective (objective.hpp); 0 switches one off.
  struct Physics {
    double k_consistency = 0.3, stability = 10, grueneisen = 0.3;
    bool k_given = false, stability_given = false, grueneisen_given = false;  // set in the config
  } physics;
  int physics_warmup_iterations = 100;  // values-only iterations before the thermodynamic terms join
  // Collocation states between neighbouring training isotherms (isotherm_domain.hpp).
  std::vector<double> collocation_fractions{1.0 / 3, 2.0 / 3};
  int collocation_per_gap = 40;  // densities per pair of isotherms; 0 = as many as the curves have points
  double output_padding = 0.05;  // fraction of each output's data range added to both ends
  std::vector<double> output_weights{1, 1, 1};
  int max_iterations = 400;      // LM / L-BFGS iterations, Adam epochs
  double max_seconds = 900;      // per restart
  int patience = 60;             // iterations without held-out improvement before stopping
  double target_mean_error = 0;  // stop once the held-out mean error (mean over outputs) is below
  // Adam
  double adam_learning_rate = 2e-3;
  int adam_batch_size = 64;
  double adam_decay = 0.5;
  int adam_decay_every = 200;    // epochs
  // Levenberg-Marquardt
  double lm_lambda0 = 1e-2;
  nlohmann::json source = nlohmann::json::object();
};

TrainConfig train_config_from_json(const nlohmann::json& j, const std::string& name);
TrainConfig load_train_config(const std::string& path);

}  // namespace annsph::trainer
