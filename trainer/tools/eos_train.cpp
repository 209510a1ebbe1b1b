// eos-train: fits the ANN EOS to the md stage's training set and exports Cu.EOS.ANNp + sidecar.
//   eos-train --data DATA.h5 --out Cu.EOS.ANNp [--config TRAIN.json] [--curve CURVE.csv]
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>

#include "annsph/common/atomic_file.hpp"
#include "annsph/common/error.hpp"
#include "annsph/common/json_reader.hpp"
#include "annsph/common/provenance.hpp"
#include "annsph/eos/annp_format.hpp"
#include "annsph/eos/sidecar.hpp"
#include "train_eos.hpp"

using namespace annsph;
using namespace annsph::trainer;

namespace {
nlohmann::json errors_json(const Errors& e) {
  nlohmann::json j;
  const char* q[3] = {"P", "T", "K"};
  for (int o = 0; o < 3; ++o) j[q[o]] = {{"mean", e.mean[o]}, {"max", e.max[o]}};
  return j;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Train the ANN equation of state (rho, E) -> (P, T, K) on an md-isotherms data set"};
  std::string data, out, config, curve;
  app.add_option("--data", data, "training set (HDF5 from md-isotherms)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out, "EOS file to write (Cu.EOS.ANNp format; FILE.json sidecar beside it)")->required();
  app.add_option("--config", config, "training config (JSON); defaults: trainer/presets/default.json")
      ->check(CLI::ExistingFile);
  app.add_option("--curve", curve, "learning curve CSV (default: OUT.curve.csv)");
  CLI11_PARSE(app, argc, argv);
  if (curve.empty()) curve = out + ".curve.csv";
  try {
    // every output is checked before hours of training, not after
    for (const auto& [opt, path] : {std::pair<const char*, std::string>{"--out", out}, {"--out sidecar", eos::sidecar_path(out)},
                                    {"--curve", curve}}) {
      try {
        check_output_target(path);
      } catch (const InputError& e) {
        throw InputError(std::string(opt) + ": " + e.what());
      }
      refuse_output_equal_to_input(opt, path, {{"--data", data}, {"--config", config}});
    }
    if (curve == out || curve == eos::sidecar_path(out)) throw InputError("--curve must differ from --out and its sidecar");
    const TrainConfig cfg = config.empty() ? train_config_from_json(nlohmann::json::object(), "(defaults)")
                                           : load_train_config(config);
    const TrainingData td = load_training_data(data, cfg);
    for (const auto& w : td.warnings) std::fprintf(stderr, "eos-train: warning: %s\n", w.c_str());
    auto temps = [](const std::vector<double>& t) {
      std::string s;
      for (double x : t) s += (s.empty() ? "" : ", ") + std::to_string(static_cast<long>(std::lround(x)));
      return s.empty() ? std::string("-") : s + " K";
    };
    std::printf("eos-train: %ld training pairs (isotherms %s), %ld held-out (%s), %ld test (%s)\n", td.train.size(),
                temps(td.train_T).c_str(), td.heldout.size(),
                td.heldout_by_isotherm ? ("isotherms " + temps(td.heldout_T)).c_str() : "random points",
                td.test.size(), temps(td.test_T).c_str());
    std::printf("eos-train: physics weights: K consistency %g, stability %g, Grueneisen %g (%ld collocation states, "
                "%ld Grueneisen targets from %s)\n",
                td.physics.k_consistency, td.physics.stability, td.physics.grueneisen, td.collocation.size(),
                td.gamma.size(), td.gamma_source.empty() ? "-" : td.gamma_source.c_str());
    std::printf("eos-train: net");
    for (int s : cfg.architecture) std::printf(" %d", s);
    std::printf(", hidden %s, optimiser %s, %d restart(s)\n", eos::hidden_activation_name(cfg.hidden_activation),
                cfg.optimizer.c_str(), cfg.restarts);
    double last_print = -1e9;
    const auto on_row = [&](const CurveRow& r) {
      if (r.wall_s - last_print < 2.0 && r.iteration % 50) return;
      last_print = r.wall_s;
      const double frac = static_cast<double>(r.iteration) / cfg.max_iterations;
      std::printf("eos-train: restart %d iter %5d  loss %.3e  train %.3f%% / %.2f%%  held-out %.3f%% / %.2f%%  "
                  "(mean / max)  terms v/K/s/G %.1e %.1e %.1e %.1e  %.0f s, ETA <= %.0f s\n",
                  r.restart, r.iteration, r.loss, 100 * r.train.mean_all(), 100 * r.train.max_all(),
                  100 * r.heldout.mean_all(), 100 * r.heldout.max_all(), r.terms[0], r.terms[1], r.terms[2], r.terms[3],
                  r.wall_s,
                  std::min(cfg.max_seconds, frac > 0 ? r.wall_s / frac * (1 - frac) : cfg.max_seconds) +
                      (cfg.restarts - 1 - r.restart) * cfg.max_seconds);
      std::fflush(stdout);
    };
    const TrainResult res = train_eos(cfg, td, on_row);
    nlohmann::json restarts = nlohmann::json::array();
    for (const RestartSummary& r : res.restarts) {
      std::printf("eos-train: restart %d: held-out mean %.3f%%, folds %ld, negative cv %ld, Grueneisen p95 %.1f%%, "
                  "K consistency p95 %.2f%%%s\n",
                  r.restart, 100 * r.heldout_mean, r.folds, r.negative_cv, 100 * r.gamma_p95, 100 * r.k_p95,
                  r.restart == res.chosen_restart ? "  <- chosen" : "");
      restarts.push_back({{"restart", r.restart}, {"heldout_mean", r.heldout_mean}, {"folds", r.folds},
                          {"negative_cv", r.negative_cv}, {"grueneisen_rel_p95", r.gamma_p95}, {"k_consistency_rel_p95", r.k_p95}});
    }

    eos::write_annp_file(out, res.net);
    eos::Sidecar sc;
    sc.rho_training = res.normaliser.in[0];
    sc.E_training = res.normaliser.in[1];
    sc.errors = {{"definition", "|prediction - target| / (data range of the output)"},
                 {"train", errors_json(res.train)},
                 {"heldout", errors_json(res.heldout)},
                 {"heldout_temperatures_K", td.heldout_T},
                 {"heldout_by", td.heldout_by_isotherm ? "whole isotherms" : "random points"}};
    if (res.has_validation) {
      // the validation isotherms take no part in any choice: they are the test error
      sc.errors["validation"] = errors_json(res.validation);
      sc.errors["test"] = errors_json(res.validation);
      sc.errors["test_temperatures_K"] = td.test_T;
    }
    sc.provenance = provenance_record("eos-train");
    sc.provenance["data_file"] = data;
    sc.provenance["data_sha256"] = sha256_file(data);
    sc.provenance["config"] = cfg.source;
    sc.provenance["seed"] = cfg.seed;
    sc.provenance["optimizer"] = cfg.optimizer;
    sc.provenance["hidden_activation"] = eos::hidden_activation_name(cfg.hidden_activation);
    sc.provenance["pairs"] = {{"train", res.train_pairs}, {"heldout", res.heldout_pairs}, {"validation", res.validation_pairs}};
    sc.provenance["wall_s"] = res.wall_s;
    // fewest folds + negative-cv states over the data's domain first (-1: not checked), then held-out error
    sc.provenance["restarts"] = {{"chosen", res.chosen_restart}, {"by", "folds + negative_cv, then heldout_mean"},
                                 {"each", restarts}};
    sc.provenance["learning_curve"] = curve;
    sc.provenance["output_padding"] = cfg.output_padding;
    sc.provenance["physics"] = {{"k_consistency", td.physics.k_consistency}, {"stability", td.physics.stability},
                                {"grueneisen", td.physics.grueneisen}, {"collocation_states", td.collocation.size()},
                                {"grueneisen_targets", td.gamma.size()}, {"grueneisen_source", td.gamma_source},
                                {"warnings", td.warnings}};
    eos::write_sidecar(out, sc);
    write_learning_curve(curve, res.curve);

    std::printf("eos-train: wrote %s (+ .json sidecar, learning curve %s) in %.1f s\n", out.c_str(), curve.c_str(), res.wall_s);
    const char* q[3] = {"P", "T", "K"};
    for (int o = 0; o < 3; ++o)
      std::printf("eos-train: %s  train %.3f%% / %.2f%%   held-out %.3f%% / %.2f%%   test (%s) %.3f%% / %.2f%%\n", q[o],
                  100 * res.train.mean[o], 100 * res.train.max[o], 100 * res.heldout.mean[o], 100 * res.heldout.max[o],
                  temps(td.test_T).c_str(), 100 * res.validation.mean[o], 100 * res.validation.max[o]);
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "eos-train: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {  // not the user's input: still a message, not an abort
    std::fprintf(stderr, "eos-train: internal error: %s\n", e.what());
    return 3;
  }
}
