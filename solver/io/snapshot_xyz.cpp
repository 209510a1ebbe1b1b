#include "snapshot_xyz.hpp"

#include <cstdio>

#include "../material/tensor3.hpp"
#include "annsph/common/atomic_file.hpp"

namespace annsph::io {

namespace {
const char* property(SnapshotField f) {  // the column's name, units and width in the Properties header
  switch (f) {
    case SnapshotField::velocity: return ":velocity_m_s:R:3";
    case SnapshotField::von_mises: return ":von_mises_Pa:R:1";
    case SnapshotField::plastic_strain: return ":plastic_strain_vM:R:1";
    case SnapshotField::temperature: return ":temperature_K:R:1";
    case SnapshotField::density: return ":density_kg_m3:R:1";
    case SnapshotField::pressure: return ":pressure_Pa:R:1";
  }
  return "";
}

void format(SnapshotField f, const sph::Particles& p, std::size_t i, char* buf, std::size_t size) {
  double S[9], w[9];
  switch (f) {
    case SnapshotField::velocity: std::snprintf(buf, size, " %.6g %.6g %.6g", p.v[0][i], p.v[1][i], p.v[2][i]); return;
    case SnapshotField::von_mises:
      for (int k = 0; k < 9; ++k) S[k] = p.S[k][i];
      std::snprintf(buf, size, " %.6g", material::von_mises(S));
      return;
    case SnapshotField::plastic_strain:
      for (int k = 0; k < 9; ++k) w[k] = p.w[k][i];
      std::snprintf(buf, size, " %.6g", material::von_mises_strain(w));
      return;
    case SnapshotField::temperature: std::snprintf(buf, size, " %.6g", p.T[i]); return;
    case SnapshotField::density: std::snprintf(buf, size, " %.8g", p.rho[i]); return;
    case SnapshotField::pressure: std::snprintf(buf, size, " %.6g", p.P[i]); return;
  }
}
}  // namespace

void write_snapshot_xyz(const std::string& path, const sph::Particles& p, double time,
                        const std::vector<SnapshotField>& fields) {
  write_text_atomically(path, [&](std::ostream& o) {
    o << p.n << "\n";
    std::string props = "species:S:1:pos:R:3";
    for (const SnapshotField f : fields) props += property(f);
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.9g", time);
    o << "Properties=" << props << " Time=" << buf << " units=SI(m,s,kg,Pa,K)\n";
    for (std::size_t i = 0; i < p.n; ++i) {
      std::snprintf(buf, sizeof buf, "Cu %.9g %.9g %.9g", p.x[0][i], p.x[1][i], p.x[2][i]);
      o << buf;
      for (const SnapshotField f : fields) {
        format(f, p, i, buf, sizeof buf);
        o << buf;
      }
      o << "\n";
    }
  });
}

}  // namespace annsph::io
