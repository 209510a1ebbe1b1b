#include "train_config.hpp"

#include "annsph/common/error.hpp"
#include "annsph/common/json_reader.hpp"

namespace annsph::trainer {

TrainConfig train_config_from_json(const nlohmann::json& j, const std::string& name) {
  const JsonReader r(j, name);
  r.reject_unknown({"description", "architecture", "optimizer", "seed", "restarts", "heldout_fraction",
                    "output_padding", "output_weights", "max_iterations", "max_seconds", "patience",
                    "target_mean_error", "adam", "lm"});
  TrainConfig c;
  if (r.has("architecture")) {
    const auto v = r.numbers("architecture");
    c.architecture.clear();
    for (size_t i = 0; i < v.size(); ++i) {
      if (v[i] != static_cast<int>(v[i]) || v[i] < 1 || v[i] > 4096)
        throw InputError(r.where("architecture") + "/" + std::to_string(i) + ": expected a layer size 1..4096");
      c.architecture.push_back(static_cast<int>(v[i]));
    }
    if (c.architecture.size() < 2 || c.architecture.front() != 2 || c.architecture.back() != 3)
      r.fail("architecture", "layer sizes starting with 2 inputs (rho, E) and ending with 3 outputs (P, T, K)");
  }
  c.optimizer = r.one_of("optimizer", {"lm", "lbfgs", "adam"}, c.optimizer);
  c.seed = static_cast<std::uint64_t>(r.integer("seed", 0, 2000000000, static_cast<long>(c.seed)));
  c.restarts = static_cast<int>(r.integer("restarts", 1, 1000, c.restarts));
  c.heldout_fraction = r.in_range("heldout_fraction", 0.0, 0.5, c.heldout_fraction);
  c.output_padding = r.in_range("output_padding", 0.0, 1.0, c.output_padding);
  c.output_weights = r.numbers("output_weights", c.output_weights);
  if (c.output_weights.size() != 3) r.fail("output_weights", "three weights (P, T, K)");
  for (double w : c.output_weights)
    if (!(w >= 0)) r.fail("output_weights", "non-negative weights");
  c.max_iterations = static_cast<int>(r.integer("max_iterations", 1, 100000000, c.max_iterations));
  c.max_seconds = r.positive("max_seconds", c.max_seconds);
  c.patience = static_cast<int>(r.integer("patience", 1, 100000000, c.patience));
  c.target_mean_error = r.in_range("target_mean_error", 0.0, 1.0, c.target_mean_error);
  if (auto a = r.optional_child("adam")) {
    a->reject_unknown({"learning_rate", "batch_size", "decay", "decay_every"});
    c.adam_learning_rate = a->positive("learning_rate", c.adam_learning_rate);
    c.adam_batch_size = static_cast<int>(a->integer("batch_size", 1, 1000000, c.adam_batch_size));
    c.adam_decay = a->in_range("decay", 0.0, 1.0, c.adam_decay);
    c.adam_decay_every = static_cast<int>(a->integer("decay_every", 1, 100000000, c.adam_decay_every));
  }
  if (auto l = r.optional_child("lm")) {
    l->reject_unknown({"lambda0"});
    c.lm_lambda0 = l->positive("lambda0", c.lm_lambda0);
  }
  c.source = j;
  return c;
}

TrainConfig load_train_config(const std::string& path) {
  return train_config_from_json(JsonReader::parse_file(path), path);
}

}  // namespace annsph::trainer
