#include "snapshot_xyz.hpp"

#include <cstdio>

#include "../material/tensor3.hpp"
#include "annsph/common/atomic_file.hpp"

namespace annsph::io {

void write_snapshot_xyz(const std::string& path, const sph::Particles& p, double time,
                        const std::vector<std::string>& fields) {
  write_text_atomically(path, [&](std::ostream& o) {
    o << p.n << "\n";
    std::string props = "species:S:1:pos:R:3";
    for (const auto& f : fields) {
      if (f == "velocity") props += ":velocity_m_s:R:3";
      else if (f == "von_mises") props += ":von_mises_Pa:R:1";
      else if (f == "plastic_strain") props += ":plastic_strain_vM:R:1";
      else if (f == "temperature") props += ":temperature_K:R:1";
      else if (f == "density") props += ":density_kg_m3:R:1";
      else if (f == "pressure") props += ":pressure_Pa:R:1";
    }
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.9g", time);
    o << "Properties=" << props << " Time=" << buf << " units=SI(m,s,kg,Pa,K)\n";
    for (std::size_t i = 0; i < p.n; ++i) {
      std::snprintf(buf, sizeof buf, "Cu %.9g %.9g %.9g", p.x[0][i], p.x[1][i], p.x[2][i]);
      o << buf;
      double S[9], w[9];
      for (int k = 0; k < 9; ++k) S[k] = p.S[k][i], w[k] = p.w[k][i];
      for (const auto& f : fields) {
        if (f == "velocity") std::snprintf(buf, sizeof buf, " %.6g %.6g %.6g", p.v[0][i], p.v[1][i], p.v[2][i]);
        else if (f == "von_mises") std::snprintf(buf, sizeof buf, " %.6g", material::von_mises(S));
        else if (f == "plastic_strain") std::snprintf(buf, sizeof buf, " %.6g", material::von_mises_strain(w));
        else if (f == "temperature") std::snprintf(buf, sizeof buf, " %.6g", p.T[i]);
        else if (f == "density") std::snprintf(buf, sizeof buf, " %.8g", p.rho[i]);
        else if (f == "pressure") std::snprintf(buf, sizeof buf, " %.6g", p.P[i]);
        o << buf;
      }
      o << "\n";
    }
  });
}

}  // namespace annsph::io
