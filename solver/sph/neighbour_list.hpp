#pragma once
// Full (both-direction) neighbour lists from a cell list, with a skin: the list holds every
// pair closer than 2h + skin and stays valid until some particle has moved skin/2 since the
// build. Full lists let every particle sum its own neighbours, so threads never write to the
// same particle and results do not depend on the thread count. Each particle's neighbours are
// sorted by index, so the list (and the order of every sum) depends only on the positions it
// was built at, not on the cell grid: a restart rebuilds the same list from the stored build
// positions.
#include <cstdint>
#include <vector>

#include "particles.hpp"

namespace annsph::sph {

class NeighbourList {
 public:
  // The lists are stored only as windows of kWindow consecutive indices, the form the vectorised
  // pair sums read (sph/rates.cpp): the rod is built row by row, so a particle's neighbours are
  // mostly short runs of consecutive indices and a window loads them contiguously instead of
  // gathering them one by one. A window is one word, (first index << kWindow) | lane mask; bit l
  // of the mask: index first + l is a neighbour. A rank's local indices are therefore below
  // 2^(32 - kWindow) (build_at refuses more).
  static constexpr int kWindow = 4;

  explicit NeighbourList(double skin) : skin_(skin) {}
  void build(const Particles& p) { build_at(p, p.x); }
  // Builds from the given positions (a copy is kept for the displacement test): lists for the
  // particles this rank owns, [p.first, p.last), over candidates among those and p.halo.
  void build_at(const Particles& p, const Vec3Field& x);
  const Vec3Field& build_positions() const { return x_at_build_; }
  Vec3Field& build_positions() { return x_at_build_; }  // to gather them for a checkpoint
  // Rebuilds if a particle moved more than skin/2 since the last build; returns true if it did.
  // One rank; the solver runs the same test across ranks (moved_beyond_skin with its reductions).
  bool update(const Particles& p);
  // The rebuild test: true if the list was never built for p, or an owned particle moved more than
  // skin/2 relative to the mean displacement. sum_over_ranks sums 3 integers in place over the ranks,
  // any_rank ors a flag over them (identity on one rank).
  template <class SumOverRanks, class AnyRank>
  bool moved_beyond_skin(const Particles& p, SumOverRanks&& sum_over_ranks, AnyRank&& any_rank) const {
    if (!built_for(p)) return true;
    // Pair separations change only by relative motion: subtracting the mean displacement keeps
    // the test rigorous (|d_ij| <= |d_i - c| + |d_j - c| for any c) and stops a rod flying at
    // the impact velocity from rebuilding every few steps.
    std::int64_t s[3];
    displacement_sum(p, s);
    sum_over_ranks(s);
    double c[3];
    mean_displacement(s, p.total, c);
    return any_rank(moved(p, c));
  }
  // Displacement since the build of the owned particles, summed exactly (fixed point, 2^-40 m):
  // the same on every rank count and thread count once summed over ranks.
  void displacement_sum(const Particles& p, std::int64_t sum[3]) const;
  static void mean_displacement(const std::int64_t sum[3], std::size_t n, double c[3]);
  // True if an owned particle moved more than skin/2 relative to the mean displacement c (m).
  bool moved(const Particles& p, const double c[3]) const;
  bool built_for(const Particles& p) const { return x_at_build_[0].size() == p.n; }
  // i's neighbours in ascending order, unpacked from its windows (for tests and tools: the pair
  // sums read the windows)
  std::vector<std::uint32_t> neighbours(std::size_t i) const;
  std::size_t pairs() const { return pairs_; }  // listed (i, j), both directions
  // i's windows, [begin, end); empty for a particle this rank does not own
  struct Windows {
    const std::uint32_t* begin;
    const std::uint32_t* end;
  };
  Windows windows_of(std::size_t i) const {
    if (i < first_ || i >= last_) return {nullptr, nullptr};
    const std::size_t k = i - first_;
    const std::uint32_t* base = block_[k >> kBlockShift].data();
    return {base + ((k & (kBlock - 1)) ? end_[k - 1] : 0), base + end_[k]};
  }
  static std::uint32_t window_first(std::uint32_t word) { return word >> kWindow; }
  static unsigned window_mask(std::uint32_t word) { return word & ((1u << kWindow) - 1); }
  std::size_t windows() const { return windows_; }
  long builds() const { return builds_; }
  // bytes held by the lists (windows and their offsets; not the build positions)
  std::size_t list_bytes() const;
  double skin() const { return skin_; }

 private:
  // The windows are stored in blocks of kBlock owned particles, each block one allocation that the
  // build fills in place and the next build reuses: the list is held once (no per-thread copy of it
  // exists at any time, so memory per rank stays the arrays plus a few MB), and blocks can be built
  // in any order by any thread.
  static constexpr int kBlockShift = 10;
  static constexpr std::size_t kBlock = std::size_t{1} << kBlockShift;
  double skin_;
  std::size_t pairs_ = 0, windows_ = 0, first_ = 0, last_ = 0;
  std::vector<std::vector<std::uint32_t>> block_;
  std::vector<std::uint32_t> end_;  // per owned particle: where its windows end in its block
  Vec3Field x_at_build_;
  long builds_ = 0;
  // Each thread's search buffers (one particle's list, one block's windows), kept between builds.
  struct Scratch {
    std::vector<std::uint32_t> list, words;
    std::vector<std::uint64_t> bits;
  };
  std::vector<Scratch> scratch_;
};

}  // namespace annsph::sph
