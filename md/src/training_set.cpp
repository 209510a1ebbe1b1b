#include "training_set.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <system_error>
#include <utility>

#include "annsph/common/atomic_file.hpp"
#include "annsph/common/error.hpp"
#include "annsph/common/hdf5_io.hpp"
#include "annsph/common/provenance.hpp"
#include "annsph/common/training_set_schema.hpp"
#include "curve_reduction.hpp"
#include "curve_smoothing.hpp"
#include "grueneisen_data.hpp"

namespace annsph::md {

std::string RunKey::name() const {
  return "T" + std::to_string(static_cast<long>(std::lround(T_K))) + "K_" + to_string(branch);
}

namespace {
// Part files are a cache of finished runs in the md stage's own layout; a part written in
// another layout is refused (like one from another config) rather than misread.
constexpr double kPartFormat = 2;
constexpr const char* kPartFormatAttr = "part_format";

struct RawColumn {
  const char* name;
  const char* units;
  std::vector<double> RawBlocks::*member;
};
constexpr RawColumn kRawColumns[] = {
    {"P", "Pa (virial + kinetic part at the block's kinetic temperature)", &RawBlocks::P},
    {"P_virial", "Pa", &RawBlocks::P_virial},
    {"T", "K (the block's kinetic temperature)", &RawBlocks::T},
    {"E", "J/kg (the block's potential + kinetic energy, from the static 0 K crystal)", &RawBlocks::E},
    {"PE", "J/kg (potential energy from the static 0 K crystal)", &RawBlocks::PE},
    {"KE", "J/kg", &RawBlocks::KE},
};
}  // namespace

void write_part(const std::string& path, const RunKey& key, const Curve& c, const std::string& hash) {
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    auto f = h5::File::create(tmp.string());
    f.write("/strain", c.strain, "1 (engineering, each box edge)");
    f.write("/rho", c.rho, "kg/m^3");
    f.write("/E", c.E, "J/kg");
    f.write("/P", c.P, "Pa");
    f.write("/T", c.T, "K");
    for (const RawColumn& col : kRawColumns) f.write(std::string("/raw/") + col.name, c.raw.*col.member, col.units);
    f.set_attr("/", "config_hash", hash);
    f.set_attr("/", kPartFormatAttr, kPartFormat);
    f.set_attr("/", "run", key.name());
    f.set_attr("/", "rho0_kg_m3", c.rho0);
    f.set_attr("/", "natoms", c.natoms);
    f.set_attr("/", "atom_steps", c.atom_steps);
    f.set_attr("/", "wall_s", c.wall_s);
  });
}

