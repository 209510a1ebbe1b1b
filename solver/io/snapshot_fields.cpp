#include "snapshot_fields.hpp"

#include "../material/tensor3.hpp"

namespace annsph::io {

SnapshotFieldInfo info(SnapshotField f) {
  switch (f) {
    case SnapshotField::velocity: return {"velocity", "velocity_m_s", "m/s", 3};
    case SnapshotField::von_mises: return {"von_mises", "von_mises_Pa", "Pa", 1};
    case SnapshotField::plastic_strain: return {"plastic_strain", "plastic_strain_vM", "1 (von Mises equivalent)", 1};
    case SnapshotField::temperature: return {"temperature", "temperature_K", "K", 1};
    case SnapshotField::density: return {"density", "density_kg_m3", "kg/m^3", 1};
    case SnapshotField::pressure: return {"pressure", "pressure_Pa", "Pa", 1};
  }
  return {"", "", "", 1};
}

void value(SnapshotField f, const sph::Particles& p, std::size_t i, double* out) {
  double t[9];
  switch (f) {
    case SnapshotField::velocity:
      for (int d = 0; d < 3; ++d) out[d] = p.v[d][i];
      return;
    case SnapshotField::von_mises:
      for (int k = 0; k < 9; ++k) t[k] = p.S[k][i];
      *out = material::von_mises(t);
      return;
    case SnapshotField::plastic_strain:
      for (int k = 0; k < 9; ++k) t[k] = p.w[k][i];
      *out = material::von_mises_strain(t);
      return;
    case SnapshotField::temperature: *out = p.T[i]; return;
    case SnapshotField::density: *out = p.rho[i]; return;
    case SnapshotField::pressure: *out = p.P[i]; return;
  }
}

}  // namespace annsph::io
