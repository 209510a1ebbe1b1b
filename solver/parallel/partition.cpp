#include "partition.hpp"

#include <algorithm>

namespace annsph::parallel {

std::vector<Range> block_partition(std::size_t n, int ranks) {
  std::vector<Range> r(ranks);
  for (int k = 0; k < ranks; ++k) {
    r[k].first = n * k / ranks;
    r[k].last = n * (k + 1) / ranks;
  }
  return r;
}

std::vector<Range> balanced_partition(const std::vector<Range>& now, const std::vector<double>& cost) {
  const int ranks = static_cast<int>(now.size());
  const std::size_t n = now.back().last;
  double total = 0;
  for (double c : cost) total += c;
  std::vector<Range> r(ranks);
  if (!(total > 0)) return now;
  std::size_t cut = 0;
  double acc = 0;  // cost of the particles before now[b].first
  int b = 0;
  for (int k = 1; k < ranks; ++k) {
    const double target = total * k / ranks;
    while (b < ranks && acc + cost[b] < target) acc += cost[b], ++b;
    std::size_t c = n;
    if (b < ranks) {
      const double per = cost[b] / static_cast<double>(std::max<std::size_t>(1, now[b].size()));
      c = now[b].first + static_cast<std::size_t>(per > 0 ? (target - acc) / per : 0.0);
    }
    // at least one particle for every rank, on both sides of the cut
    c = std::clamp(c, cut + 1, n - static_cast<std::size_t>(ranks - k));
    r[k - 1] = {cut, c};
    cut = c;
  }
  r[ranks - 1] = {cut, n};
  return r;
}

}  // namespace annsph::parallel

namespace annsph::parallel {

std::vector<Range> SlabPartitioner::rebalance(const std::vector<Range>& now, const std::vector<double>& cost) const {
  double mean = 0, most = 0;
  for (double c : cost) mean += c / static_cast<double>(cost.size()), most = std::max(most, c);
  if (!(mean > 0) || most < (1 + tolerance_) * mean) return now;
  return balanced_partition(now, cost);
}

}  // namespace annsph::parallel