bool part_is_current(const std::string& path, const std::string& hash) {
  std::error_code ec;  // a name the system refuses is no finished part; writing it reports the name
  if (!std::filesystem::exists(path, ec)) return false;
  const auto f = h5::File::open_read(path);
  if (f.attr_string("/", "config_hash") != hash)
    throw InputError(path + ": made by a different config; use --force to recompute, or another --out");
  if (!f.has_attr("/", "run")) return true;  // the static reference: its layout has not changed
  const double format = f.has_attr("/", kPartFormatAttr) ? f.attr_double("/", kPartFormatAttr) : 1;
  if (format != kPartFormat)
    throw InputError(path + ": written in part format " + std::to_string(static_cast<int>(format)) + ", this md-isotherms writes " +
                     std::to_string(static_cast<int>(kPartFormat)) + "; use --force to recompute, or another --out");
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
  for (const RawColumn& col : kRawColumns) c.raw.*col.member = f.read(std::string("/raw/") + col.name);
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
namespace ts = training_set;

constexpr int kNoisePoints = 21;  // local quadratic over this many blocks: the smooth curve
constexpr int kNoiseDegree = 2;
constexpr int kGrueneisenStride = 5;  // one Gamma point every 5 blocks of the colder isotherm

struct Isotherm {
  double T_K = 0;
  std::vector<double> strain, rho, E, P, T, K;  // what the net is trained on
  std::vector<double> E_block, P_block;         // the canonical estimators per block, before any smoothing
  RawBlocks raw;
  std::vector<double> K_raw;  // K from the raw block pressures: only for the noise figures
};

// The local quadratic over the `npoints` nearest blocks at every block's density (model.md §8.6).
std::vector<double> smoothed(const std::vector<double>& rho, const std::vector<double>& y, int npoints) {
  std::vector<double> s(y.size());
  for (size_t i = 0; i < y.size(); ++i) s[i] = local_polynomial(rho, y, rho[i], npoints, kNoiseDegree);
  return s;
}

// Tension branch reversed up to cavitation, then compression: one curve ordered by density,
// so the least-squares K near zero pressure uses points on both sides.
Isotherm join(double T_K, const Curve& tension, const Curve& compression, int fit_points, int smoothing_points) {
  Isotherm iso;
  iso.T_K = T_K;
  auto take = [&](const Curve& c, long i) {
    iso.strain.push_back(c.strain[i]);
    iso.rho.push_back(c.rho[i]);
    iso.E.push_back(c.E[i]);
    iso.P.push_back(c.P[i]);
    iso.T.push_back(c.T[i]);
    for (const RawColumn& col : kRawColumns) (iso.raw.*col.member).push_back((c.raw.*col.member)[i]);
  };
  for (long i = cavitation_cut(tension.P, CavitationRule{}) - 1; i >= 0; --i) take(tension, i);
  for (long i = 0; i < static_cast<long>(compression.P.size()); ++i) take(compression, i);
  iso.E_block = iso.E, iso.P_block = iso.P;
  iso.K = bulk_modulus_least_squares(iso.rho, iso.P_block, fit_points);
  iso.K_raw = bulk_modulus_least_squares(iso.rho, iso.raw.P, fit_points);
  if (smoothing_points > 0 && iso.rho.size() > static_cast<size_t>(kNoiseDegree)) {
    iso.E = smoothed(iso.rho, iso.E_block, smoothing_points);
    iso.P = smoothed(iso.rho, iso.P_block, smoothing_points);
  }
  return iso;
}

// Scatter of each quantity about its smooth curve along the isotherm (curve_smoothing.hpp),
// for the canonical estimators per block (before any smoothing) and for the raw block values.
nlohmann::json isotherm_noise(const Isotherm& iso) {
  const auto noise = [&](const std::vector<double>& y) { return local_fit_noise(iso.rho, y, kNoisePoints, kNoiseDegree); };
  double dT = 0;  // mean kinetic minus nominal temperature: a lagging thermostat would show here
  for (double t : iso.raw.T) dT += (t - iso.T_K) / static_cast<double>(iso.raw.T.size());
  return {{"P_Pa", noise(iso.P_block)},   {"E_J_per_kg", noise(iso.E_block)}, {"T_K", noise(iso.T)},
          {"K_Pa", noise(iso.K)},         {"raw_P_Pa", noise(iso.raw.P)},   {"raw_E_J_per_kg", noise(iso.raw.E)},
          {"raw_T_K", noise(iso.raw.T)},  {"raw_K_Pa", noise(iso.K_raw)},   {"raw_T_minus_nominal_K", dT}};
}

void write_isotherm(h5::File& f, const std::string& g, const Isotherm& iso, const Curve& comp, const nlohmann::json& noise,
                    int smoothing_points) {
  f.write(g + "/strain", iso.strain, "1 (engineering, each box edge; < 0 compression)");
  f.write(g + "/" + ts::kRho.name, iso.rho, ts::kRho.units);
  f.write(g + "/" + ts::kE.name, iso.E, ts::kE.units);
  f.write(g + "/" + ts::kP.name, iso.P, ts::kP.units);
  f.write(g + "/" + ts::kT.name, iso.T, ts::kT.units);
  f.write(g + "/" + ts::kK.name, iso.K, ts::kK.units);
  for (const RawColumn& col : kRawColumns) f.write(g + "/raw/" + col.name, iso.raw.*col.member, col.units);
  if (smoothing_points > 0) {
    f.write(g + "/block/" + ts::kE.name, iso.E_block, ts::kE.units);
    f.write(g + "/block/" + ts::kP.name, iso.P_block, ts::kP.units);
    f.set_attr(g + "/block", "description",
               "the canonical estimators per block before smoothing; the isotherm's E and P are their local quadratic "
               "in rho over the smoothing_points nearest blocks, evaluated at each block's rho");
  }
  f.set_attr(g, "smoothing_points", static_cast<double>(smoothing_points));
  f.set_attr(g + "/raw", "description",
             "block averages as measured; the isotherm's rho E P T K are the canonical estimators at T_target_K: "
             "E = <PE>/N - E0 + 3/2 k_B T, P = <P_virial> + N k_B T / V, T = T_target_K");
  f.set_attr(g, "T_target_K", iso.T_K);
  f.set_attr(g, "rho0_kg_m3", comp.rho0);
  for (const auto& [key, v] : noise.items()) f.set_attr(g, "noise_" + key, v.get<double>());
}

std::vector<IsothermView> views(const std::vector<Isotherm>& isos, bool raw) {
  std::vector<IsothermView> v;
  for (const Isotherm& i : isos) v.push_back({i.T_K, &i.rho, raw ? &i.raw.E : &i.E_block, raw ? &i.raw.P : &i.P_block});
  std::sort(v.begin(), v.end(), [](const IsothermView& a, const IsothermView& b) { return a.T_K < b.T_K; });
  return v;
}

// Gamma between neighbouring training isotherms from their smooth curves; its noise from the
// unsmoothed (block-interpolated) differences, canonical against raw.
nlohmann::json write_grueneisen(h5::File& f, const std::vector<Isotherm>& isos) {
  const GrueneisenData g = grueneisen_from_isotherms(views(isos, false), kNoisePoints, kNoiseDegree, kGrueneisenStride);
  const std::string G = ts::kGrueneisenGroup;
  const std::vector<double>* cols[6] = {&g.rho, &g.E, &g.P, &g.Gamma, &g.T_low, &g.T_high};
  for (size_t q = 0; q < ts::kGrueneisenQuantities.size(); ++q)
    f.write(G + "/" + ts::kGrueneisenQuantities[q].name, *cols[q], ts::kGrueneisenQuantities[q].units);
  f.set_attr(G, "description",
             "Gamma = (1/rho) dP/dE at fixed rho: (P_high - P_low) / (rho (E_high - E_low)) between neighbouring "
             "training isotherms T_low < T_high, each evaluated at rho by a local quadratic over its 21 nearest "
             "blocks; E and P are the two isotherms' mean there");
  auto pointwise_noise = [&](bool raw) {
    const GrueneisenData p = grueneisen_from_isotherms(views(isos, raw), 2, 1, 1);
    double ss = 0;
    long n = 0;
    for (size_t a = 0; a < p.rho.size();) {  // one pair of isotherms at a time
      size_t b = a;
      while (b < p.rho.size() && p.T_low[b] == p.T_low[a]) ++b;
      const std::vector<double> r(p.rho.begin() + a, p.rho.begin() + b), G(p.Gamma.begin() + a, p.Gamma.begin() + b);
      const double s = local_fit_noise(r, G, kNoisePoints, kNoiseDegree);
      ss += s * s * static_cast<double>(b - a), n += static_cast<long>(b - a);
      a = b;
    }
    return n ? std::sqrt(ss / n) : 0.0;
  };
  const nlohmann::json noise = {{"pointwise_Gamma", pointwise_noise(false)}, {"raw_pointwise_Gamma", pointwise_noise(true)}};
  for (const auto& [key, v] : noise.items()) f.set_attr(G, "noise_" + key, v.get<double>());
  return noise;
}

// The 300 K zero-pressure point: rho and K interpolated where P changes sign.
void zero_pressure_point(const Isotherm& iso, MergeSummary& sum) {
  for (size_t i = 1; i < iso.P.size(); ++i)
    if ((iso.P[i - 1] <= 0) != (iso.P[i] <= 0)) {
      const double w = -iso.P[i - 1] / (iso.P[i] - iso.P[i - 1]);
      sum.rho0_300K = iso.rho[i - 1] + w * (iso.rho[i] - iso.rho[i - 1]);
      sum.K0_300K = iso.K[i - 1] + w * (iso.K[i] - iso.K[i - 1]);
      return;
    }
}

void write_pairs(h5::File& f, const std::string& group, const std::vector<Isotherm>& isos) {
  if (isos.empty()) return;
  const std::pair<ts::Quantity, std::vector<double> Isotherm::*> cols[] = {
      {ts::kRho, &Isotherm::rho}, {ts::kE, &Isotherm::E}, {ts::kP, &Isotherm::P}, {ts::kT, &Isotherm::T}, {ts::kK, &Isotherm::K}};
  static_assert(std::size(cols) == ts::kPairQuantities.size());
  for (const auto& [q, member] : cols) {
    std::vector<double> all;
    for (const Isotherm& i : isos) all.insert(all.end(), (i.*member).begin(), (i.*member).end());
    f.write(group + "/" + q.name, all, q.units);
  }
}

void write_metadata(h5::File& f, const MdConfig& c, const StaticReference& ref, double natoms, int lammps_version) {
  f.ensure_group("/reference");
  f.set_attr("/reference", "a0_m", ref.a0_m);
  f.set_attr("/reference", "E0_J_per_atom", ref.E0_J_per_atom);
  f.set_attr("/reference", "description", "static 0 K zero-pressure crystal of the same force field; E is measured from it");
  f.set_attr("/", ts::kFormatVersionAttr, static_cast<double>(ts::kFormatVersion));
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
  f.set_attr("/", "units", "SI: rho kg/m^3, E J/kg from the static 0 K crystal, P Pa, T K, K Pa, Gamma 1");
  f.set_attr("/", "estimators",
             "canonical at the thermostat's T: T = T_target; E = <PE>/N - E0 + 3/2 k_B T per atom (classical "
             "equipartition); P = <P_virial> + N k_B T / V. The measured block values are under <isotherm>/raw/" +
                 std::string(c.smoothing_points > 0
                                 ? "; E and P then smoothed along each isotherm by a local quadratic in rho over the " +
                                       std::to_string(c.smoothing_points) +
                                       " nearest blocks (the per-block estimators under <isotherm>/block/; K from those)"
                                 : ""));
  f.set_attr("/", "smoothing_points", static_cast<double>(c.smoothing_points));
}
}  // namespace

