#pragma once
// How the pair sums (sph/rates.cpp) put the neighbour list's block windows into SIMD vectors.
//
// A vector holds a block of consecutive particles, one per lane, and a window loads each lane's partner at the
// window's offset: the particle data and the partners' are both contiguous loads, and each lane accumulates only
// its own particle's sums. So a particle's sums are added pair by pair in ascending partner index, in whichever
// block, lane or vector width it is computed: the result depends only on its neighbours, not on the thread or rank
// count, the owned range's start or the ISA level's width (it still depends on the level's FMA contraction).
// The lanes a window does not list get r2 far beyond the support, so f = 0 and their terms are exact zeros, which
// leave every sum's bits as they are (an accumulator that starts at +0 never becomes -0).
#include <cstddef>

#include "neighbour_list.hpp"
#include "simd/simd.hpp"

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace annsph::sph {

struct BlockLanes {
  using V = simd::RealV;
  static constexpr int kWidth = simd::kLanes;
  static_assert(static_cast<int>(V::size()) == kWidth);
  // lanes [j, j + kWidth) of a field (j may be negative down to -kWidth + 1: the pack's front padding)
  static V load(const double* f, std::ptrdiff_t j) { return V(f + j, simd::stdx::element_aligned); }
#if defined(__AVX512F__)
  struct Masks {};
  static V listed(const Masks&, const V& r2, const V& far, unsigned m) {
    return V(_mm512_mask_blend_pd(static_cast<__mmask8>(m), static_cast<__m512d>(far), static_cast<__m512d>(r2)));
  }
#else
  // on[m]: 1 in the lanes whose bit is set in the window mask m (the table the caller holds)
  struct Masks {
    V on[1 << kWidth];
    Masks() {
      for (int b = 0; b < (1 << kWidth); ++b) on[b] = V([b](auto l) { return (b >> l) & 1 ? 1.0 : 0.0; });
    }
  };
  static V listed(const Masks& t, const V& r2, const V& far, unsigned m) { return simd::select(t.on[m] == 0, far, r2); }
#endif
};

}  // namespace annsph::sph
