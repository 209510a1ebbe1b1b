#include "snapshot_h5.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "annsph/common/atomic_file.hpp"

namespace annsph::io {
namespace fs = std::filesystem;
namespace {

std::string data_item(const std::string& h5_name, const std::string& dset, std::uint64_t n, int components) {
  std::ostringstream o;
  o << "<DataItem Dimensions=\"" << n << (components > 1 ? " " + std::to_string(components) : std::string())
    << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5_name << ":" << dset << "</DataItem>";
  return o.str();
}

// One snapshot as an XDMF grid: points (one vertex cell each) with the fields as node attributes.
std::string grid(const std::string& h5_name, const std::string& name, std::uint64_t n, double time,
                 const std::vector<SnapshotField>& fields) {
  char t[32];
  std::snprintf(t, sizeof t, "%.17g", time);
  std::ostringstream o;
  o << "    <Grid Name=\"" << name << "\" GridType=\"Uniform\">\n"
    << "      <Time Value=\"" << t << "\"/>\n"
    << "      <Information Name=\"units\" Value=\"SI: time s, position m; attribute names carry their units "
       "(plastic_strain_vM: von Mises equivalent, 1)\"/>\n"
    << "      <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\"/>\n"
    << "      <Geometry GeometryType=\"XYZ\">\n        " << data_item(h5_name, "/position", n, 3)
    << "\n      </Geometry>\n";
  for (const SnapshotField f : fields) {
    const auto fi = info(f);
    o << "      <Attribute Name=\"" << fi.label << "\" AttributeType=\"" << (fi.components == 3 ? "Vector" : "Scalar")
      << "\" Center=\"Node\">\n        " << data_item(h5_name, std::string("/") + fi.name, n, fi.components)
      << "\n      </Attribute>\n";
  }
  o << "    </Grid>\n";
  return o.str();
}

const char* kHead = "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"3.0\">\n  <Domain>\n";
const char* kTail = "  </Domain>\n</Xdmf>\n";
}  // namespace

void write_snapshot_h5(const std::string& path, const parallel::Comm& c, const sph::Particles& p,
                       const OwnedParticles& owned, double time, long step, const std::vector<SnapshotField>& fields) {
  write_atomically_collective(c, path, [&](const std::string& tmp) {
    auto f = create_shared(tmp, c);
    write_particle_field(f, c, "/position", owned, 3, [&](std::size_t i, double* out) {
      for (int d = 0; d < 3; ++d) out[d] = p.x[d][i];
    }, "m");
    for (const SnapshotField field : fields) {
      const auto fi = info(field);
      write_particle_field(f, c, std::string("/") + fi.name, owned, fi.components,
                           [&](std::size_t i, double* out) { value(field, p, i, out); }, fi.units);
    }
    f.set_attr("/", "time_s", time);
    f.set_attr("/", "step", static_cast<double>(step));
    f.set_attr("/", "particles", static_cast<double>(owned.total));
    f.set_attr("/", "units", "SI: m, s, kg, Pa, K (each dataset's units attribute)");
  });
  if (c.rank() != 0) return;
  const fs::path h5(path);
  const std::string stem = h5.stem().string();
  fs::path xmf = h5;
  xmf.replace_extension(".xmf");
  write_text_atomically(xmf, [&](std::ostream& o) {
    o << kHead << grid(h5.filename().string(), stem, owned.total, time, fields) << kTail;
  });
}

void write_snapshot_series_xdmf(const std::string& folder) {
  struct Entry {
    double time;
    std::string name, grid;
  };
  std::vector<Entry> entries;
  for (const auto& e : fs::directory_iterator(folder)) {
    const std::string n = e.path().filename().string();
    if (e.path().extension() != ".xmf" || (n.rfind("snap_", 0) != 0 && n != "final.xmf")) continue;
    const std::string text = read_text_file(e.path());
    const auto g0 = text.find("    <Grid "), g1 = text.rfind("    </Grid>");
    const auto t0 = text.find("<Time Value=\"");
    if (g0 == std::string::npos || g1 == std::string::npos || t0 == std::string::npos) continue;  // not ours
    entries.push_back({std::stod(text.substr(t0 + 13)), n, text.substr(g0, g1 + 12 - g0)});
  }
  std::sort(entries.begin(), entries.end(),
            [](const Entry& a, const Entry& b) { return a.time != b.time ? a.time < b.time : a.name > b.name; });
  // final.xmf at the time of the last snap_ is the same state twice: the series keeps the snap_ one
  entries.erase(std::unique(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.time == b.time; }),
                entries.end());
  write_text_atomically(fs::path(folder) / "snapshots.xmf", [&](std::ostream& o) {
    o << kHead << "    <Grid Name=\"snapshots\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& e : entries) {
      std::istringstream in(e.grid);  // nested one level deeper
      for (std::string line; std::getline(in, line);) o << "  " << line << "\n";
    }
    o << "    </Grid>\n" << kTail;
  });
}

}  // namespace annsph::io
