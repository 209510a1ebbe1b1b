// Inverse queries: E at (rho, T) and (rho, E) at (P, T), one state or a batch.
#include <limits>

#include "annsph/eos.h"
#include "annsph/eos/inverse.hpp"
#include "checks.hpp"
#include "handles.hpp"

using namespace annsph::eos;
using namespace annsph::eos::capi;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

extern "C" int annsph_eos_E_from_rho_T(annsph_eos_t handle, double rho, double T, double* E, annsph_eos_state* state) {
  return guarded(ANNSPH_EOS_ERR_ARGUMENT, [&] {
    return with_eos(handle, [&](const AnnEos& eos) {
      ANNSPH_CAPI_TRY(require_pointers<double>(1, {{E, "E"}}));
      ANNSPH_CAPI_TRY(require_finite(rho, "rho"));
      ANNSPH_CAPI_TRY(require_finite(T, "T"));
      const InverseResult r = solve_E_given_rho_T(eos, rho, T);
      *E = r.E;
      copy_state(r.state, state);
      return int(ANNSPH_EOS_OK);
    });
  });
}

extern "C" int annsph_eos_rho_E_from_P_T(annsph_eos_t handle, double P, double T, double* rho, double* E,
                                         annsph_eos_state* state) {
  return guarded(ANNSPH_EOS_ERR_ARGUMENT, [&] {
    return with_eos(handle, [&](const AnnEos& eos) {
      ANNSPH_CAPI_TRY(require_pointers<double>(1, {{rho, "rho"}, {E, "E"}}));
      ANNSPH_CAPI_TRY(require_finite(P, "P"));
      ANNSPH_CAPI_TRY(require_finite(T, "T"));
      const InverseResult r = solve_rho_E_given_P_T(eos, P, T);
      *rho = r.rho;
      *E = r.E;
      copy_state(r.state, state);
      return int(ANNSPH_EOS_OK);
    });
  });
}

extern "C" int annsph_eos_E_from_rho_T_batch(annsph_eos_t handle, size_t n, const double* rho, const double* T,
                                             double* E, double* P, double* K, unsigned char* solved,
                                             size_t* n_failed) {
  return guarded(ANNSPH_EOS_ERR_ARGUMENT, [&] {
    return with_eos(handle, [&](const AnnEos& eos) {
      ANNSPH_CAPI_TRY(require_pointers<const double>(n, {{rho, "rho"}, {T, "T"}}));
      ANNSPH_CAPI_TRY(require_pointers<double>(n, {{E, "E"}, {P, "P"}, {K, "K"}}));
      ANNSPH_CAPI_TRY(require_finite(n, rho, "rho"));
      ANNSPH_CAPI_TRY(require_finite(n, T, "T"));
      std::size_t failed = 0;
      for (std::size_t i = 0; i < n; ++i) {
        bool ok = true;
        try {
          const InverseResult r = solve_E_given_rho_T(eos, rho[i], T[i]);
          E[i] = r.E, P[i] = r.state.P, K[i] = r.state.K;
        } catch (const NoSolutionError&) {
          E[i] = P[i] = K[i] = kNaN;
          ok = false;
          ++failed;
        }
        if (solved) solved[i] = ok;
      }
      if (n_failed) *n_failed = failed;
      return int(ANNSPH_EOS_OK);
    });
  });
}

extern "C" int annsph_eos_rho_E_from_P_T_batch(annsph_eos_t handle, size_t n, const double* P, const double* T,
                                               double* rho, double* E, double* K, unsigned char* solved,
                                               size_t* n_failed) {
  return guarded(ANNSPH_EOS_ERR_ARGUMENT, [&] {
    return with_eos(handle, [&](const AnnEos& eos) {
      ANNSPH_CAPI_TRY(require_pointers<const double>(n, {{P, "P"}, {T, "T"}}));
      ANNSPH_CAPI_TRY(require_pointers<double>(n, {{rho, "rho"}, {E, "E"}, {K, "K"}}));
      ANNSPH_CAPI_TRY(require_finite(n, P, "P"));
      ANNSPH_CAPI_TRY(require_finite(n, T, "T"));
      std::size_t failed = 0;
      for (std::size_t i = 0; i < n; ++i) {
        bool ok = true;
        try {
          const InverseResult r = solve_rho_E_given_P_T(eos, P[i], T[i]);
          rho[i] = r.rho, E[i] = r.E, K[i] = r.state.K;
        } catch (const NoSolutionError&) {
          rho[i] = E[i] = K[i] = kNaN;
          ok = false;
          ++failed;
        }
        if (solved) solved[i] = ok;
      }
      if (n_failed) *n_failed = failed;
      return int(ANNSPH_EOS_OK);
    });
  });
}
