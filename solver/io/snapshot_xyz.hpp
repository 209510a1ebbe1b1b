#pragma once
// Extended XYZ snapshots (OVITO reads them directly) with only the requested fields.
// Positions in m, velocity m/s, von Mises stress Pa (model.md eq. (39)), plastic strain von Mises
// equivalent (model.md eq. (40)), temperature K, density kg/m^3, pressure Pa.
#include <string>
#include <vector>

#include "../sph/particles.hpp"

namespace annsph::io {

enum class SnapshotField { velocity, von_mises, plastic_strain, temperature, density, pressure };
inline constexpr const char* kSnapshotFieldNames[] = {"velocity",    "von_mises", "plastic_strain",
                                                      "temperature", "density",   "pressure"};

void write_snapshot_xyz(const std::string& path, const sph::Particles& p, double time,
                        const std::vector<SnapshotField>& fields);

}  // namespace annsph::io
