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
  // z: the axis coordinate of every particle (valid for the ones this rank owns).
  void plan(const Comm& comm, const std::vector<Range>& ranges, const std::vector<double>& z, double reach);
  // Owners' values of these fields (each indexed by particle) into the halo copies.
  void exchange(const Comm& comm, std::span<std::vector<double>* const> fields) const;
  // The halo's particle indices, ascending.
  const std::vector<std::uint32_t>& received() const { return received_; }
  std::size_t sent() const;

 private:
  struct Peer {
    int rank;
    std::vector<std::uint32_t> send, recv;
  };
  std::vector<Peer> peers_;
  std::vector<std::uint32_t> received_;
};

}  // namespace annsph::parallel
