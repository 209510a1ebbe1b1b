#pragma once
// The solver's one SIMD layer (std::experimental::simd, Parallelism TS v2), dimensionless: it
// holds numbers of any unit. Two users:
//  - the material kernels, written once over a number type Real: double (one particle, used by
//    the tests and the scalar tools) or RealV (kLanes consecutive particles in one vector, what
//    the solver runs). Branches become select() and loops whose length differs per particle run
//    until any() lane is left, with the finished lanes frozen;
//  - the SPH pair sums (sph/rates.cpp), a block of consecutive particles per vector and their
//    partners at one offset (sph/pair_lanes.hpp).
// Every operation is element-wise, so a particle's result does not depend on which lane or block
// it was computed in; sum() adds a vector's lanes in one fixed order.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <experimental/simd>
#include <vector>

#include "annsph/common/aligned_allocator.hpp"

namespace annsph::simd {

namespace stdx = std::experimental;
// the element-wise maths of the vectors, found beside std:: in the kernels' using-declarations
using stdx::cbrt, stdx::copysign, stdx::cos, stdx::exp, stdx::fabs, stdx::log, stdx::max, stdx::min, stdx::sin, stdx::sqrt;

template <int W>
using Vec = stdx::fixed_size_simd<double, W>;  // W doubles
// Particles per vector in the material kernels: a full vector of the ISA level the kernel is compiled
// for (8 doubles with AVX-512, 4 below). A lane never sees its neighbours, so the width does not enter a
// particle's result.
#if defined(__AVX512F__)
inline constexpr int kLanes = 8;
#else
inline constexpr int kLanes = 4;
#endif
// The native ABI where it holds kLanes doubles: GCC 12 leaves some of fixed_size's per-element
// lambdas (min, say) as calls in the material kernels, the native vector type it inlines.
using RealV = std::conditional_t<stdx::native_simd<double>::size() == kLanes, stdx::native_simd<double>, Vec<kLanes>>;

template <class Real>
using Mask = decltype(Real() < Real());  // bool for double

inline double select(bool m, double a, double b) { return m ? a : b; }
// a in the lanes where m is set, b elsewhere
template <class T, class Abi>
inline stdx::simd<T, Abi> select(const stdx::simd_mask<T, Abi>& m, const stdx::simd<T, Abi>& a, stdx::simd<T, Abi> b) {
  stdx::where(m, b) = a;
  return b;
}
inline RealV select(const RealV::mask_type& m, const RealV& a, RealV b) { return select<double, RealV::abi_type>(m, a, b); }
inline bool any(bool m) { return m; }
template <class M>
  requires stdx::is_simd_mask_v<M>
inline bool any(const M& m) {
  return stdx::any_of(m);
}

// the sum of a vector's lanes
template <class Abi>
inline double sum(const stdx::simd<double, Abi>& v) {
  return stdx::reduce(v);
}

// W consecutive values from p (no alignment needed)
template <int W>
inline Vec<W> load(const double* p) {
  return Vec<W>(p, stdx::element_aligned);
}
// Lanes [i, i + count) of a field, count <= kLanes; missing lanes repeat the last particle, so
// they compute something finite that store() then drops.
inline RealV load(const AlignedDoubles& f, std::size_t i, int count) {
  if (count == kLanes) return RealV(f.data() + i, stdx::element_aligned);
  return RealV([&](auto l) { return f[i + std::min<int>(l, count - 1)]; });
}
inline void store(AlignedDoubles& f, std::size_t i, int count, const RealV& v) {
  if (count == kLanes) return v.copy_to(f.data() + i, stdx::element_aligned);
  for (int l = 0; l < count; ++l) f[i + l] = v[l];
}

}  // namespace annsph::simd
