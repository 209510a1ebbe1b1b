#include "annsph/eos/ann_eos.hpp"

#include <cmath>

#include <algorithm>
#include <sstream>
#include <vector>

#include "annsph/eos/annp_format.hpp"

namespace annsph::eos {

RangePolicy parse_range_policy(const std::string& s) {
  if (s == "error") return RangePolicy::Error;
  if (s == "warn") return RangePolicy::Warn;
  if (s == "clamp") return RangePolicy::Clamp;
  throw InputError("range policy: expected one of \"error\", \"warn\", \"clamp\", got \"" + s + "\"");
}

const char* to_string(RangePolicy p) {
  switch (p) {
    case RangePolicy::Error: return "error";
    case RangePolicy::Warn: return "warn";
    case RangePolicy::Clamp: return "clamp";
  }
  return "?";
}

namespace {
void require_eos_shape(const AnnNet& net) {
  if (net.inputs() != 2 || net.outputs() != 3)
    throw InputError("EOS net must have 2 inputs (rho, E) and 3 outputs (P, T, K), this one has " +
                     std::to_string(net.inputs()) + " and " + std::to_string(net.outputs()));
}
}  // namespace

AnnEos::AnnEos(AnnNet net, RangePolicy policy)
    : net_(std::move(net)), policy_(policy) {
  require_eos_shape(net_);
  rho_box_ = net_.input_ranges()[0];
  E_box_ = net_.input_ranges()[1];
}

AnnEos::AnnEos(AnnNet net, Range rho_box, Range E_box, RangePolicy policy)
    : net_(std::move(net)), rho_box_(rho_box), E_box_(E_box), policy_(policy) {
  require_eos_shape(net_);
}

AnnEos AnnEos::load(const std::string& path, RangePolicy policy) {
  AnnNet net = read_annp_file(path);
  if (auto sc = read_sidecar_if_present(path)) {
    // the sidecar may narrow the box the net was normalised on, never widen it: beyond the
    // file's own min/max the net extrapolates while claiming to be in range
    const char* name[2] = {"rho", "E"};
    const Range box[2] = {sc->rho_training, sc->E_training};
    for (int q = 0; q < 2; ++q) {
      const Range f = net.input_ranges()[q];
      const double tol = 1e-9 * (std::fabs(f.min) + std::fabs(f.max));
      if (box[q].min < f.min - tol || box[q].max > f.max + tol) {
        std::ostringstream m;
        m.precision(10);
        m << sidecar_path(path) << ": /training_ranges/" << name[q] << ": [" << box[q].min << ", " << box[q].max
          << "] is wider than the EOS file's own input range [" << f.min << ", " << f.max << "]";
        throw InputError(m.str());
      }
    }
    return AnnEos(std::move(net), sc->rho_training, sc->E_training, policy);
  }
  return AnnEos(std::move(net), policy);
}

void AnnEos::out_of_range(double rho, double E, long index) const {
  std::ostringstream s;
  s.precision(10);
  s << "EOS queried outside its training box";
  if (index >= 0) s << " (point " << index << ")";
  s << ": rho = " << rho << " kg/m^3 (box " << rho_box_.min << " .. " << rho_box_.max << "), E = " << E
    << " J/kg (box " << E_box_.min << " .. " << E_box_.max << ")";
  throw OutOfRangeError(s.str());
}

EosState AnnEos::evaluate(double rho, double E, EosDerivatives* d) const {
  const bool in = inside(rho, E);
  if (!in && policy_ == RangePolicy::Error) out_of_range(rho, E, -1);
  double x[2] = {rho, E};
  if (!in && policy_ == RangePolicy::Clamp) {
    x[0] = std::clamp(rho, rho_box_.min, rho_box_.max);
    x[1] = std::clamp(E, E_box_.min, E_box_.max);
  }
  double y[3], j[6];
  net_.evaluate(x, y, d ? j : nullptr);
  if (d) *d = {j[0], j[1], j[2], j[3], j[4], j[5]};
  return {y[0], y[1], y[2], in};
}

long AnnEos::evaluate(std::span<const double> rho, std::span<const double> E, const EosBatchOut& out) const {
  const size_t n = rho.size();
  if (E.size() != n || out.P.size() != n || out.T.size() != n || out.K.size() != n ||
      (!out.in_range.empty() && out.in_range.size() != n))
    throw InputError("EOS batch: all arrays must have the same length");
  const bool derivs = !out.dP_drho.empty();
  if (derivs)
    for (auto s : {out.dP_drho, out.dP_dE, out.dT_drho, out.dT_dE, out.dK_drho, out.dK_dE})
      if (s.size() != n) throw InputError("EOS batch: derivative arrays must all be given, with the batch's length");

  long outside = 0;
  for (size_t i = 0; i < n; ++i) {
    const bool in = inside(rho[i], E[i]);
    if (!out.in_range.empty()) out.in_range[i] = in;
    if (!in) {
      if (policy_ == RangePolicy::Error) out_of_range(rho[i], E[i], static_cast<long>(i));
      ++outside;
    }
  }
  const double* x[2] = {rho.data(), E.data()};
  std::vector<double> crho, cE;
  if (outside && policy_ == RangePolicy::Clamp) {
    crho.assign(rho.begin(), rho.end());
    cE.assign(E.begin(), E.end());
    for (size_t i = 0; i < n; ++i) {
      crho[i] = std::clamp(crho[i], rho_box_.min, rho_box_.max);
      cE[i] = std::clamp(cE[i], E_box_.min, E_box_.max);
    }
    x[0] = crho.data();
    x[1] = cE.data();
  }
  double* y[3] = {out.P.data(), out.T.data(), out.K.data()};
  double* j[6] = {out.dP_drho.data(), out.dP_dE.data(), out.dT_drho.data(),
                  out.dT_dE.data(),   out.dK_drho.data(), out.dK_dE.data()};
  net_.evaluate_batch(static_cast<int>(n), x, y, derivs ? j : nullptr);
  return outside;
}

}  // namespace annsph::eos
