#pragma once
// Particle datasets in one HDF5 file written by every rank together (MPI-IO, collective transfers),
// each rank writing only the particles it owns. Files hold particles in global-id order, so their
// contents do not depend on the rank count or on which rank owned what; a rank reads back only its
// own particles. Ownership is given as (local index, global id) pairs, not as an index range, so the
// same calls serve ranks that store only their own particles and their halo.
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "../parallel/comm.hpp"
#include "../sph/particles.hpp"
#include "annsph/common/hdf5_io.hpp"

namespace annsph::io {

struct OwnedParticles {
  std::vector<std::size_t> local;     // indices into this rank's arrays
  std::vector<std::uint64_t> global;  // their global ids (any order, no repeats)
  std::uint64_t total = 0;            // particles over all ranks: global ids are 0 .. total-1
};
// What this rank owns: [p.first, p.last), global id = p.base + local index.
OwnedParticles owned_particles(const sph::Particles& p);
// What this rank keeps values of (its slab and the halo window around it), what a restart reads.
OwnedParticles stored_particles(const sph::Particles& p);

// Collective: every rank calls with the same target and the same `write`, which gets the path of
// the temporary that every rank opens (with h5::File::create(path, comm)). The file is renamed onto
// `target` by rank 0 when every rank's `write` succeeded; on return the target is in place on all.
void write_atomically_collective(const parallel::Comm& c, const std::string& target,
                                 const std::function<void(const std::string& tmp)>& write);
// Collective: the file for write_atomically_collective's temporary (plain HDF5 on one rank).
h5::File create_shared(const std::string& path, const parallel::Comm& c);

// Collective: dataset `dset` of shape [total] (components 1) or [total x components]; value(i, out)
// fills out[0 .. components) for local particle i. The `units` attribute is set.
void write_particle_field(h5::File& f, const parallel::Comm& c, const std::string& dset, const OwnedParticles& o,
                          int components, const std::function<void(std::size_t, double*)>& value,
                          const std::string& units);
// One field of the particle arrays, 1-D.
void write_particle_field(h5::File& f, const parallel::Comm& c, const std::string& dset, const OwnedParticles& o,
                          std::span<const double> v, const std::string& units);

// This rank's particles of a 1-D dataset of length o.total: store(i, value) for local particle i.
// Throws InputError when the dataset is missing or has another length.
void read_particle_field(const h5::File& f, const std::string& dset, const OwnedParticles& o,
                         const std::function<void(std::size_t, double)>& store);

}  // namespace annsph::io
