#pragma once
// The equation of state (rho, E) -> (P, T, K) of model.md eq. (4), backed by an AnnNet with 2 inputs
// and 3 outputs. A small value type in the spirit of singularity-eos: a scalar call and a
// structure-of-arrays batched call, both optionally with the analytic derivatives.
//
// The net extrapolates badly outside its training box, so every call reports whether the
// state was inside, and the caller's RangePolicy decides what happens when it was not.
#include <cstdint>
#include <span>
#include <string>

#include "annsph/common/error.hpp"
#include "annsph/eos/ann_net.hpp"
#include "annsph/eos/sidecar.hpp"

namespace annsph::eos {

enum class RangePolicy {
  Error,  // throw OutOfRangeError before evaluating
  Warn,   // evaluate as given and report in_range = false (the caller counts or prints)
  Clamp,  // evaluate at the nearest state of the box and report in_range = false
};
RangePolicy parse_range_policy(const std::string& s);  // "error" | "warn" | "clamp"
const char* to_string(RangePolicy p);

class OutOfRangeError : public InputError {
 public:
  using InputError::InputError;
};

struct EosState {
  double P = 0, T = 0, K = 0;  // Pa, K, Pa
  bool in_range = true;
};

struct EosDerivatives {
  double dP_drho = 0, dP_dE = 0;  // Pa m^3/kg, Pa kg/J
  double dT_drho = 0, dT_dE = 0;
  double dK_drho = 0, dK_dE = 0;
};

// Output spans of a batched call; every non-empty span must have the batch's length.
struct EosBatchOut {
  std::span<double> P, T, K;
  std::span<std::uint8_t> in_range{};  // optional
  // Optional derivatives: all six or none.
  std::span<double> dP_drho{}, dP_dE{}, dT_drho{}, dT_dE{}, dK_drho{}, dK_dE{};
};

class AnnEos {
 public:
  // Training box defaults to the file's input min/max.
  explicit AnnEos(AnnNet net, RangePolicy policy = RangePolicy::Error);
  AnnEos(AnnNet net, Range rho_box, Range E_box, RangePolicy policy = RangePolicy::Error);
  // Reads FILE and, when present, FILE.json for the training box.
  static AnnEos load(const std::string& path, RangePolicy policy = RangePolicy::Error);

  const AnnNet& net() const { return net_; }
  Range rho_box() const { return rho_box_; }
  Range E_box() const { return E_box_; }
  RangePolicy policy() const { return policy_; }
  void set_policy(RangePolicy p) { policy_ = p; }
  bool inside(double rho, double E) const { return rho_box_.contains(rho) && E_box_.contains(E); }

  EosState evaluate(double rho, double E, EosDerivatives* d = nullptr) const;
  // Returns how many states were outside the training box.
  long evaluate(std::span<const double> rho, std::span<const double> E, const EosBatchOut& out) const;

 private:
  [[noreturn]] void out_of_range(double rho, double E, long index) const;
  AnnNet net_;
  Range rho_box_, E_box_;
  RangePolicy policy_;
};

}  // namespace annsph::eos
