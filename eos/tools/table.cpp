#include "table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "annsph/common/atomic_file.hpp"
#include "annsph/common/error.hpp"
#include "annsph/common/hdf5_io.hpp"
#include "annsph/eos/inverse.hpp"

namespace annsph::eos::query {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<double> axis(Range r, int n) {
  std::vector<double> v(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) v[i] = i == n - 1 ? r.max : r.min + r.span() * i / (n - 1);
  return v;
}

// The quantities a table holds besides its axes, per grid kind.
struct Fields {
  std::vector<double> a, b, K;  // (rho, E): P, T, K; (rho, T): E, P, K
  std::vector<std::uint8_t> mask;
};

Fields sample(const AnnEos& eos, bool rho_T, const std::vector<double>& rho, const std::vector<double>& x2) {
  const size_t n = rho.size() * x2.size();
  Fields f;
  f.a.resize(n), f.b.resize(n), f.K.resize(n), f.mask.resize(n);
  if (!rho_T) {
    std::vector<double> r(n), e(n);
    for (size_t i = 0; i < rho.size(); ++i)
      for (size_t j = 0; j < x2.size(); ++j) r[i * x2.size() + j] = rho[i], e[i * x2.size() + j] = x2[j];
    eos.evaluate(r, e, {f.a, f.b, f.K, f.mask});
    return f;
  }
  for (size_t i = 0; i < rho.size(); ++i)
    for (size_t j = 0; j < x2.size(); ++j) {
      const size_t k = i * x2.size() + j;
      try {
        const InverseResult s = solve_E_given_rho_T(eos, rho[i], x2[j]);
        f.a[k] = s.E, f.b[k] = s.state.P, f.K[k] = s.state.K, f.mask[k] = 1;
      } catch (const NoSolutionError&) {
        f.a[k] = f.b[k] = f.K[k] = kNaN;
        f.mask[k] = 0;
      }
    }
  return f;
}

void write_2d(h5::File& f, const std::string& name, hid_t type, const void* data, hsize_t n0, hsize_t n1,
              const std::string& units) {
  const hsize_t dims[2] = {n0, n1};
  h5::Handle space(H5Screate_simple(2, dims, nullptr), H5Sclose);
  h5::Handle d(H5Dcreate2(f.id(), name.c_str(), type, space.id(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (!d || H5Dwrite(d.id(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    throw InputError(f.path() + ": " + name + ": cannot write dataset");
  f.set_attr(name, "units", units);
}

template <class T>
std::vector<T> read_2d(const h5::File& f, const std::string& name, hid_t type, size_t n0, size_t n1) {
  if (!f.exists(name)) throw InputError(f.path() + ": " + name + ": dataset missing (not an eos-query table?)");
  const auto dims = f.shape(name, 2);
  h5::Handle d(H5Dopen2(f.id(), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (dims[0] != n0 || dims[1] != n1)
    throw InputError(f.path() + ": " + name + ": expected a " + std::to_string(n0) + " x " + std::to_string(n1) +
                     " dataset");
  std::vector<T> v(n0 * n1);
  if (H5Dread(d.id(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    throw InputError(f.path() + ": " + name + ": cannot read");
  return v;
}

}  // namespace

bool parse_table_grid(const std::string& s) {
  if (s == "rho,E") return false;
  if (s == "rho,T") return true;
  throw InputError("--grid: expected rho,E or rho,T, got '" + s + "'");
}

TableSpec resolve_axes(const AnnEos& eos, TableSpec spec) {
  if (spec.n_rho < 2 || spec.n_2 < 2) throw InputError("--shape: a table needs at least 2 x 2 nodes");
  if (spec.rho.min == spec.rho.max) spec.rho = eos.rho_box();
  if (spec.second.min == spec.second.max) {
    if (!spec.rho_T) {
      spec.second = eos.E_box();
    } else {  // the temperatures the box reaches, from a coarse sample of it
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (double r : axis(eos.rho_box(), 17))
        for (double e : axis(eos.E_box(), 17)) {
          const double T = eos.evaluate(r, e).T;
          lo = std::min(lo, T), hi = std::max(hi, T);
        }
      spec.second = {lo, hi};
    }
  }
  if (!(spec.rho.max > spec.rho.min) || !(spec.second.max > spec.second.min))
    throw InputError("table axes must have max > min");
  return spec;
}

void write_table(const AnnEos& eos, const TableSpec& spec, const std::string& path) {
  const auto rho = axis(spec.rho, spec.n_rho), x2 = axis(spec.second, spec.n_2);
  const Fields f = sample(eos, spec.rho_T, rho, x2);
  const hsize_t n0 = rho.size(), n1 = x2.size();
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    h5::File out = h5::File::create(tmp.string());
    out.write("/rho", rho, "kg/m^3");
    out.write(spec.rho_T ? "/T" : "/E", x2, spec.rho_T ? "K" : "J/kg");
    const char* names[3] = {spec.rho_T ? "/E" : "/P", spec.rho_T ? "/P" : "/T", "/K"};
    const char* units[3] = {spec.rho_T ? "J/kg" : "Pa", spec.rho_T ? "Pa" : "K", "Pa"};
    write_2d(out, names[0], H5T_NATIVE_DOUBLE, f.a.data(), n0, n1, units[0]);
    write_2d(out, names[1], H5T_NATIVE_DOUBLE, f.b.data(), n0, n1, units[1]);
    write_2d(out, names[2], H5T_NATIVE_DOUBLE, f.K.data(), n0, n1, units[2]);
    write_2d(out, "/in_range", H5T_NATIVE_UINT8, f.mask.data(), n0, n1,
             spec.rho_T ? "1 = solved inside the training box" : "1 = inside the training box");
    out.set_attr("/", "grid", spec.rho_T ? "rho,T" : "rho,E");
    out.set_attr("/", "layout", std::string("2-D datasets [rho][") + (spec.rho_T ? "T" : "E") +
                                    "], row-major; nodes on the axes; interpolate bilinearly");
    out.set_attr("/", "training_box_rho_min_kg_m3", eos.rho_box().min);
    out.set_attr("/", "training_box_rho_max_kg_m3", eos.rho_box().max);
    out.set_attr("/", "training_box_E_min_J_kg", eos.E_box().min);
    out.set_attr("/", "training_box_E_max_J_kg", eos.E_box().max);
    out.set_attr("/", "policy", to_string(eos.policy()));
  });
}

nlohmann::json check_table(const AnnEos& eos, const std::string& path) {
  const h5::File in = h5::File::open_read(path);
  if (!in.has_attr("/", "grid")) throw InputError(path + ": no 'grid' attribute (not an eos-query table?)");
  const bool rho_T = parse_table_grid(in.attr_string("/", "grid"));
  const auto rho = in.read("/rho"), x2 = in.read(rho_T ? "/T" : "/E");
  const size_t n0 = rho.size(), n1 = x2.size();
  const char* names[3] = {rho_T ? "/E" : "/P", rho_T ? "/P" : "/T", "/K"};
  std::vector<double> tab[3];
  for (int q = 0; q < 3; ++q) tab[q] = read_2d<double>(in, names[q], H5T_NATIVE_DOUBLE, n0, n1);
  const auto mask = read_2d<std::uint8_t>(in, "/in_range", H5T_NATIVE_UINT8, n0, n1);

  std::vector<double> rc, xc;
  std::vector<double> interp[3];
  for (size_t i = 0; i + 1 < n0; ++i)
    for (size_t j = 0; j + 1 < n1; ++j) {
      const size_t k[4] = {i * n1 + j, i * n1 + j + 1, (i + 1) * n1 + j, (i + 1) * n1 + j + 1};
      if (!(mask[k[0]] && mask[k[1]] && mask[k[2]] && mask[k[3]])) continue;
      rc.push_back(0.5 * (rho[i] + rho[i + 1]));
      xc.push_back(0.5 * (x2[j] + x2[j + 1]));
      for (int q = 0; q < 3; ++q)  // bilinear at the centre: the mean of the four nodes
        interp[q].push_back(0.25 * (tab[q][k[0]] + tab[q][k[1]] + tab[q][k[2]] + tab[q][k[3]]));
    }
  // The net at the centres (one point per centre, not a grid).
  const size_t nc = rc.size();
  std::vector<double> truth[3] = {std::vector<double>(nc), std::vector<double>(nc), std::vector<double>(nc)};
  std::vector<std::uint8_t> ok(nc, 1);
  if (!rho_T) {
    eos.evaluate(rc, xc, {truth[0], truth[1], truth[2]});
  } else {
    for (size_t c = 0; c < rc.size(); ++c) try {
        const InverseResult s = solve_E_given_rho_T(eos, rc[c], xc[c]);
        truth[0][c] = s.E, truth[1][c] = s.state.P, truth[2][c] = s.state.K;
      } catch (const NoSolutionError&) {
        ok[c] = 0;
      }
  }
  nlohmann::json j = {{"table", path},
                      {"grid", rho_T ? "rho,T" : "rho,E"},
                      {"shape", {n0, n1}},
                      {"definition", "|bilinear(table) - net| at cell centres / (range of the quantity over the table)"}};
  long cells = 0;
  for (auto v : ok) cells += v;
  j["cells_checked"] = cells;
  for (int q = 0; q < 3; ++q) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (size_t k = 0; k < tab[q].size(); ++k)
      if (mask[k]) lo = std::min(lo, tab[q][k]), hi = std::max(hi, tab[q][k]);
    const double range = hi > lo ? hi - lo : 1.0;
    double mx = 0, sum = 0;
    for (size_t c = 0; c < rc.size(); ++c)
      if (ok[c]) {
        const double e = std::fabs(interp[q][c] - truth[q][c]) / range;
        mx = std::max(mx, e), sum += e;
      }
    j[std::string(names[q] + 1)] = {{"max", mx}, {"mean", cells ? sum / cells : 0.0}};
  }
  return j;
}

}  // namespace annsph::eos::query
