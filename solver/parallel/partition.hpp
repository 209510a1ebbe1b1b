#pragma once
// Which particles a rank owns. The rod is built plane by plane along its axis (sph/rod_geometry.cpp)
// and a Taylor shot keeps that order, so a block of consecutive global ids is a slab of the rod and
// its halo (parallel/halo.hpp) is a few planes on each side. A Partitioner chooses the blocks: at the
// start, and again at list rebuilds from a deterministic cost per rank, so that the split (and with
// it everything a run prints) does not depend on the wall clock.
//
// Slabs are the one partitioner so far. A 3D decomposition (recursive coordinate bisection, which a
// plate impact needs: a target plate is wide, not long) would also need ownership that is not a
// block of ids (a list of ids per rank and point-to-point migration by destination rank) and halos
// planned on 3D boxes instead of the axis extent. The energy sums need nothing from the partition:
// they are exact, so any split of the particles over ranks gives the same totals (Comm::sum of
// ExactSum).
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace annsph::parallel {

struct Range {
  std::size_t first = 0, last = 0;
  std::size_t size() const { return last - first; }
  bool contains(std::size_t i) const { return i >= first && i < last; }
};

std::vector<Range> block_partition(std::size_t n, int ranks);

// Blocks of equal cost, from the cost each block of `now` took (spread evenly over its particles).
// Every rank keeps at least one particle.
std::vector<Range> balanced_partition(const std::vector<Range>& now, const std::vector<double>& cost);

class Partitioner {
 public:
  virtual ~Partitioner() = default;
  virtual std::string name() const = 0;
  // the split of n particles, as placed, over the ranks
  virtual std::vector<Range> initial(std::size_t n, int ranks) const = 0;
  // The split to continue with, from the cost of each rank's particles under `now` (any unit, but the
  // same on every rank and every run: pair counts, not seconds); `now` when it is balanced enough.
  virtual std::vector<Range> rebalance(const std::vector<Range>& now, const std::vector<double>& cost) const = 0;
};

// Slabs along the rod axis: equal counts at the start, re-cut at equal cost when the most loaded
// rank carries more than `tolerance` over the mean.
class SlabPartitioner : public Partitioner {
 public:
  explicit SlabPartitioner(double tolerance = 0.05) : tolerance_(tolerance) {}
  std::string name() const override { return "slabs"; }
  std::vector<Range> initial(std::size_t n, int ranks) const override { return block_partition(n, ranks); }
  std::vector<Range> rebalance(const std::vector<Range>& now, const std::vector<double>& cost) const override;

 private:
  double tolerance_;
};

}  // namespace annsph::parallel
