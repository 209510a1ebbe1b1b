#pragma once
// The halo of a rank's slab: the particles other ranks own that its particles may interact with
// until the next neighbour-list build. Planned at every build by the owners (as LAMMPS decides its
// ghost atoms): a rank sends a particle to every rank whose slab, widened by the reach 2h + skin,
// contains it along the rod axis. A pair within the list's cutoff is within it along the axis, so
// every neighbour a rank lists is either its own or in its halo. Between builds, exchange() copies
// the owners' current values of the fields a pass reads into the halo, point to point with the
// neighbouring slabs only.
#include <cstdint>
#include <span>
#include <vector>

#include "comm.hpp"
#include "partition.hpp"

namespace annsph::parallel {

class Halo {
 public:
  // z: the axis coordinate by local index; this rank owns the local indices [first, last), local
  // index i being global id base + i. Leaves the lists as global ids until localise().
  void plan(const Comm& comm, std::size_t first, std::size_t last, std::size_t base, std::span<const double> z,
            double reach);
  // The global ids the halo spans, [lo, hi) (lo = hi: no halo).
  std::size_t lowest() const { return received_.empty() ? 0 : received_.front(); }
  std::size_t highest() const { return received_.empty() ? 0 : received_.back() + 1; }
  // The lists in local indices of a storage whose index 0 is global id base.
  void localise(std::size_t base);
  // Owners' values of these fields (each indexed by local index) into the halo copies.
  void exchange(const Comm& comm, std::span<AlignedDoubles* const> fields) const;
  // The halo's particles, ascending (local indices after localise()).
  const std::vector<std::uint32_t>& received() const { return received_; }
  std::size_t sent() const;

 private:
  struct Peer {
    int rank;
    std::vector<std::uint32_t> send, recv;  // local indices (global ids from plan() to localise())
  };
  std::vector<Peer> peers_;
  std::vector<std::uint32_t> received_;
};

}  // namespace annsph::parallel
