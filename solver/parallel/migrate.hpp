#pragma once
// Hands particles to their new owners when the split changes (parallel/partition.hpp): the old owner
// of each particle sends its values of the given fields to the new owner, point to point; with slabs
// re-cut at a rebuild that is a few planes to each neighbouring slab. No rank gathers the rest.
#include <span>
#include <vector>

#include "comm.hpp"
#include "partition.hpp"

namespace annsph::parallel {

// from, to: global ids; fields: indexed by global id - base, holding this rank's `from` block and
// room for its `to` block; the empty ones (state a material does not have) are skipped. Collective.
// Returns the number of particles this rank received.
std::size_t migrate(const Comm& comm, const std::vector<Range>& from, const std::vector<Range>& to, std::size_t base,
                    std::span<AlignedDoubles* const> fields);

}  // namespace annsph::parallel
