#include "snapshot_xyz.hpp"

#include <cstdio>

#include "annsph/common/atomic_file.hpp"

namespace annsph::io {

void write_snapshot_xyz(const std::string& path, const sph::Particles& p, double time,
                        const std::vector<SnapshotField>& fields) {
  write_text_atomically(path, [&](std::ostream& o) {
    o << p.n << "\n";
    std::string props = "species:S:1:pos:R:3";
    for (const SnapshotField f : fields)
      props += std::string(":") + info(f).label + ":R:" + std::to_string(info(f).components);
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.9g", time);
    o << "Properties=" << props << " Time=" << buf << " units=SI(m,s,kg,Pa,K)\n";
    double v[3];
    for (std::size_t i = 0; i < p.n; ++i) {
      std::snprintf(buf, sizeof buf, "Cu %.9g %.9g %.9g", p.x[0][i], p.x[1][i], p.x[2][i]);
      o << buf;
      for (const SnapshotField f : fields) {
        value(f, p, i, v);
        const char* fmt = f == SnapshotField::density ? " %.8g" : " %.6g";  // density: two more digits, its changes are small
        for (int c = 0; c < info(f).components; ++c) {
          std::snprintf(buf, sizeof buf, fmt, v[c]);
          o << buf;
        }
      }
      o << "\n";
    }
  });
}

}  // namespace annsph::io
