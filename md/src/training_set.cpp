#include "training_set.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "annsph/common/atomic_file.hpp"
#include "annsph/common/error.hpp"
#include "annsph/common/hdf5_io.hpp"
#include "annsph/common/provenance.hpp"
#include "curve_reduction.hpp"

namespace annsph::md {

std::string RunKey::name() const {
  return "T" + std::to_string(static_cast<long>(std::lround(T_K))) + "K_" + to_string(branch);
}

void write_part(const std::string& path, const RunKey& key, const Curve& c, const std::string& hash) {
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    auto f = h5::File::create(tmp.string());
    f.write("/strain", c.strain, "1 (engineering, each box edge)");
    f.write("/rho", c.rho, "kg/m^3");
    f.write("/E", c.E, "J/kg");
    f.write("/P", c.P, "Pa");
    f.write("/T", c.T, "K");
    f.set_attr("/", "config_hash", hash);
    f.set_attr("/", "run", key.name());
    f.set_attr("/", "rho0_kg_m3", c.rho0);
    f.set_attr("/", "natoms", c.natoms);
    f.set_attr("/", "atom_steps", c.atom_steps);
    f.set_attr("/", "wall_s", c.wall_s);
  });
}

bool part_is_current(const std::string& path, const std::string& hash) {
  if (!std::filesystem::exists(path)) return false;
  const auto f = h5::File::open_read(path);
  if (f.attr_string("/", "config_hash") != hash)
    throw InputError(path + ": made by a different config; use --force to recompute, or another --out");
  return true;
}

Curve read_part(const std::string& path) {
  const auto f = h5::File::open_read(path);
  Curve c;
  c.strain = f.read("/strain");
  c.rho = f.read("/rho");
  c.E = f.read("/E");
  c.P = f.read("/P");
  c.T = f.read("/T");
  c.rho0 = f.attr_double("/", "rho0_kg_m3");
  c.natoms = f.attr_double("/", "natoms");
  c.atom_steps = f.attr_double("/", "atom_steps");
  c.wall_s = f.attr_double("/", "wall_s");
  return c;
}

void write_reference(const std::string& path, const StaticReference& r, const std::string& hash) {
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    auto f = h5::File::create(tmp.string());
    f.set_attr("/", "config_hash", hash);
    f.set_attr("/", "a0_m", r.a0_m);
    f.set_attr("/", "E0_J_per_atom", r.E0_J_per_atom);
    f.set_attr("/", "natoms", r.natoms);
  });
}

StaticReference read_reference(const std::string& path) {
  const auto f = h5::File::open_read(path);
  return {f.attr_double("/", "a0_m"), f.attr_double("/", "E0_J_per_atom"), f.attr_double("/", "natoms")};
}

namespace {
struct Isotherm {
  std::vector<double> strain, rho, E, P, T, K;
};

// Tension branch reversed up to cavitation, then compression: one curve ordered by density,
// so the least-squares K near zero pressure uses points on both sides.
Isotherm join(const Curve& tension, const Curve& compression, int fit_points) {
  Isotherm iso;
  const long cut = cavitation_cut(tension.P, 0.25 * 1e9);
  for (long i = cut - 1; i >= 0; --i) {
    iso.strain.push_back(tension.strain[i]);
    iso.rho.push_back(tension.rho[i]);
    iso.E.push_back(tension.E[i]);
    iso.P.push_back(tension.P[i]);
    iso.T.push_back(tension.T[i]);
  }
  for (size_t i = 0; i < compression.P.size(); ++i) {
    iso.strain.push_back(compression.strain[i]);
    iso.rho.push_back(compression.rho[i]);
    iso.E.push_back(compression.E[i]);
    iso.P.push_back(compression.P[i]);
    iso.T.push_back(compression.T[i]);
  }
  iso.K = bulk_modulus_least_squares(iso.rho, iso.P, fit_points);
  return iso;
}
}  // namespace

