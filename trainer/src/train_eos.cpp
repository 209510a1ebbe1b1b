#include "train_eos.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <memory>
#include <mutex>

#include "annsph/common/atomic_file.hpp"
#include "annsph/common/error.hpp"
#include "annsph/eos/net_init.hpp"
#include "objective.hpp"
#include "optimizers.hpp"
#include "thermo_check.hpp"

namespace annsph::trainer {

namespace {
RawSet concat(const RawSet& a, const RawSet& b) {
  RawSet d = a;
  for (auto [dst, src] : {std::pair{&d.rho, &b.rho}, {&d.E, &b.E}, {&d.P, &b.P}, {&d.T, &b.T}, {&d.K, &b.K}})
    dst->insert(dst->end(), src->begin(), src->end());
  return d;
}
Eigen::MatrixXd normalised_points(const DomainPoints& d, const Normaliser& nz) {
  Eigen::MatrixXd X(2, d.size());
  for (long s = 0; s < d.size(); ++s) {
    X(0, s) = (d.rho[s] - nz.in[0].min) / nz.in[0].span();
    X(1, s) = (d.E[s] - nz.in[1].min) / nz.in[1].span();
  }
  return X;
}
}  // namespace

bool restart_ranks_before(const RestartSummary& a, const RestartSummary& b) {
  if (a.failures() != b.failures()) return a.failures() < b.failures();
  return a.heldout_mean < b.heldout_mean;
}

PhysicsSpec physics_spec(const TrainingData& data, const Normaliser& nz) {
  PhysicsSpec ps;
  ps.w_k = data.physics.k_consistency;
  ps.w_stability = data.physics.stability;
  ps.w_grueneisen = data.physics.grueneisen;
  ps.collocation = normalised_points(data.collocation, nz);
  ps.gamma_points = normalised_points(data.gamma, nz);
  ps.gamma_target = Eigen::Map<const Eigen::VectorXd>(data.gamma.gamma.data(), data.gamma.size());
  ps.in = nz.in;
  ps.out = nz.out;
  ps.k_scale = nz.out_data[2].span();
  return ps;
}

TrainResult train_eos(const TrainConfig& cfg, const TrainingData& data,
                      const std::function<void(const CurveRow&)>& on_row) {
  // the file's ranges cover the held-out isotherms too: they lie inside the training domain
  const Normaliser nz = Normaliser::from_data(concat(data.train, data.heldout), cfg.output_padding);
  Batch train, held;
  if (data.heldout_by_isotherm) {
    train = normalise(data.train, nz);
    held = normalise(data.heldout, nz);
  } else {
    split(normalise(data.train, nz), cfg.heldout_fraction, cfg.seed, train, held);
  }
  const Batch val = data.test.size() ? normalise(data.test, nz) : Batch{};
  const Objective obj(cfg.architecture, Eigen::Map<const Eigen::VectorXd>(cfg.output_weights.data(), 3),
                      physics_spec(data, nz), cfg.hidden_activation);
  PhysicsSpec none = obj.physics();
  none.w_k = none.w_stability = none.w_grueneisen = 0;
  const Objective values_only(cfg.architecture, Eigen::Map<const Eigen::VectorXd>(cfg.output_weights.data(), 3), none,
                              cfg.hidden_activation);
  if (train.n() < obj.parameter_count())
    throw InputError("training set: " + std::to_string(train.n()) + " training pairs for " +
                     std::to_string(obj.parameter_count()) + " parameters; need at least as many pairs as parameters");

  std::vector<RestartSummary> summaries;
  Eigen::VectorXd chosen;
  int chosen_restart = -1;
  // A restart's best net by held-out error can still hold folds or pockets of negative heat capacity
  // that value errors do not see; the choice among restarts ranks those counts first.
  auto summarise = [&](int r, const Eigen::VectorXd& p, double score) {
    RestartSummary s;
    s.restart = r;
    s.heldout_mean = score;
    if (data.domain.size() >= 2) {
      eos::AnnNet net = eos::AnnNet::zeros(cfg.architecture, cfg.hidden_activation);
      net.set_ranges(nz.in, nz.out);
      net.set_parameters(p);
      const ThermoCheck c = thermo_check(eos::AnnEos(net, nz.in[0], nz.in[1]), data.domain);
      s.folds = c.folds, s.negative_cv = c.negative_cv, s.gamma_p95 = c.gamma_rel_p95, s.k_p95 = c.k_rel_p95;
    }
    return s;
  };
  // Restarts are independent (own seed, own monitor): they run side by side on the available threads
  // (OMP_NUM_THREADS), and each one's iterations, stops and result are the same as when run alone.
  const auto t0 = std::chrono::steady_clock::now();
  std::mutex row_mutex;
  const std::function<void(const CurveRow&)> locked_row = [&](const CurveRow& row) {
    const std::lock_guard<std::mutex> lock(row_mutex);
    if (on_row) on_row(row);
  };
  std::vector<std::unique_ptr<TrainingMonitor>> mons(cfg.restarts);
  std::vector<std::exception_ptr> failed(cfg.restarts);
  const bool physics = obj.physics().w_k > 0 || obj.physics().w_stability > 0 || obj.physics().w_grueneisen > 0;
#pragma omp parallel for schedule(dynamic, 1) num_threads(std::max(1, std::min(cfg.restarts, omp_get_max_threads())))
  for (int r = 0; r < cfg.restarts; ++r) {
    try {
      mons[r] = std::make_unique<TrainingMonitor>(obj, nz, train, held, val, cfg, locked_row, t0);
      TrainingMonitor& mon = *mons[r];
      mon.start_restart(r);
      const eos::AnnNet init = eos::random_net(cfg.architecture, cfg.seed + 1000003ull * r, nz.in, nz.out, 0.1);
      // Small output-layer weights start the sigmoids near 0.5, away from saturation, where
      // their gradients vanish and every optimiser stalls.
      Eigen::VectorXd p0 = init.parameters();
      const int nout = cfg.architecture.back(), nlast = cfg.architecture[cfg.architecture.size() - 2];
      p0.segment(p0.size() - nout - nout * nlast, nout * nlast) *= 0.1;
      auto run = [&](const Objective& o, const Eigen::VectorXd& p) {
        if (cfg.optimizer == "lm") levenberg_marquardt(o, train, p, cfg, mon);
        else if (cfg.optimizer == "lbfgs") lbfgs(o, train, p, cfg, mon);
        else adam(o, train, p, cfg, cfg.seed + 7 * r, mon);
      };
      if (physics && cfg.physics_warmup_iterations > 0) {
        // Values first: from a random net the derivative terms alone pull it into a flat, useless
        // minimum (T constant in E satisfies little but stalls the fit); then everything.
        mon.start_phase(false, cfg.physics_warmup_iterations, 0.3 * cfg.max_seconds);  // leave the physics most of the time
        run(values_only, p0);
        mon.start_phase(true, cfg.max_iterations);
        run(obj, mon.last());
      } else {
        run(obj, p0);
      }
    } catch (...) {
      failed[r] = std::current_exception();
    }
  }
  for (const auto& e : failed)
    if (e) std::rethrow_exception(e);
  std::vector<CurveRow> curve;
  int wall_clock_stops = 0;
  for (int r = 0; r < cfg.restarts; ++r) {
    const TrainingMonitor& mon = *mons[r];
    curve.insert(curve.end(), mon.curve().begin(), mon.curve().end());
    wall_clock_stops += mon.wall_clock_stops();
    if (mon.restart_best().size() == 0) continue;  // no eligible iteration (e.g. a non-finite first step)
    const RestartSummary s = summarise(r, mon.restart_best(), mon.restart_best_score());
    summaries.push_back(s);
    const RestartSummary* c = nullptr;
    for (const RestartSummary& q : summaries)
      if (q.restart == chosen_restart) c = &q;
    if (!c || restart_ranks_before(s, *c)) {
      chosen = mon.restart_best();
      chosen_restart = r;
    }
  }
  if (chosen_restart < 0) throw InputError("training produced no usable net (every restart diverged at its first step)");
  if (wall_clock_stops > 0)
    std::fprintf(stderr,
                 "eos-train: warning: %d training phase(s) stopped by the wall-clock limit (max_seconds %g s) before "
                 "max_iterations %d: this fit depends on the machine's speed and load and will not be reproduced "
                 "elsewhere; raise max_seconds or lower max_iterations for a reproducible fit\n",
                 wall_clock_stops, cfg.max_seconds, cfg.max_iterations);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  TrainResult res{eos::AnnNet::zeros(cfg.architecture, cfg.hidden_activation), nz, {}, {}, {}, data.test.size() > 0, curve,
                  wall_s, train.n(), held.n(), val.n(), summaries, chosen_restart};
  res.net.set_ranges(nz.in, nz.out);
  res.net.set_parameters(chosen);
  res.train = relative_errors(obj, chosen, train, nz);
  res.heldout = relative_errors(obj, chosen, held, nz);
  res.validation = relative_errors(obj, chosen, val, nz);
  return res;
}

void write_learning_curve(const std::string& path, const std::vector<CurveRow>& curve) {
  write_text_atomically(path, [&](std::ostream& o) {
    o << "# eos-train learning curve. wall_s in seconds; errors are |prediction - target| / (data range of "
         "that output), dimensionless; loss is the normalised mean squared error\n";
    o << "# loss_<term>: that term's share of the loss (objective.hpp), dimensionless\n";
    o << "wall_s,restart,iteration,loss";
    for (int t = 0; t < kTermCount; ++t) o << ",loss_" << term_name(t);
    for (const char* set : {"train", "heldout", "validation"})
      for (const char* q : {"P", "T", "K"}) o << "," << set << "_mean_" << q << "," << set << "_max_" << q;
    o << "\n";
    char buf[64];
    for (const CurveRow& r : curve) {
      std::snprintf(buf, sizeof buf, "%.3f,%d,%d,%.6e", r.wall_s, r.restart, r.iteration, r.loss);
      o << buf;
      for (int t = 0; t < kTermCount; ++t) {
        std::snprintf(buf, sizeof buf, ",%.6e", r.terms[t]);
        o << buf;
      }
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
