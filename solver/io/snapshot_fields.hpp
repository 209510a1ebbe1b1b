#pragma once
// The fields a snapshot can hold (the scene's /output/snapshot_fields), their names with units and
// their values per particle, for every snapshot format. Positions in m, velocity m/s, von Mises
// stress Pa (model.md eq. (39)), plastic strain von Mises equivalent (model.md eq. (40)),
// temperature K, density kg/m^3, pressure Pa.
#include <cstddef>

#include "../sph/particles.hpp"

namespace annsph::io {

enum class SnapshotField { velocity, von_mises, plastic_strain, temperature, density, pressure };
inline constexpr const char* kSnapshotFieldNames[] = {"velocity",    "von_mises", "plastic_strain",
                                                      "temperature", "density",   "pressure"};

struct SnapshotFieldInfo {
  const char* name;   // as in the scene and as the HDF5 dataset
  const char* label;  // name with units: XYZ column, XDMF attribute
  const char* units;  // the HDF5 `units` attribute
  int components;
};
SnapshotFieldInfo info(SnapshotField f);
// out[0 .. components) for particle i
void value(SnapshotField f, const sph::Particles& p, std::size_t i, double* out);

}  // namespace annsph::io
