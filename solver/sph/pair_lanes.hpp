#pragma once
// How the pair sums (sph/rates.cpp) put the neighbour list's windows into SIMD vectors.
//
// A particle's neighbours lie in short runs of consecutive indices (the lattice's rows within 2h:
// at most 5 long), so its ~25 windows of NeighbourList::kWindow lanes hold only ~2.5 live pairs
// each. A vector of 8 doubles (AVX-512) takes two windows, one in each half, and on a core with
// full-width 512-bit units costs about what one window does. Without AVX-512 a vector is one
// window. Either way every lane is one pair and the lanes are summed at the end in a fixed order,
// so the result depends only on the particle's windows, not on the thread or rank count; it does
// depend on the width (the lanes' partial sums are added in a different grouping).
#include <cstdint>

#include "neighbour_list.hpp"
#include "simd/simd.hpp"

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace annsph::sph {

// One window per vector.
struct OneWindowLanes {
  static constexpr int kWindows = 1;
  static constexpr int kWidth = NeighbourList::kWindow;
  using V = simd::Vec<kWidth>;
  // the lanes of a field at the windows starting at j1 (and j2, unused)
  static V load(const double* f, std::uint32_t j1, std::uint32_t) { return simd::load<kWidth>(f + j1); }
  // on[m]: 1 in the lanes whose bit is set in the window mask m (the table the caller holds)
  struct Masks {
    V on[1 << kWidth];
    Masks() {
      for (int b = 0; b < (1 << kWidth); ++b) on[b] = V([b](auto l) { return (b >> l) & 1 ? 1.0 : 0.0; });
    }
  };
  // r2 in the lanes the window masks list, far in the others
  static V listed(const Masks& t, const V& r2, const V& far, unsigned m1, unsigned) {
    return simd::select(t.on[m1] == 0, far, r2);
  }
};

#if defined(__AVX512F__)
// Two windows per vector of 8 doubles: the first in lanes 0-3, the second in lanes 4-7.
struct TwoWindowLanes {
  static constexpr int kWindows = 2;
  static constexpr int kWidth = 2 * NeighbourList::kWindow;
  using V = simd::stdx::simd<double, simd::stdx::simd_abi::native<double>>;
  static_assert(V::size() == kWidth, "AVX-512 holds 8 doubles per vector");
  static V load(const double* f, std::uint32_t j1, std::uint32_t j2) {
    return V(_mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_loadu_pd(f + j1)), _mm256_loadu_pd(f + j2), 1));
  }
  struct Masks {};
  static V listed(const Masks&, const V& r2, const V& far, unsigned m1, unsigned m2) {
    return V(_mm512_mask_blend_pd(static_cast<__mmask8>(m1 | m2 << NeighbourList::kWindow), static_cast<__m512d>(far),
                                  static_cast<__m512d>(r2)));
  }
};
using WideLanes = TwoWindowLanes;
#else
using WideLanes = OneWindowLanes;
#endif

}  // namespace annsph::sph
