#include "train_eos.hpp"

#include <cstdio>

#include "annsph/common/atomic_file.hpp"
#include "annsph/common/error.hpp"
#include "annsph/eos/net_init.hpp"
#include "objective.hpp"
#include "optimizers.hpp"

namespace annsph::trainer {

TrainResult train_eos(const TrainConfig& cfg, const RawSet& data, const RawSet& validation,
                      const std::function<void(const CurveRow&)>& on_row) {
  const Normaliser nz = Normaliser::from_data(data, cfg.output_padding);
  const Batch all = normalise(data, nz);
  Batch train, held;
  split(all, cfg.heldout_fraction, cfg.seed, train, held);
  const Batch val = validation.size() ? normalise(validation, nz) : Batch{};
  const Objective obj(cfg.architecture, Eigen::Map<const Eigen::VectorXd>(cfg.output_weights.data(), 3));
  if (train.n() < obj.parameter_count())
    throw InputError("training set: " + std::to_string(train.n()) + " training pairs for " +
                     std::to_string(obj.parameter_count()) + " parameters; need at least as many pairs as parameters");

  TrainingMonitor mon(obj, nz, train, held, val, cfg, on_row);
  for (int r = 0; r < cfg.restarts; ++r) {
    mon.start_restart(r);
    const eos::AnnNet init = eos::random_net(cfg.architecture, cfg.seed + 1000003ull * r, nz.in, nz.out, 0.1);
    // Small output-layer weights start the sigmoids near 0.5, away from saturation, where
    // their gradients vanish and every optimiser stalls.
    Eigen::VectorXd p0 = init.parameters();
    const int nout = cfg.architecture.back(), nlast = cfg.architecture[cfg.architecture.size() - 2];
    p0.segment(p0.size() - nout - nout * nlast, nout * nlast) *= 0.1;
    if (cfg.optimizer == "lm") levenberg_marquardt(obj, train, p0, cfg, mon);
    else if (cfg.optimizer == "lbfgs") lbfgs(obj, train, p0, cfg, mon);
    else adam(obj, train, p0, cfg, cfg.seed + 7 * r, mon);
  }
  TrainResult res{eos::AnnNet::zeros(cfg.architecture), nz, {}, {}, {}, validation.size() > 0, mon.curve(),
                  mon.elapsed_s(), train.n(), held.n(), val.n()};
  res.net.set_ranges(nz.in, nz.out);
  res.net.set_parameters(mon.best());
  res.train = relative_errors(obj, mon.best(), train, nz);
  res.heldout = relative_errors(obj, mon.best(), held, nz);
  res.validation = relative_errors(obj, mon.best(), val, nz);
  return res;
}

void write_learning_curve(const std::string& path, const std::vector<CurveRow>& curve) {
  write_text_atomically(path, [&](std::ostream& o) {
    o << "# eos-train learning curve. wall_s in seconds; errors are |prediction - target| / (data range of "
         "that output), dimensionless; loss is the normalised mean squared error\n";
    o << "wall_s,restart,iteration,loss";
    for (const char* set : {"train", "heldout", "validation"})
      for (const char* q : {"P", "T", "K"}) o << "," << set << "_mean_" << q << "," << set << "_max_" << q;
    o << "\n";
    char buf[64];
    for (const CurveRow& r : curve) {
      std::snprintf(buf, sizeof buf, "%.3f,%d,%d,%.6e", r.wall_s, r.restart, r.iteration, r.loss);
      o << buf;
      for (const Errors* e : {&r.train, &r.heldout, &r.validation})
        for (int q = 0; q < 3; ++q) {
          std::snprintf(buf, sizeof buf, ",%.6e,%.6e", e->mean[q], e->max[q]);
          o << buf;
        }
      o << "\n";
    }
  });
}

}  // namespace annsph::trainer
