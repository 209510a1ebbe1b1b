#include "training_split.hpp"

#include <algorithm>
#include <cmath>

#include "annsph/common/error.hpp"

namespace annsph::trainer {

RawSet to_raw(const std::vector<IsothermCurve>& curves) {
  RawSet d;
  for (const auto& c : curves) {
    d.rho.insert(d.rho.end(), c.rho.begin(), c.rho.end());
    d.E.insert(d.E.end(), c.E.begin(), c.E.end());
    d.P.insert(d.P.end(), c.P.begin(), c.P.end());
    d.T.insert(d.T.end(), c.T.begin(), c.T.end());
    d.K.insert(d.K.end(), c.K.begin(), c.K.end());
  }
  return d;
}

namespace {
void switch_off(TrainingData& td, double& weight, bool given, const char* key, const std::string& why) {
  if (weight == 0) return;
  if (given) throw InputError("physics/" + std::string(key) + ": this term needs " + why);
  td.warnings.push_back("physics/" + std::string(key) + " switched off: the data set has no " + why);
  weight = 0;
}
}  // namespace

TrainingData load_training_data(const std::string& path, const TrainConfig& cfg) {
  TrainingData td;
  td.physics = cfg.physics;
  const auto curves = read_isotherm_curves(path);
  const auto tests = read_isotherm_curves(path, "/validation");
  if (curves.empty()) {
    td.train = read_raw_set(path, "/dataset", true);
    td.test = read_raw_set(path, "/validation/dataset", false);
    if (!cfg.heldout_temperatures_K.empty())
      throw InputError("heldout_temperatures_K: " + path + " has no /isotherms groups to hold out");
    td.warnings.push_back("no /isotherms groups: held-out set is " + std::to_string(cfg.heldout_fraction) +
                          " of the points at random, near-duplicates of their training neighbours");
  } else {
    std::vector<double> held = cfg.heldout_temperatures_K;
    if (held.empty())
      for (size_t k = 3; k + 1 < curves.size(); k += 3) held.push_back(curves[k].T_nominal);
    std::vector<IsothermCurve> tr, ho;
    for (double t : held)
      if (std::none_of(curves.begin(), curves.end(), [&](const auto& c) { return std::fabs(c.T_nominal - t) < 1e-6; }))
        throw InputError("heldout_temperatures_K: " + path + " has no isotherm at " + std::to_string(t) + " K");
    for (const auto& c : curves) {
      const bool h = std::any_of(held.begin(), held.end(), [&](double t) { return std::fabs(c.T_nominal - t) < 1e-6; });
      (h ? ho : tr).push_back(c);
      (h ? td.heldout_T : td.train_T).push_back(c.T_nominal);
    }
    if (tr.empty()) throw InputError("heldout_temperatures_K: every isotherm is held out; nothing left to train on");
    td.train = to_raw(tr);
    td.heldout = to_raw(ho);
    td.heldout_by_isotherm = true;
    td.domain = curves;
    td.test = tests.empty() ? read_raw_set(path, "/validation/dataset", false) : to_raw(tests);
    for (const auto& c : tests) td.test_T.push_back(c.T_nominal);
    td.collocation = between_isotherms(tr, cfg.collocation_fractions, cfg.collocation_per_gap);
  }
  if (td.collocation.size() == 0 && (td.physics.k_consistency > 0 || td.physics.stability > 0))
    td.warnings.push_back("fewer than two training isotherms: K consistency and stability act at the data points only");

  td.gamma = read_grueneisen(path);
  if (td.gamma.size() > 0) {
    td.gamma_source = "/grueneisen";
  } else {
    for (long i = 0; i < td.collocation.size(); ++i)
      if (std::isfinite(td.collocation.gamma[i])) {
        td.gamma.rho.push_back(td.collocation.rho[i]);
        td.gamma.E.push_back(td.collocation.E[i]);
        td.gamma.gamma.push_back(td.collocation.gamma[i]);
      }
    if (td.gamma.size() > 0) td.gamma_source = "isotherm differences";
  }
  if (td.gamma.size() == 0)
    switch_off(td, td.physics.grueneisen, cfg.physics.grueneisen_given, "grueneisen",
               "Grueneisen data (/grueneisen or two or more training isotherms in /isotherms)");
  return td;
}

}  // namespace annsph::trainer
