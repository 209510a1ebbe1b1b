#pragma once
// The batched kernels of AnnNet (private to the EOS library): evaluate_batch and
// parameter_jacobian run the same layer code, so the trainer's fit and the solver's
// evaluation are the same arithmetic.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <experimental/simd>

#include "annsph/common/aligned_allocator.hpp"
#include "annsph/eos/ann_net.hpp"

namespace annsph::eos::detail {

// A portable build without ISA dispatch (cmake/annsph_isa.cmake, which defines ANNSPH_ISA_LEVEL)
// still runs the kernels with AVX2/FMA where the CPU has them: GCC compiles a clone per target
// and picks one at load time.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__AVX2__) && !defined(__clang__) && !defined(ANNSPH_ISA_LEVEL)
#define ANNSPH_MULTIVERSION __attribute__((target_clones("default", "arch=x86-64-v3")))
#else
#define ANNSPH_MULTIVERSION
#endif

constexpr int kBlock = 64;  // batched path: states per block (buffers stay in L1)
// The blocks' storage is AlignedDoubles: rows of kBlock doubles start on cache lines, so the
// layer kernel's full-width loads never straddle two (on a 16-byte-aligned buffer they all do,
// and the batch runs at two thirds of the speed).
constexpr double kLn2 = 0.69314718055994530942;

// out[k][c] = (c < nbias ? b[k] : 0) + sum_m w[k][m] in[m][c], for cols columns, with
// neuron-major blocks (row stride ld). The kChunk accumulators are one explicit vector, so they stay
// in registers across the m loop (one load and one FMA per multiply) whatever the compiler's tuning:
// left to the auto-vectoriser, GCC 12's generic tuning (what -march=native gives on Intel CPUs it
// does not know) builds the same loop from lane shuffles and runs it several times slower. Each
// lane is one column's sum in the order m = 0, 1, ..., as a scalar loop would form it.
constexpr int kChunk = 16;
using ChunkV = std::experimental::fixed_size_simd<double, kChunk>;
[[gnu::always_inline]] inline void layer_block(int nout, int nin, const double* __restrict w /*row-major*/, const double* __restrict b,
                 const double* __restrict in, double* __restrict out, int ld, int cols, int nbias) {
  namespace stdx = std::experimental;
  for (int k = 0; k < nout; ++k) {
    const double* wk = w + static_cast<size_t>(k) * nin;
    for (int c0 = 0; c0 < cols; c0 += kChunk) {
      ChunkV acc(c0 < nbias ? b[k] : 0.0);
      for (int m = 0; m < nin; ++m) acc += wk[m] * ChunkV(in + static_cast<size_t>(m) * ld + c0, stdx::element_aligned);
      acc.copy_to(out + static_cast<size_t>(k) * ld + c0, stdx::element_aligned);
    }
  }
}

// Activations of one neuron over a block: values z[0..kBlock), then nt tangent rows after them.
// Separate restrict pointers and branch-free forms let these vectorise.
[[gnu::always_inline]] inline void leaky_block(double* __restrict z, double* __restrict tan, int nt) {
  for (int t = 0; t < nt; ++t)
    for (int s = 0; s < kBlock; ++s) tan[t * kBlock + s] *= z[s] >= 0 ? 1.0 : kLeakySlope;
  for (int s = 0; s < kBlock; ++s) z[s] = std::max(z[s], kLeakySlope * z[s]);  // valid for slope < 1
}

// model.md eq. (26s): f = a z + (1 - a)(softplus(z) - ln 2), f' = a + (1 - a) sigma(z). softplus and
// sigma from one exp(-|z|), which never overflows. sig (optional) receives sigma(z) for the
// parameter Jacobian's reverse sweep (f'' = (1 - a) sigma (1 - sigma)).
[[gnu::always_inline]] inline void leaky_softplus_block(double* __restrict z, double* __restrict tan, int nt,
                                                        double* __restrict sig) {
  using Arr = Eigen::Array<double, kBlock, 1>;
  Eigen::Map<Arr> zv(z);
  const Arr e = (-zv.abs()).exp();
  if (nt > 0 || sig) {  // sigma costs a division per neuron that a value-only call does not need
    const Arr inv = (1.0 + e).inverse();
    const Arr s = (zv >= 0.0).select(inv, e * inv);
    const Arr slope = kLeakySlope + (1.0 - kLeakySlope) * s;
    for (int t = 0; t < nt; ++t)
      for (int k = 0; k < kBlock; ++k) tan[t * kBlock + k] *= slope[k];
    if (sig) std::copy_n(s.data(), kBlock, sig);
  }
  // log(1 + e) rather than log1p(e): Eigen vectorises log for doubles but not log1p, and with
  // e in (0, 1] the rounding of 1 + e costs at most 1.2e-16 in absolute terms
  zv = kLeakySlope * zv + (1.0 - kLeakySlope) * (zv.max(0.0) + (1.0 + e).log() - kLn2);
}

[[gnu::always_inline]] inline void sigmoid_block(double* __restrict z, double* __restrict tan, int nt) {
  Eigen::Map<Eigen::Array<double, kBlock, 1>> zv(z);
  zv = (1.0 + (-zv).exp()).inverse();  // Eigen's vectorised exp
  for (int t = 0; t < nt; ++t)
    for (int s = 0; s < kBlock; ++s) tan[t * kBlock + s] *= z[s] * (1.0 - z[s]);
}

// One layer over a block: in -> out (both neuron-major, row stride ld, kBlock values then nt
// tangent rows per neuron), activation applied in place. sig (optional, smooth hidden layers
// only): kBlock values of sigma(z) per output neuron.
[[gnu::always_inline]] inline void forward_layer_block(int nin, int nout, const double* __restrict w_rows,
                                                       const double* __restrict b, const double* __restrict in,
                                                       double* __restrict out, int ld, int nt, bool last,
                                                       HiddenActivation hidden, double* __restrict sig = nullptr) {
  layer_block(nout, nin, w_rows, b, in, out, ld, ld, kBlock);
  for (int k = 0; k < nout; ++k) {
    double* z = out + static_cast<size_t>(k) * ld;
    if (last) sigmoid_block(z, z + kBlock, nt);
    else if (hidden == HiddenActivation::kLeakyRelu) leaky_block(z, z + kBlock, nt);
    else leaky_softplus_block(z, z + kBlock, nt, sig ? sig + static_cast<size_t>(k) * kBlock : nullptr);
  }
}

}  // namespace annsph::eos::detail
