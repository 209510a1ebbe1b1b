#pragma once
// Which particles a rank owns: a contiguous block of indices, equal counts. The rod is built plane
// by plane along its axis (sph/rod_geometry.cpp) and a Taylor shot keeps that order, so a block of
// indices is a slab of the rod: the halo (parallel/halo.hpp) is a few planes on each side.
#include <cstddef>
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

}  // namespace annsph::parallel
