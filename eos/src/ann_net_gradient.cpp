// Parameter derivatives of the net's values and input derivatives: the forward pass of
// evaluate_batch (same kernels) keeping every layer's block, then one reverse sweep per
// quantity through the tangent-augmented net. Hidden Leaky ReLU has zero second derivative
// almost everywhere, so there a tangent adjoint never feeds a value adjoint below the output
// layer; the smooth hidden activation (model.md eq. (26s)) has f'' != 0, and its tangent
// t = f'(z) t_z adds f''(z) t_z times the tangent's adjoint to the value's.
#include <algorithm>
#include <vector>

#include "ann_block_kernels.hpp"
#include "annsph/eos/ann_net.hpp"

namespace annsph::eos {
using namespace detail;

ANNSPH_MULTIVERSION void AnnNet::parameter_jacobian(int n, const double* const* x, double* const* y,
                                                    double* const* jac, double* G) const {
  const int n1 = inputs(), nL = outputs(), W = max_width_, nt = n1;
  const int ld = kBlock * (1 + nt);
  const int nlayers = static_cast<int>(weights_.size());
  const int Q = jacobian_rows_per_state();
  const long P = parameter_count();
  std::vector<long> off(nlayers);
  for (int j = 0, o = 0; j < nlayers; ++j) off[j] = o, o += sizes_[j + 1] * (sizes_[j] + 1);
  AlignedDoubles store(static_cast<size_t>(nlayers + 1) * W * ld, 0.0);
  auto layer = [&](int j) { return store.data() + static_cast<size_t>(j) * W * ld; };
  AlignedDoubles bar(static_cast<size_t>(W) * ld), abar(static_cast<size_t>(W) * ld);
  const bool smooth = hidden_ == HiddenActivation::kLeakySoftplus;
  // sigma(z) of every hidden neuron of layer j (index j, as layer(j)), smooth activation only
  AlignedDoubles sig_store(smooth ? static_cast<size_t>(nlayers + 1) * W * kBlock : 0);
  auto sig = [&](int j) { return sig_store.data() + static_cast<size_t>(j) * W * kBlock; };

  for (int start = 0; start < n; start += kBlock) {
    const int nb = std::min(kBlock, n - start);
    double* in0 = layer(0);
    for (int i = 0; i < n1; ++i) {
      double* row = in0 + static_cast<size_t>(i) * ld;
      const double lo = in_range_[i].min, inv = 1.0 / in_range_[i].span();
      for (int s = 0; s < nb; ++s) row[s] = (x[i][start + s] - lo) * inv;  // model.md §7.2
      for (int s = nb; s < kBlock; ++s) row[s] = 0.0;
      for (int t = 0; t < nt; ++t) std::fill_n(row + kBlock * (1 + t), kBlock, t == i ? 1.0 : 0.0);
    }
    for (int j = 0; j < nlayers; ++j)
      forward_layer_block(sizes_[j], sizes_[j + 1], packed_rows_[j].data(), biases_[j].data(), layer(j),
                          layer(j + 1), ld, nt, j == nlayers - 1, hidden_, smooth ? sig(j + 1) : nullptr);
    const double* out = layer(nlayers);
    for (int o = 0; o < nL; ++o) {
      const double* row = out + static_cast<size_t>(o) * ld;
      const double lo = out_range_[o].min, sp = out_range_[o].span();
      for (int s = 0; s < nb; ++s) y[o][start + s] = lo + row[s] * sp;  // model.md §7.2
      for (int i = 0; i < nt; ++i) {
        const double f = sp / in_range_[i].span();
        for (int s = 0; s < nb; ++s) jac[o * n1 + i][start + s] = row[kBlock * (1 + i) + s] * f;
      }
    }

    for (int q = 0; q < Q; ++q) {
      // seed: the adjoint of the sigmoid layer's pre-activation (values) and of its tangent
      const int o = q < nL ? q : (q - nL) / n1;
      const int ti = q < nL ? -1 : (q - nL) % n1;  // the one tangent whose adjoint is non-zero
      const double scale = out_range_[o].span() / (ti < 0 ? 1.0 : in_range_[ti].span());
      std::fill(bar.begin(), bar.end(), 0.0);
      const double* a = out + static_cast<size_t>(o) * ld;
      double* zb = bar.data() + static_cast<size_t>(o) * ld;
      if (ti < 0) {
        for (int s = 0; s < kBlock; ++s) zb[s] = scale * a[s] * (1.0 - a[s]);
      } else {
        // y' = s'(z) z'; d y'/dz = s''(z) z' = (1 - 2a) y' and d y'/dz' = s'(z)
        const double* ta = a + kBlock * (1 + ti);
        for (int s = 0; s < kBlock; ++s) {
          zb[s] = scale * (1.0 - 2.0 * a[s]) * ta[s];
          zb[kBlock * (1 + ti) + s] = scale * a[s] * (1.0 - a[s]);
        }
      }
      for (int j = nlayers - 1; j >= 0; --j) {
        const int nin = sizes_[j], nout = sizes_[j + 1];
        const double* in = layer(j);
        for (int s = 0; s < nb; ++s) {
          double* g = G + (static_cast<long>(start + s) * Q + q) * P + off[j];
          for (int k = 0; k < nout; ++k) {
            const double* bk = bar.data() + static_cast<size_t>(k) * ld;
            const double zv = bk[s], zt = ti < 0 ? 0.0 : bk[kBlock * (1 + ti) + s];
            double* gk = g + static_cast<long>(k) * nin;
            for (int m = 0; m < nin; ++m) {
              const double* im = in + static_cast<size_t>(m) * ld;
              gk[m] = zv * im[s] + (ti < 0 ? 0.0 : zt * im[kBlock * (1 + ti) + s]);
            }
            g[static_cast<long>(nout) * nin + k] = zv;
          }
        }
        if (j == 0) break;
        // adjoints of the layer below: W^T bar, then back through its activation
        const Eigen::MatrixXd& Wj = weights_[j];
        const int cols = ti < 0 ? kBlock : ld;
        for (int m = 0; m < nin; ++m) {
          double* am = abar.data() + static_cast<size_t>(m) * ld;
          std::fill_n(am, cols, 0.0);
          for (int k = 0; k < nout; ++k) {
            const double w = Wj(k, m);
            const double* bk = bar.data() + static_cast<size_t>(k) * ld;
            for (int c = 0; c < cols; ++c) am[c] += w * bk[c];
          }
          const double* act = in + static_cast<size_t>(m) * ld;
          if (!smooth) {
            for (int s = 0; s < kBlock; ++s) {
              const double sl = act[s] >= 0 ? 1.0 : kLeakySlope;
              am[s] *= sl;
              if (ti >= 0) am[kBlock * (1 + ti) + s] *= sl;
            }
          } else {
            // a = f(z), t = f'(z) t_z: z_bar = f' a_bar + f'' t_z t_bar, t_z_bar = f' t_bar, with
            // f' = a + (1 - a) sigma, f'' = (1 - a) sigma (1 - sigma) and t_z = t / f' (f' >= a > 0)
            const double* sg = sig(j) + static_cast<size_t>(m) * kBlock;
            for (int s = 0; s < kBlock; ++s) {
              const double sl = kLeakySlope + (1.0 - kLeakySlope) * sg[s];
              if (ti >= 0) {
                const double curv = (1.0 - kLeakySlope) * sg[s] * (1.0 - sg[s]);
                const double tz = act[kBlock * (1 + ti) + s] / sl;
                double& tb = am[kBlock * (1 + ti) + s];
                am[s] = sl * am[s] + curv * tz * tb;
                tb *= sl;
              } else {
                am[s] *= sl;
              }
            }
          }
          if (ti >= 0)  // only tangent ti is live; the others stay zero
            for (int t = 0; t < nt; ++t)
              if (t != ti) std::fill_n(am + kBlock * (1 + t), kBlock, 0.0);
        }
        std::swap(bar, abar);
      }
    }
  }
}

}  // namespace annsph::eos
