// Forward evaluation (rho, E) -> (P, T, K) and the range flags, one state or a batch.
#include <span>

#include "annsph/eos.h"
#include "checks.hpp"
#include "handles.hpp"

using namespace annsph::eos;
using namespace annsph::eos::capi;

namespace {

int check_forward_inputs(std::size_t n, const double* rho, const double* E) {
  ANNSPH_CAPI_TRY(require_pointers<const double>(n, {{rho, "rho"}, {E, "E"}}));
  ANNSPH_CAPI_TRY(require_finite(n, rho, "rho"));
  return require_finite(n, E, "E");
}

// AnnEos's batch call counts in int; larger batches go through in pieces.
constexpr std::size_t kPiece = std::size_t(1) << 30;

}  // namespace

extern "C" int annsph_eos_evaluate(annsph_eos_t handle, double rho, double E, annsph_eos_state* state,
                                   annsph_eos_derivatives* d) {
  return guarded(ANNSPH_EOS_ERR_ARGUMENT, [&] {
    return with_eos(handle, [&](const AnnEos& eos) {
      ANNSPH_CAPI_TRY(require_pointers<annsph_eos_state>(1, {{state, "state"}}));
      ANNSPH_CAPI_TRY(require_finite(rho, "rho"));
      ANNSPH_CAPI_TRY(require_finite(E, "E"));
      EosDerivatives dd;
      copy_state(eos.evaluate(rho, E, d ? &dd : nullptr), state);
      if (d) *d = {dd.dP_drho, dd.dP_dE, dd.dT_drho, dd.dT_dE, dd.dK_drho, dd.dK_dE};
      return int(ANNSPH_EOS_OK);
    });
  });
}

extern "C" int annsph_eos_evaluate_batch(annsph_eos_t handle, size_t n, const double* rho, const double* E, double* P,
                                         double* T, double* K, unsigned char* in_range, size_t* n_outside) {
  return guarded(ANNSPH_EOS_ERR_ARGUMENT, [&] {
    return with_eos(handle, [&](const AnnEos& eos) {
      ANNSPH_CAPI_TRY(check_forward_inputs(n, rho, E));
      ANNSPH_CAPI_TRY(require_pointers<double>(n, {{P, "P"}, {T, "T"}, {K, "K"}}));
      std::size_t outside = 0;
      for (std::size_t off = 0; off < n; off += kPiece) {
        const std::size_t m = std::min(kPiece, n - off);
        EosBatchOut out{{P + off, m}, {T + off, m}, {K + off, m}};
        if (in_range) out.in_range = {in_range + off, m};
        outside += static_cast<std::size_t>(eos.evaluate({rho + off, m}, {E + off, m}, out));
      }
      if (n_outside) *n_outside = outside;
      return int(ANNSPH_EOS_OK);
    });
  });
}

extern "C" int annsph_eos_evaluate_batch_derivatives(annsph_eos_t handle, size_t n, const double* rho,
                                                     const double* E, double* P, double* T, double* K,
                                                     unsigned char* in_range, double* dP_drho, double* dP_dE,
                                                     double* dT_drho, double* dT_dE, double* dK_drho,
                                                     double* dK_dE) {
  return guarded(ANNSPH_EOS_ERR_ARGUMENT, [&] {
    return with_eos(handle, [&](const AnnEos& eos) {
      ANNSPH_CAPI_TRY(check_forward_inputs(n, rho, E));
      ANNSPH_CAPI_TRY(require_pointers<double>(n, {{P, "P"}, {T, "T"}, {K, "K"}, {dP_drho, "dP_drho"},
                                                   {dP_dE, "dP_dE"}, {dT_drho, "dT_drho"}, {dT_dE, "dT_dE"},
                                                   {dK_drho, "dK_drho"}, {dK_dE, "dK_dE"}}));
      for (std::size_t off = 0; off < n; off += kPiece) {
        const std::size_t m = std::min(kPiece, n - off);
        EosBatchOut out{{P + off, m}, {T + off, m}, {K + off, m}, {},
                        {dP_drho + off, m}, {dP_dE + off, m}, {dT_drho + off, m}, {dT_dE + off, m},
                        {dK_drho + off, m}, {dK_dE + off, m}};
        if (in_range) out.in_range = {in_range + off, m};
        eos.evaluate({rho + off, m}, {E + off, m}, out);
      }
      return int(ANNSPH_EOS_OK);
    });
  });
}

extern "C" int annsph_eos_in_range(annsph_eos_t handle, double rho, double E, int* inside) {
  return guarded(ANNSPH_EOS_ERR_ARGUMENT, [&] {
    return with_eos(handle, [&](const AnnEos& eos) {
      ANNSPH_CAPI_TRY(require_pointers<int>(1, {{inside, "inside"}}));
      ANNSPH_CAPI_TRY(require_finite(rho, "rho"));
      ANNSPH_CAPI_TRY(require_finite(E, "E"));
      *inside = eos.inside(rho, E) ? 1 : 0;
      return int(ANNSPH_EOS_OK);
    });
  });
}

extern "C" int annsph_eos_in_range_batch(annsph_eos_t handle, size_t n, const double* rho, const double* E,
                                         unsigned char* inside) {
  return guarded(ANNSPH_EOS_ERR_ARGUMENT, [&] {
    return with_eos(handle, [&](const AnnEos& eos) {
      ANNSPH_CAPI_TRY(check_forward_inputs(n, rho, E));
      ANNSPH_CAPI_TRY(require_pointers<unsigned char>(n, {{inside, "inside"}}));
      for (std::size_t i = 0; i < n; ++i) inside[i] = eos.inside(rho[i], E[i]) ? 1 : 0;
      return int(ANNSPH_EOS_OK);
    });
  });
}
