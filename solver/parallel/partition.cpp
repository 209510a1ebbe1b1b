#include "partition.hpp"

namespace annsph::parallel {

std::vector<Range> block_partition(std::size_t n, int ranks) {
  std::vector<Range> r(ranks);
  for (int k = 0; k < ranks; ++k) {
    r[k].first = n * k / ranks;
    r[k].last = n * (k + 1) / ranks;
  }
  return r;
}

}  // namespace annsph::parallel
