#pragma once
// Argument checks shared by the C entry points: a null pointer or a NaN/infinite input is an
// ANNSPH_EOS_ERR_ARGUMENT naming the argument (and the point), never undefined behaviour.
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <string>
#include <utility>

#include "annsph/eos.h"
#include "status.hpp"

namespace annsph::eos::capi {

// Each pair is (pointer, name). Null pointers are refused unless n == 0.
template <class T>
int require_pointers(std::size_t n, std::initializer_list<std::pair<T*, const char*>> args) {
  if (n == 0) return ANNSPH_EOS_OK;
  for (const auto& [p, name] : args)
    if (!p) return fail(ANNSPH_EOS_ERR_ARGUMENT, std::string(name) + " is a null pointer");
  return ANNSPH_EOS_OK;
}

inline int require_finite(std::size_t n, const double* v, const char* name) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i]))
      return fail(ANNSPH_EOS_ERR_ARGUMENT, std::string(name) + "[" + std::to_string(i) + "] = " +
                                               std::to_string(v[i]) + " is not a finite number");
  return ANNSPH_EOS_OK;
}

inline int require_finite(double v, const char* name) {
  if (!std::isfinite(v)) return fail(ANNSPH_EOS_ERR_ARGUMENT, std::string(name) + " = " + std::to_string(v) + " is not a finite number");
  return ANNSPH_EOS_OK;
}

inline void copy_state(const EosState& s, annsph_eos_state* out) {
  if (out) *out = {s.P, s.T, s.K, s.in_range ? 1 : 0};
}

}  // namespace annsph::eos::capi

#define ANNSPH_CAPI_TRY(expr)                        \
  do {                                               \
    if (const int st_ = (expr); st_ != ANNSPH_EOS_OK) \
      return st_;                                    \
  } while (0)
