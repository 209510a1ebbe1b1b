#pragma once
// Full (both-direction) neighbour lists from a cell list, with a skin: the list holds every
// pair closer than 2h + skin and stays valid until some particle has moved skin/2 since the
// build. Full lists let every particle sum its own neighbours, so threads never write to the
// same particle and results do not depend on the thread count. Each particle's neighbours are
// sorted by index, so the list (and the order of every sum) depends only on the positions it
// was built at, not on the cell grid: a restart rebuilds the same list from the stored build
// positions.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "particles.hpp"

namespace annsph::sph {

class NeighbourList {
 public:
  // The lists are stored as windows of blocks, the form the vectorised pair sums read (sph/rates.cpp). The owned
  // particles are taken in blocks of lanes() consecutive indices (a SIMD vector's worth), and a block's window at
  // offset o pairs each lane's particle i with i + o. The rod is built row by row, so neighbouring particles of a row
  // have their neighbours at the same offsets, and one window serves all the lanes of the block (about 85 % of
  // them live on the lattice, against 60 % in windows of consecutive partners of one particle). A window is one
  // word, (partner of lane 0 + kBias) << kMaxLanes | lane mask: bit l set, particle first + l of the block has the
  // partner at the same offset. A block's windows are in ascending offset, so every particle's pairs come in
  // ascending partner index; a particle's sums therefore do not depend on the block, the lane or the width.
  // A rank's local indices are below 2^(32 - kMaxLanes) - kBias (build_at refuses more).
  static constexpr int kMaxLanes = 8;
  static constexpr std::int64_t kBias = kMaxLanes;  // a lane l > 0 partner j starts lane 0's at j - l >= -7

  explicit NeighbourList(double skin) : skin_(skin) {}
  void build(const Particles& p) { build_at(p, p.x); }
  // Builds from the given positions (a copy is kept for the displacement test): lists for the
  // particles this rank owns, [p.first, p.last), over candidates among those and p.halo, in blocks of the kernels'
  // vector width (simd::kLanes of the ISA level running).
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
  // i's neighbours in ascending order, unpacked from its block's windows (for tests and tools: the pair sums read
  // the windows)
  std::vector<std::uint32_t> neighbours(std::size_t i) const;
  std::size_t pairs() const { return pairs_; }  // listed (i, j), both directions
  int lanes() const { return lanes_; }          // particles per block
  // true if the blocks cover p's owned range (a list built for it, not since re-cut or migrated)
  bool covers(const Particles& p) const { return first_ == p.first && last_ == p.last && built_for(p); }
  // the blocks: block b holds the owned particles [first + b lanes, first + (b + 1) lanes) (fewer in the last)
  std::size_t blocks() const { return end_.size(); }
  std::size_t block_first(std::size_t b) const { return first_ + b * static_cast<std::size_t>(lanes_); }
  struct Windows {
    const std::uint32_t* begin;
    const std::uint32_t* end;
  };
  Windows windows_of_block(std::size_t b) const {
    const std::uint32_t* base = store_[b >> kStoreShift].data();
    return {base + ((b & (kStore - 1)) ? end_[b - 1] : 0), base + end_[b]};
  }
  // the partner index of the window's lane 0 (its lane l: + l), and its lane mask
  static std::ptrdiff_t window_first(std::uint32_t word) {
    return static_cast<std::ptrdiff_t>(word >> kMaxLanes) - static_cast<std::ptrdiff_t>(kBias);
  }
  static unsigned window_mask(std::uint32_t word) { return word & ((1u << kMaxLanes) - 1); }
  std::size_t windows() const { return windows_; }
  long builds() const { return builds_; }
  // bytes held by the lists (windows and their offsets; not the build positions)
  std::size_t list_bytes() const;
  double skin() const { return skin_; }

 private:
  // The windows are stored kStore blocks to an allocation that the build fills in place and the next build reuses:
  // the list is held once (no per-thread copy of it exists at any time, so memory per rank stays the arrays plus a
  // few MB), and the allocations can be built in any order by any thread.
  static constexpr int kStoreShift = 7;
  static constexpr std::size_t kStore = std::size_t{1} << kStoreShift;
  double skin_;
  int lanes_ = 1;
  std::size_t pairs_ = 0, windows_ = 0, first_ = 0, last_ = 0;
  std::vector<std::vector<std::uint32_t>> store_;
  std::vector<std::uint32_t> end_;  // per block: where its windows end in its allocation
  Vec3Field x_at_build_;
  long builds_ = 0;
  // Each thread's search buffers (each lane's neighbours, one allocation's windows, the offsets' masks), kept
  // between builds.
  struct Scratch {
    std::vector<std::uint32_t> list[kMaxLanes];
    std::vector<std::uint32_t> words;
    std::vector<std::uint64_t> bits, keyed;
    std::vector<std::uint8_t> masks;
  };
  std::vector<Scratch> scratch_;
};

}  // namespace annsph::sph
