#pragma once
// Extended XYZ snapshots (OVITO reads them directly) with only the requested fields
// (snapshot_fields.hpp), from one process that holds every particle.
#include <string>
#include <vector>

#include "../sph/particles.hpp"
#include "snapshot_fields.hpp"

namespace annsph::io {

void write_snapshot_xyz(const std::string& path, const sph::Particles& p, double time,
                        const std::vector<SnapshotField>& fields);

}  // namespace annsph::io
