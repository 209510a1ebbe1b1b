#pragma once
// eos-train's configuration (JSON, validated; unknown keys are errors naming the JSON path).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace annsph::trainer {

struct TrainConfig {
  std::vector<int> architecture{2, 16, 16, 16, 16, 3};
  std::string optimizer = "lm";  // "lm" | "lbfgs" | "adam"; LM chosen by measurement (README)
  std::uint64_t seed = 1;
  int restarts = 1;              // independent seeds; the best on the held-out split is kept
  double heldout_fraction = 0.1;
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
