#include "train_config.hpp"

#include <cmath>

#include "annsph/common/error.hpp"
#include "annsph/common/json_reader.hpp"

namespace annsph::trainer {

TrainConfig train_config_from_json(const nlohmann::json& j, const std::string& name) {
  const JsonReader r(j, name);
  r.reject_unknown({"description", "architecture", "hidden_activation", "optimizer", "seed", "restarts", "heldout_fraction",
                    "output_padding", "output_weights", "max_iterations", "max_seconds", "patience",
                    "target_mean_error", "adam", "lm", "heldout_temperatures_K", "physics", "collocation"});
  TrainConfig c;
  if (r.has("architecture")) {
    const auto v = r.numbers("architecture");
    c.architecture.clear();
    for (size_t i = 0; i < v.size(); ++i) {
      // the range first: casting a double beyond int's range is undefined
      if (!(v[i] >= 1 && v[i] <= 4096) || v[i] != std::floor(v[i]))
        throw InputError(r.where("architecture") + "/" + std::to_string(i) + ": expected a layer size 1..4096");
      c.architecture.push_back(static_cast<int>(v[i]));
    }
    if (c.architecture.size() < 2 || c.architecture.front() != 2 || c.architecture.back() != 3)
      r.fail("architecture", "layer sizes starting with 2 inputs (rho, E) and ending with 3 outputs (P, T, K)");
  }
  {
    const std::string name = r.one_of("hidden_activation", {"leaky_relu", "leaky_softplus"},
                                      eos::hidden_activation_name(c.hidden_activation));
    eos::hidden_activation_from_name(name, c.hidden_activation);
  }
  c.optimizer = r.one_of("optimizer", {"lm", "lbfgs", "adam"}, c.optimizer);
  c.seed = static_cast<std::uint64_t>(r.integer("seed", 0, 2000000000, static_cast<long>(c.seed)));
  c.restarts = static_cast<int>(r.integer("restarts", 1, 1000, c.restarts));
  c.heldout_fraction = r.in_range("heldout_fraction", 0.0, 0.5, c.heldout_fraction);
  c.heldout_temperatures_K = r.numbers("heldout_temperatures_K", c.heldout_temperatures_K);
  for (double t : c.heldout_temperatures_K)
    if (!(t > 0)) r.fail("heldout_temperatures_K", "positive temperatures [K]");
  if (auto ph = r.optional_child("physics")) {
    ph->reject_unknown({"k_consistency", "stability", "grueneisen", "warmup_iterations"});
    c.physics_warmup_iterations =
        static_cast<int>(ph->integer("warmup_iterations", 0, 100000000, c.physics_warmup_iterations));
    // weights: finite and >= 0 (JSON has no NaN; a string "NaN" is not a number and is refused too)
    c.physics.k_given = ph->has("k_consistency");
    c.physics.stability_given = ph->has("stability");
    c.physics.grueneisen_given = ph->has("grueneisen");
    c.physics.k_consistency = ph->in_range("k_consistency", 0.0, 1e6, c.physics.k_consistency);
    c.physics.stability = ph->in_range("stability", 0.0, 1e6, c.physics.stability);
    c.physics.grueneisen = ph->in_range("grueneisen", 0.0, 1e6, c.physics.grueneisen);
  }
  if (auto co = r.optional_child("collocation")) {
    co->reject_unknown({"fractions", "per_gap"});
    c.collocation_fractions = co->numbers("fractions", c.collocation_fractions);
    for (double f : c.collocation_fractions)
      if (!(f > 0 && f < 1)) co->fail("fractions", "fractions strictly between 0 (colder isotherm) and 1 (hotter)");
    c.collocation_per_gap = static_cast<int>(co->integer("per_gap", 0, 100000, c.collocation_per_gap));
  }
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
