#include "md_config.hpp"

#include <openssl/evp.h>

#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <system_error>

#include "annsph/common/error.hpp"
#include "annsph/common/json_reader.hpp"
#include "lammps_input.hpp"

namespace annsph::md {
namespace fs = std::filesystem;

namespace {
constexpr double kAmu = 1.66053906660e-27;  // kg

std::string resolve_potential(const std::string& file, const std::string& base_dir, const JsonReader& r) {
  std::vector<fs::path> candidates{fs::path(file), fs::path(base_dir) / file};
  if (const char* env = std::getenv("LAMMPS_POTENTIALS")) candidates.push_back(fs::path(env) / file);
  candidates.push_back(fs::path("/usr/share/lammps/potentials") / file);
  // the overloads with an error code: a name the system refuses (too long, say) is a file not found
  std::error_code ec;
  for (const auto& c : candidates)
    if (fs::is_regular_file(c, ec)) return fs::absolute(c).lexically_normal().string();
  r.fail("file", "an existing potential file (looked as given, beside the config, in $LAMMPS_POTENTIALS and "
                 "/usr/share/lammps/potentials)");
}
}  // namespace

MdConfig md_config_from_json(const nlohmann::json& j, const std::string& name, const std::string& base_dir) {
  const JsonReader r(j, name);
  r.reject_unknown({"description", "elements", "masses_amu", "alloy", "potential", "lattice", "temperatures_K",
                    "validation_temperatures_K", "strain_rate_per_s", "max_pressure_Pa", "max_tension_strain",
                    "timestep_s", "thermostat_damping_s", "barostat_damping_s", "equilibration_s", "block_steps",
                    "sample_every_steps", "fit_points", "smoothing_points", "seed", "ranks_per_run"});
  MdConfig c;
  if (r.has("elements")) {
    c.elements.clear();
    const auto& e = j["elements"];
    if (!e.is_array() || e.empty()) r.fail("elements", "a non-empty array of element names");
    for (const auto& x : e) {
      if (!x.is_string() || !is_element_symbol(x.get<std::string>()))
        throw InputError(r.where("elements") + "/" + std::to_string(c.elements.size()) +
                         ": expected a chemical symbol of the periodic table (\"Cu\", \"Al\", ...), got " +
                         shorten(x.dump()));
      c.elements.push_back(x.get<std::string>());
    }
  }
  c.masses_amu = r.numbers("masses_amu", c.masses_amu);
  if (c.masses_amu.size() != c.elements.size()) r.fail("masses_amu", "one mass per element");
  for (double m : c.masses_amu)
    if (!(m > 0)) r.fail("masses_amu", "positive masses");
  if (auto a = r.optional_child("alloy")) {
    a->reject_unknown({"fractions", "seed"});
    const JsonReader f = a->child("fractions");
    double total = 0;
    for (auto it = f.node().begin(); it != f.node().end(); ++it) {
      bool known = false;
      for (size_t i = 1; i < c.elements.size(); ++i) known |= c.elements[i] == it.key();
      if (!known) f.fail(it.key(), "an element listed in /elements other than the first (the host)");
      const double x = f.in_range(it.key(), 0.0, 1.0);
      c.alloy_fractions[it.key()] = x;
      total += x;
    }
    if (total >= 1.0) a->fail("fractions", "fractions summing to less than 1 (the rest is the host element)");
  }
  const JsonReader pot = r.child("potential");
  pot.reject_unknown({"pair_style", "file"});
  c.pair_style = pot.one_of("pair_style", {"eam/alloy", "adp"}, c.pair_style);
  const std::string given = pot.string("file", c.potential_file);
  if (const std::string why = lammps_path_problem(given); !why.empty()) pot.fail("file", "a file path LAMMPS can take, not " + why);
  c.potential_file = resolve_potential(given, base_dir, pot);
  if (const std::string why = lammps_path_problem(c.potential_file); !why.empty())
    pot.fail("file", "a potential whose absolute path LAMMPS can take, not " + why);
  check_setfl_elements(c.potential_file, c.elements);
  if (auto l = r.optional_child("lattice")) {
    l->reject_unknown({"type", "a0_guess_m", "repeat"});
    l->one_of("type", {"fcc"}, "fcc");
    c.a0_guess_m = l->in_range("a0_guess_m", 1e-10, 1e-9, c.a0_guess_m);
    c.repeat = static_cast<int>(l->integer("repeat", 2, 200, c.repeat));
  }
  auto temps = [&](const char* key, std::vector<double> def, bool allow_empty) {
    auto v = r.numbers(key, def);
    if (v.empty() && !allow_empty) r.fail(key, "at least one temperature");
    for (size_t i = 0; i < v.size(); ++i)
      if (!(v[i] > 0 && v[i] < 5000))
        throw InputError(r.where(key) + "/" + std::to_string(i) + ": expected a temperature in (0, 5000) K, got " +
                         std::to_string(v[i]));
    return v;
  };
  c.temperatures_K = temps("temperatures_K", c.temperatures_K, false);
  c.validation_temperatures_K = temps("validation_temperatures_K", c.validation_temperatures_K, true);
  c.strain_rate_per_s = r.in_range("strain_rate_per_s", 1e6, 1e12, c.strain_rate_per_s);
  c.max_pressure_Pa = r.in_range("max_pressure_Pa", 1e9, 1e12, c.max_pressure_Pa);
  c.max_tension_strain = r.in_range("max_tension_strain", 0.01, 0.5, c.max_tension_strain);
  c.timestep_s = r.in_range("timestep_s", 1e-17, 1e-14, c.timestep_s);
  c.thermostat_damping_s = r.in_range("thermostat_damping_s", 1e-15, 1e-9, c.thermostat_damping_s);
  c.barostat_damping_s = r.in_range("barostat_damping_s", 1e-15, 1e-9, c.barostat_damping_s);
  c.equilibration_s = r.in_range("equilibration_s", 1e-13, 1e-8, c.equilibration_s);
  c.block_steps = static_cast<int>(r.integer("block_steps", 1, 1000000, c.block_steps));
  c.sample_every_steps = static_cast<int>(r.integer("sample_every_steps", 1, 1000000, c.sample_every_steps));
  if (c.block_steps % c.sample_every_steps) r.fail("sample_every_steps", "a divisor of /block_steps");
  c.fit_points = static_cast<int>(r.integer("fit_points", 3, 1000, c.fit_points));
  c.smoothing_points = static_cast<int>(r.integer("smoothing_points", 0, 1000, c.smoothing_points));
  if (c.smoothing_points > 0 && c.smoothing_points < 5)
    r.fail("smoothing_points", "0 (the block values) or at least 5 blocks for a local quadratic");
  c.seed = static_cast<std::uint64_t>(r.integer("seed", 1, 900000000, static_cast<long>(c.seed)));
  c.ranks_per_run = static_cast<int>(r.integer("ranks_per_run", 1, 100000, c.ranks_per_run));
  c.source = j;
  c.source_path = name;
  return c;
}

MdConfig load_md_config(const std::string& path) {
  const auto j = JsonReader::parse_file(path);
  return md_config_from_json(j, path, fs::absolute(path).parent_path().string());
}

double mean_atom_mass_kg(const MdConfig& c) {
  double host = 1.0, m = 0;
  for (size_t i = 1; i < c.elements.size(); ++i) {
    const auto it = c.alloy_fractions.find(c.elements[i]);
    const double x = it == c.alloy_fractions.end() ? 0.0 : it->second;
    host -= x;
    m += x * c.masses_amu[i];
  }
  return (m + host * c.masses_amu[0]) * kAmu;
}

std::string config_hash(const MdConfig& c) {
  nlohmann::json runs = c.source;
  if (runs.is_object()) runs.erase("smoothing_points"), runs.erase("description");
  const std::string text = runs.dump() + "|" + c.potential_file;
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(text.data(), text.size(), md, &len, EVP_sha256(), nullptr);
  std::ostringstream h;
  for (unsigned i = 0; i < len; ++i) h << std::hex << std::setw(2) << std::setfill('0') << int(md[i]);
  return h.str();
}

}  // namespace annsph::md
