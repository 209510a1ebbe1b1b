// Opening and closing EOS handles, and what a handle can tell about itself.
#include "annsph/common/isa.hpp"
#include "annsph/eos.h"
#include "checks.hpp"
#include "handles.hpp"

using namespace annsph::eos;
using namespace annsph::eos::capi;

extern "C" int annsph_eos_open(const char* path, int policy, annsph_eos_t* handle) {
  return guarded(ANNSPH_EOS_ERR_FILE, [&] {
    if (!handle) return fail(ANNSPH_EOS_ERR_ARGUMENT, "handle is a null pointer");
    *handle = 0;
    (void)annsph::isa::active();  // a refused ANNSPH_ISA (a level this CPU lacks) fails here, with its reason
    if (!path) return fail(ANNSPH_EOS_ERR_ARGUMENT, "path is a null pointer");
    if (policy < ANNSPH_EOS_POLICY_ERROR || policy > ANNSPH_EOS_POLICY_CLAMP)
      return fail(ANNSPH_EOS_ERR_ARGUMENT, "policy " + std::to_string(policy) +
                                               ": expected ANNSPH_EOS_POLICY_ERROR, _WARN or _CLAMP (0, 1, 2)");
    const RangePolicy p = policy == ANNSPH_EOS_POLICY_ERROR  ? RangePolicy::Error
                          : policy == ANNSPH_EOS_POLICY_WARN ? RangePolicy::Warn
                                                             : RangePolicy::Clamp;
    *handle = register_eos(std::make_unique<AnnEos>(AnnEos::load(path, p)));
    return int(ANNSPH_EOS_OK);
  });
}

extern "C" int annsph_eos_close(annsph_eos_t handle) {
  return guarded(ANNSPH_EOS_ERR_ARGUMENT, [&] {
    if (unregister_eos(handle)) return int(ANNSPH_EOS_OK);
    return fail(ANNSPH_EOS_ERR_HANDLE, handle == 0 ? std::string("null EOS handle")
                                                   : "EOS handle " + std::to_string(handle) + " is closed or was never opened");
  });
}

extern "C" int annsph_eos_policy_of(annsph_eos_t handle, int* policy) {
  return guarded(ANNSPH_EOS_ERR_ARGUMENT, [&] {
    return with_eos(handle, [&](const AnnEos& eos) {
      ANNSPH_CAPI_TRY(require_pointers<int>(1, {{policy, "policy"}}));
      *policy = eos.policy() == RangePolicy::Error  ? ANNSPH_EOS_POLICY_ERROR
                : eos.policy() == RangePolicy::Warn ? ANNSPH_EOS_POLICY_WARN
                                                    : ANNSPH_EOS_POLICY_CLAMP;
      return int(ANNSPH_EOS_OK);
    });
  });
}

extern "C" int annsph_eos_box(annsph_eos_t handle, double* rho_min, double* rho_max, double* E_min, double* E_max) {
  return guarded(ANNSPH_EOS_ERR_ARGUMENT, [&] {
    return with_eos(handle, [&](const AnnEos& eos) {
      ANNSPH_CAPI_TRY(require_pointers<double>(
          1, {{rho_min, "rho_min"}, {rho_max, "rho_max"}, {E_min, "E_min"}, {E_max, "E_max"}}));
      *rho_min = eos.rho_box().min;
      *rho_max = eos.rho_box().max;
      *E_min = eos.E_box().min;
      *E_max = eos.E_box().max;
      return int(ANNSPH_EOS_OK);
    });
  });
}
