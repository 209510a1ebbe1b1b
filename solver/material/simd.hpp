#pragma once
// The material kernels are written once over a number type Real: double (one particle, used by
// the tests and the scalar tools) or RealV (kLanes consecutive particles in one SIMD vector, what
// the solver runs). Branches become select() and loops whose length differs per particle run
// until any() lane is left, with the finished lanes frozen. Every operation is element-wise, so a
// particle's result does not depend on which lane or block it was computed in.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <experimental/simd>
#include <vector>

namespace annsph::material {

namespace stdx = std::experimental;
inline constexpr int kLanes = 4;
using RealV = stdx::fixed_size_simd<double, kLanes>;

template <class Real>
using Mask = decltype(Real() < Real());  // bool for double

inline double select(bool m, double a, double b) { return m ? a : b; }
inline RealV select(const RealV::mask_type& m, const RealV& a, RealV b) {
  stdx::where(m, b) = a;
  return b;
}
inline bool any(bool m) { return m; }
inline bool any(const RealV::mask_type& m) { return stdx::any_of(m); }

// Lanes [i, i + count) of a field, count <= kLanes; missing lanes repeat the last particle, so
// they compute something finite that store() then drops.
inline RealV load(const std::vector<double>& f, std::size_t i, int count) {
  if (count == kLanes) return RealV(f.data() + i, stdx::element_aligned);
  return RealV([&](auto l) { return f[i + std::min<int>(l, count - 1)]; });
}
inline void store(std::vector<double>& f, std::size_t i, int count, const RealV& v) {
  if (count == kLanes) return v.copy_to(f.data() + i, stdx::element_aligned);
  for (int l = 0; l < count; ++l) f[i + l] = v[l];
}

}  // namespace annsph::material