MergeSummary merge_parts(const std::string& out, const std::string& parts_dir, const MdConfig& c,
                         const StaticReference& ref, const std::vector<RunKey>& runs, int lammps_version) {
  MergeSummary sum;
  write_atomically(out, [&](const std::filesystem::path& tmp) {
    auto f = h5::File::create(tmp.string());
    std::vector<Isotherm> sets[2];  // training, validation
    nlohmann::json noise = nlohmann::json::object();
    double natoms = 0;
    for (const RunKey& k : runs) {
      if (k.branch != Branch::Compression) continue;
      RunKey tk = k;
      tk.branch = Branch::Tension;
      const Curve comp = read_part(parts_dir + "/" + k.name() + ".h5");
      const Curve tens = read_part(parts_dir + "/" + tk.name() + ".h5");
      natoms = comp.natoms;
      Isotherm iso = join(k.T_K, tens, comp, c.fit_points, c.smoothing_points);
      const std::string name = "T" + std::to_string(static_cast<long>(std::lround(k.T_K))) + "K";
      const nlohmann::json n = isotherm_noise(iso);
      noise[(k.validation ? "validation/" : "") + name] = n;
      write_isotherm(f, std::string(k.validation ? ts::kValidationIsotherms : ts::kIsotherms) + "/" + name, iso, comp, n,
                     c.smoothing_points);
      if (std::fabs(k.T_K - 300) < 1e-9) zero_pressure_point(iso, sum);
      sets[k.validation ? 1 : 0].push_back(std::move(iso));
    }
    write_pairs(f, ts::kTrainingGroup, sets[0]);
    write_pairs(f, ts::kValidationGroup, sets[1]);
    for (int s = 0; s < 2; ++s)
      for (const Isotherm& i : sets[s]) (s ? sum.validation_pairs : sum.training_pairs) += static_cast<long>(i.rho.size());
    noise["grueneisen"] = write_grueneisen(f, sets[0]);
    sum.noise = noise;
    f.set_attr("/", "noise", noise.dump());
    f.set_attr("/", "noise_definition",
               "RMS residual of each block value about a local quadratic in rho over its 21 nearest other blocks "
               "along the isotherm (SI units as in the key); raw_* for the measured block values, the others for "
               "the canonical estimators; grueneisen: the same for Gamma from block-interpolated differences");
    write_metadata(f, c, ref, natoms, lammps_version);
  });
  return sum;
}

}  // namespace annsph::md
