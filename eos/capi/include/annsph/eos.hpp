// annsph/eos.hpp: a C++17 value type over the C interface annsph/eos.h. Header only, so the
// library's ABI stays the C one; errors become annsph::EosError carrying the status and the
// library's message (for a malformed file the "FILE:LINE: ..." text eos-query prints).
// SI units as in annsph/eos.h.
#ifndef ANNSPH_EOS_HPP
#define ANNSPH_EOS_HPP

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "annsph/eos.h"

namespace annsph {

class EosError : public std::runtime_error {
 public:
  EosError(int status, const std::string& msg) : std::runtime_error(msg), status_(status) {}
  int status() const noexcept { return status_; }

 private:
  int status_;
};

enum class EosPolicy { Error = ANNSPH_EOS_POLICY_ERROR, Warn = ANNSPH_EOS_POLICY_WARN, Clamp = ANNSPH_EOS_POLICY_CLAMP };

struct EosBox {
  double rho_min, rho_max, E_min, E_max;  // kg/m^3, J/kg
};

// Move-only owner of one open EOS file; const member functions may be called from many threads.
class Eos {
 public:
  explicit Eos(const std::string& path, EosPolicy policy = EosPolicy::Error) {
    check(annsph_eos_open(path.c_str(), static_cast<int>(policy), &h_));
  }
  Eos(Eos&& o) noexcept : h_(std::exchange(o.h_, 0)) {}
  Eos& operator=(Eos&& o) noexcept {
    if (this != &o) {
      reset();
      h_ = std::exchange(o.h_, 0);
    }
    return *this;
  }
  Eos(const Eos&) = delete;
  Eos& operator=(const Eos&) = delete;
  ~Eos() { reset(); }

  annsph_eos_t handle() const noexcept { return h_; }

  EosBox box() const {
    EosBox b{};
    check(annsph_eos_box(h_, &b.rho_min, &b.rho_max, &b.E_min, &b.E_max));
    return b;
  }

  annsph_eos_state evaluate(double rho, double E, annsph_eos_derivatives* d = nullptr) const {
    annsph_eos_state s{};
    check(annsph_eos_evaluate(h_, rho, E, &s, d));
    return s;
  }

  // Structure of arrays; in_range may be null. Returns how many states were outside the box.
  std::size_t evaluate(std::size_t n, const double* rho, const double* E, double* P, double* T, double* K,
                       unsigned char* in_range = nullptr) const {
    std::size_t outside = 0;
    check(annsph_eos_evaluate_batch(h_, n, rho, E, P, T, K, in_range, &outside));
    return outside;
  }

  bool in_range(double rho, double E) const {
    int inside = 0;
    check(annsph_eos_in_range(h_, rho, E, &inside));
    return inside != 0;
  }

  // E [J/kg] with T(rho, E) = T; throws EosError (ANNSPH_EOS_ERR_NO_SOLUTION) when there is none.
  double E_from_rho_T(double rho, double T, annsph_eos_state* s = nullptr) const {
    double E = 0;
    check(annsph_eos_E_from_rho_T(h_, rho, T, &E, s));
    return E;
  }

  // (rho [kg/m^3], E [J/kg]) with P(rho, E) = P and T(rho, E) = T.
  std::pair<double, double> rho_E_from_P_T(double P, double T, annsph_eos_state* s = nullptr) const {
    double rho = 0, E = 0;
    check(annsph_eos_rho_E_from_P_T(h_, P, T, &rho, &E, s));
    return {rho, E};
  }

 private:
  static void check(int status) {
    if (status != ANNSPH_EOS_OK) throw EosError(status, annsph_eos_last_error());
  }
  void reset() noexcept {
    if (h_) annsph_eos_close(h_);
    h_ = 0;
  }
  annsph_eos_t h_ = 0;
};

}  // namespace annsph

#endif  // ANNSPH_EOS_HPP