MergeSummary merge_parts(const std::string& out, const std::string& parts_dir, const MdConfig& c,
                         const StaticReference& ref, const std::vector<RunKey>& runs, int lammps_version) {
  MergeSummary sum;
  write_atomically(out, [&](const std::filesystem::path& tmp) {
    auto f = h5::File::create(tmp.string());
    std::vector<double> d[2][5];  // [training|validation][rho E P T K]
    double natoms = 0;
    for (const RunKey& k : runs) {
      if (k.branch != Branch::Compression) continue;
      RunKey tk = k;
      tk.branch = Branch::Tension;
      const Curve comp = read_part(parts_dir + "/" + k.name() + ".h5");
      const Curve tens = read_part(parts_dir + "/" + tk.name() + ".h5");
      natoms = comp.natoms;
      const Isotherm iso = join(tens, comp, c.fit_points);
      const std::string g = std::string(k.validation ? "/validation/isotherms/" : "/isotherms/") + "T" +
                            std::to_string(static_cast<long>(std::lround(k.T_K))) + "K";
      f.write(g + "/strain", iso.strain, "1 (engineering, each box edge; < 0 compression)");
      f.write(g + "/rho", iso.rho, "kg/m^3");
      f.write(g + "/E", iso.E, "J/kg");
      f.write(g + "/P", iso.P, "Pa");
      f.write(g + "/T", iso.T, "K");
      f.write(g + "/K", iso.K, "Pa");
      f.set_attr(g, "T_target_K", k.T_K);
      f.set_attr(g, "rho0_kg_m3", comp.rho0);
      auto& dst = d[k.validation ? 1 : 0];
      const std::vector<double>* src[5] = {&iso.rho, &iso.E, &iso.P, &iso.T, &iso.K};
      for (int q = 0; q < 5; ++q) dst[q].insert(dst[q].end(), src[q]->begin(), src[q]->end());
      if (std::fabs(k.T_K - 300) < 1e-9) {
        // zero-pressure point: interpolate rho and K where P changes sign
        for (size_t i = 1; i < iso.P.size(); ++i)
          if ((iso.P[i - 1] <= 0) != (iso.P[i] <= 0)) {
            const double w = -iso.P[i - 1] / (iso.P[i] - iso.P[i - 1]);
            sum.rho0_300K = iso.rho[i - 1] + w * (iso.rho[i] - iso.rho[i - 1]);
            sum.K0_300K = iso.K[i - 1] + w * (iso.K[i] - iso.K[i - 1]);
            break;
          }
      }
    }
    const char* names[5] = {"rho", "E", "P", "T", "K"};
    const char* units[5] = {"kg/m^3", "J/kg", "Pa", "K", "Pa"};
    for (int s = 0; s < 2; ++s) {
      if (d[s][0].empty()) continue;
      for (int q = 0; q < 5; ++q) f.write(std::string(s ? "/validation/dataset/" : "/dataset/") + names[q], d[s][q], units[q]);
    }
    sum.training_pairs = static_cast<long>(d[0][0].size());
    sum.validation_pairs = static_cast<long>(d[1][0].size());
    f.ensure_group("/reference");
    f.set_attr("/reference", "a0_m", ref.a0_m);
    f.set_attr("/reference", "E0_J_per_atom", ref.E0_J_per_atom);
    f.set_attr("/reference", "description", "static 0 K zero-pressure crystal of the same force field; E is measured from it");
    const auto prov = provenance_record("md-isotherms");
    f.set_attr("/", "provenance", prov.dump());
    f.set_attr("/", "config", c.source.dump(2));
    f.set_attr("/", "config_path", c.source_path);
    f.set_attr("/", "potential_file", c.potential_file);
    f.set_attr("/", "potential_sha256", sha256_file(c.potential_file));
    f.set_attr("/", "pair_style", c.pair_style);
    f.set_attr("/", "natoms", natoms);
    f.set_attr("/", "strain_rate_per_s", c.strain_rate_per_s);
    f.set_attr("/", "seed", static_cast<double>(c.seed));
    f.set_attr("/", "lammps_version", static_cast<double>(lammps_version));
    f.set_attr("/", "units", "SI: rho kg/m^3, E J/kg from the static 0 K crystal, P Pa, T K, K Pa");
  });
  return sum;
}

}  // namespace annsph::md
