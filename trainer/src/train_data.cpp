#include "train_data.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "annsph/common/error.hpp"
#include "annsph/common/hdf5_io.hpp"
#include "annsph/common/training_set_schema.hpp"

namespace annsph::trainer {

RawSet read_raw_set(const std::string& path, const std::string& group, bool required) {
  namespace ts = training_set;
  const auto f = h5::File::open_read(path);
  // files without the attribute are version 1, whose /dataset layout is the same
  if (f.has_attr("/", ts::kFormatVersionAttr)) {
    const double v = f.attr_double("/", ts::kFormatVersionAttr);
    if (!(v >= 1 && v <= ts::kFormatVersion))
      throw InputError(path + ": attribute /" + ts::kFormatVersionAttr + " is " + std::to_string(std::lround(v)) +
                       ", expected 1 to " + std::to_string(ts::kFormatVersion) + " (a newer md-isotherms wrote it?)");
  }
  RawSet d;
  if (!f.exists(group)) {
    if (required) throw InputError(path + ": " + group + ": group missing (expected the md stage's training set)");
    return d;
  }
  std::vector<double>* dst[5] = {&d.rho, &d.E, &d.P, &d.T, &d.K};
  for (size_t q = 0; q < ts::kPairQuantities.size(); ++q) {
    const ts::Quantity& qty = ts::kPairQuantities[q];
    const std::string ds = group + "/" + qty.name;
    if (!f.exists(ds)) throw InputError(path + ": " + ds + ": dataset missing");
    *dst[q] = f.read(ds);
    if (f.has_attr(ds, ts::kUnitsAttr) && f.attr_string(ds, ts::kUnitsAttr) != qty.units)
      throw InputError(path + ": " + ds + ": units are '" + f.attr_string(ds, ts::kUnitsAttr) + "', expected '" + qty.units + "'");
    for (size_t i = 0; i < dst[q]->size(); ++i)
      if (!std::isfinite((*dst[q])[i]))
        throw InputError(path + ": " + ds + ": entry " + std::to_string(i) + " is not finite");
    if (dst[q]->size() != d.rho.size())
      throw InputError(path + ": " + ds + ": has " + std::to_string(dst[q]->size()) + " entries, " + group +
                       "/rho has " + std::to_string(d.rho.size()));
  }
  if (required && d.rho.size() < 4)
    throw InputError(path + ": " + group + ": has " + std::to_string(d.rho.size()) +
                     " pairs; at least 4 are needed to train (train, held-out and a range)");
  for (size_t i = 0; i < d.rho.size(); ++i)
    if (!(d.rho[i] > 0)) throw InputError(path + ": " + group + "/rho: entry " + std::to_string(i) + " is not positive");
  return d;
}

Normaliser Normaliser::from_data(const RawSet& d, double pad) {
  auto range = [](const std::vector<double>& v) {
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    return eos::Range{*lo, *hi};
  };
  if (d.rho.empty()) throw InputError("training set: no pairs; nothing to fit");
  Normaliser n;
  for (const auto* v : {&d.rho, &d.E}) {
    const eos::Range r = range(*v);
    if (!(r.max > r.min)) throw InputError("training set: an input is constant; nothing to fit");
    n.in.push_back(r);
  }
  for (const auto* v : {&d.P, &d.T, &d.K}) {
    eos::Range r = range(*v);
    if (!(r.max > r.min)) r = {r.min - 0.5 * std::fabs(r.min) - 1, r.max + 0.5 * std::fabs(r.max) + 1};
    n.out_data.push_back(r);
    n.out.push_back({r.min - pad * r.span(), r.max + pad * r.span()});
  }
  return n;
}

Batch normalise(const RawSet& d, const Normaliser& nz) {
  Batch b;
  const long n = d.size();
  b.X.resize(2, n);
  b.Y.resize(3, n);
  const std::vector<double>* in[2] = {&d.rho, &d.E};
  const std::vector<double>* out[3] = {&d.P, &d.T, &d.K};
  for (long s = 0; s < n; ++s) {
    for (int i = 0; i < 2; ++i) b.X(i, s) = ((*in[i])[s] - nz.in[i].min) / nz.in[i].span();
    for (int o = 0; o < 3; ++o) b.Y(o, s) = ((*out[o])[s] - nz.out[o].min) / nz.out[o].span();
  }
  return b;
}

void split(const Batch& all, double frac, std::uint64_t seed, Batch& train, Batch& held) {
  const long n = all.n();
  std::vector<long> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  std::mt19937_64 rng(seed);
  for (long i = n - 1; i > 0; --i) std::swap(idx[i], idx[rng() % (i + 1)]);  // portable Fisher-Yates
  const long nh = std::lround(frac * n);
  held.X.resize(2, nh), held.Y.resize(3, nh);
  train.X.resize(2, n - nh), train.Y.resize(3, n - nh);
  for (long k = 0; k < n; ++k) {
    Batch& dst = k < nh ? held : train;
    const long c = k < nh ? k : k - nh;
    dst.X.col(c) = all.X.col(idx[k]);
    dst.Y.col(c) = all.Y.col(idx[k]);
  }
}

}  // namespace annsph::trainer
