#include <cmath>
#include <numeric>
#include <random>

#include "optimizers.hpp"

namespace annsph::trainer {

void adam(const Objective& obj, const Batch& train, Eigen::VectorXd p, const TrainConfig& cfg, std::uint64_t seed,
          TrainingMonitor& mon) {
  const double b1 = 0.9, b2 = 0.999, eps = 1e-8;
  Eigen::VectorXd m = Eigen::VectorXd::Zero(p.size()), v = m, g;
  std::mt19937_64 rng(seed);
  const long n = train.n();
  std::vector<long> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  long t = 0;
  Batch mb;
  for (int epoch = 1;; ++epoch) {
    const double lr = cfg.adam_learning_rate * std::pow(cfg.adam_decay, (epoch - 1) / cfg.adam_decay_every);
    for (long i = n - 1; i > 0; --i) std::swap(idx[i], idx[rng() % (i + 1)]);
    for (long s = 0; s < n; s += cfg.adam_batch_size) {
      const long nb = std::min<long>(cfg.adam_batch_size, n - s);
      mb.X.resize(2, nb);
      mb.Y.resize(3, nb);
      for (long k = 0; k < nb; ++k) mb.X.col(k) = train.X.col(idx[s + k]), mb.Y.col(k) = train.Y.col(idx[s + k]);
      obj.loss_and_gradient(p, mb, g);
      ++t;
      m = b1 * m + (1 - b1) * g;
      v = b2 * v + (1 - b2) * g.cwiseAbs2();
      const double c1 = 1 - std::pow(b1, t), c2 = 1 - std::pow(b2, t);
      p.array() -= lr * (m.array() / c1) / ((v.array() / c2).sqrt() + eps);
    }
    if (mon.record(epoch, obj.loss(p, train), p)) return;
  }
}

}  // namespace annsph::trainer
