#include "isotherm_domain.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "annsph/common/error.hpp"
#include "annsph/common/hdf5_io.hpp"

namespace annsph::trainer {

std::vector<IsothermCurve> read_isotherm_curves(const std::string& path, const std::string& prefix) {
  const auto f = h5::File::open_read(path);
  const std::string root = prefix + "/isotherms";
  std::vector<IsothermCurve> out;
  if (!f.exists(root)) return out;
  for (const std::string& name : f.children(root)) {
    if (name.size() < 3 || name.front() != 'T' || name.back() != 'K') continue;
    const std::string g = root + "/" + name;
    IsothermCurve c;
    try {
      c.T_nominal = std::stod(name.substr(1, name.size() - 2));
    } catch (const std::exception&) {
      throw InputError(path + ": " + g + ": expected a group name T<temperature>K");
    }
    if (f.has_attr(g, "T_target_K")) c.T_nominal = f.attr_double(g, "T_target_K");
    std::vector<double>* dst[5] = {&c.rho, &c.E, &c.P, &c.T, &c.K};
    const char* q[5] = {"rho", "E", "P", "T", "K"};
    for (int k = 0; k < 5; ++k) {
      const std::string ds = g + "/" + q[k];
      if (!f.exists(ds)) throw InputError(path + ": " + ds + ": dataset missing");
      *dst[k] = f.read(ds);
      if (dst[k]->size() != dst[0]->size())
        throw InputError(path + ": " + ds + ": has " + std::to_string(dst[k]->size()) + " entries, " + g +
                         "/rho has " + std::to_string(dst[0]->size()));
      for (size_t i = 0; i < dst[k]->size(); ++i)
        if (!std::isfinite((*dst[k])[i]))
          throw InputError(path + ": " + ds + ": entry " + std::to_string(i) + " is not finite");
    }
    std::vector<size_t> idx(c.rho.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return c.rho[a] < c.rho[b]; });
    for (auto* v : dst) {
      std::vector<double> s(v->size());
      for (size_t i = 0; i < idx.size(); ++i) s[i] = (*v)[idx[i]];
      *v = std::move(s);
    }
    if (c.rho.size() >= 2) out.push_back(std::move(c));
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.T_nominal < b.T_nominal; });
  return out;
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const size_t i = std::upper_bound(x.begin(), x.end(), at) - x.begin();
  const double w = (at - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + w * (y[i] - y[i - 1]);
}

DomainPoints between_isotherms(const std::vector<IsothermCurve>& curves, const std::vector<double>& fractions,
                               int per_gap) {
  DomainPoints d;
  for (size_t k = 1; k < curves.size(); ++k) {
    const IsothermCurve &a = curves[k - 1], &b = curves[k];
    const double lo = std::max(a.rho.front(), b.rho.front()), hi = std::min(a.rho.back(), b.rho.back());
    if (!(hi > lo)) continue;
    const int n = per_gap > 0 ? per_gap : static_cast<int>((a.rho.size() + b.rho.size()) / 2);
    for (int i = 0; i < n; ++i) {
      const double rho = lo + (hi - lo) * (i + 0.5) / n;
      const double Ea = interpolate(a.rho, a.E, rho), Eb = interpolate(b.rho, b.E, rho);
      const double Pa = interpolate(a.rho, a.P, rho), Pb = interpolate(b.rho, b.P, rho);
      const double gamma = Eb > Ea ? (Pb - Pa) / (rho * (Eb - Ea)) : std::nan("");
      for (double f : fractions) {
        d.rho.push_back(rho);
        d.E.push_back(Ea + f * (Eb - Ea));
        d.gamma.push_back(gamma);
      }
    }
  }
  return d;
}

DomainPoints read_grueneisen(const std::string& path) {
  const auto f = h5::File::open_read(path);
  DomainPoints d;
  if (!f.exists("/grueneisen")) return d;
  for (const char* q : {"rho", "E", "Gamma"})
    if (!f.exists(std::string("/grueneisen/") + q))
      throw InputError(path + ": /grueneisen/" + q + ": dataset missing");
  d.rho = f.read("/grueneisen/rho");
  d.E = f.read("/grueneisen/E");
  d.gamma = f.read("/grueneisen/Gamma");
  if (d.E.size() != d.rho.size() || d.gamma.size() != d.rho.size())
    throw InputError(path + ": /grueneisen/{rho,E,Gamma}: datasets of different lengths");
  for (size_t i = 0; i < d.rho.size(); ++i)
    if (!std::isfinite(d.rho[i]) || !std::isfinite(d.E[i]) || !std::isfinite(d.gamma[i]))
      throw InputError(path + ": /grueneisen: entry " + std::to_string(i) + " is not finite");
  return d;
}

}  // namespace annsph::trainer
