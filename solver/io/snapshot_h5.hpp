#pragma once
// HDF5 snapshots written by every rank together (io/particle_h5.hpp), each with an XDMF index
// beside it (NAME.h5 + NAME.xmf) that ParaView and VisIt open, and one index of the whole series
// (snapshots.xmf, a temporal collection). Only the requested fields (snapshot_fields.hpp); datasets
// in particle (global id) order: /position [n x 3] m, /velocity [n x 3] m/s, the scalars [n]; each
// with a `units` attribute, the file with time_s, step, particles and units. XDMF attribute names
// carry the units (velocity_m_s, von_mises_Pa, ...).
#include <string>
#include <vector>

#include "../parallel/comm.hpp"
#include "../sph/particles.hpp"
#include "particle_h5.hpp"
#include "snapshot_fields.hpp"

namespace annsph::io {

// Collective. `path` ends in .h5; rank 0 also writes the .xmf beside it.
void write_snapshot_h5(const std::string& path, const parallel::Comm& c, const sph::Particles& p,
                       const OwnedParticles& owned, double time, long step, const std::vector<SnapshotField>& fields);

// One process: `folder`/snapshots.xmf from every snap_*.xmf and final.xmf there, in time order.
void write_snapshot_series_xdmf(const std::string& folder);

}  // namespace annsph::io
