#include "annsph/eos/ann_net.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "annsph/common/error.hpp"
#include "ann_block_kernels.hpp"

namespace annsph::eos {
using namespace detail;
namespace {

inline double leaky(double z) { return z >= 0 ? z : kLeakySlope * z; }
inline double leaky_slope(double z) { return z >= 0 ? 1.0 : kLeakySlope; }
inline double sigmoid(double z) { return 1.0 / (1.0 + std::exp(-z)); }
// model.md eq. (26s) and its slope, in the batched kernel's form (leaky_softplus_block)
inline void leaky_softplus(double z, double& f, double& slope) {
  const double e = std::exp(-std::fabs(z)), inv = 1.0 / (1.0 + e), s = z >= 0 ? inv : e * inv;
  slope = kLeakySlope + (1.0 - kLeakySlope) * s;
  f = kLeakySlope * z + (1.0 - kLeakySlope) * (std::max(z, 0.0) + std::log1p(e) - kLn2);
}

// packed_cols_: the weights start on the cache line after the biases
constexpr size_t bias_stride(int nout) { return (static_cast<size_t>(nout) + 7) / 8 * 8; }

constexpr int kStackWidth = 64;  // scalar path keeps buffers on the stack up to this width
constexpr int kStackInputs = 4;

}  // namespace

const char* hidden_activation_name(HiddenActivation a) {
  return a == HiddenActivation::kLeakySoftplus ? "leaky_softplus" : "leaky_relu";
}

bool hidden_activation_from_name(const std::string& name, HiddenActivation& out) {
  for (HiddenActivation a : {HiddenActivation::kLeakyRelu, HiddenActivation::kLeakySoftplus})
    if (name == hidden_activation_name(a)) {
      out = a;
      return true;
    }
  return false;
}

namespace {

// One layer, one state: z = b + W c (W column-major, nout x nin), and optionally the same for
// nt tangent vectors. The accumulators are a local array of compile-time length so they live
// in vector registers; NOUT = 0 is the run-time-width fallback.
template <int NOUT>
[[gnu::always_inline]] inline void layer_scalar(int nout_rt, int nin, const double* __restrict w, const double* __restrict b,
                  const double* __restrict c, double* __restrict z, int nt, const double* __restrict tc,
                  double* __restrict tz, int stride) {
  const int nout = NOUT ? NOUT : nout_rt;
  if constexpr (NOUT > 0) {
    // Fixed-size Eigen vectors: each column update is a few full-width vector FMAs and the
    // accumulator never leaves registers.
    using Vec = Eigen::Matrix<double, NOUT, 1>;
    Vec acc = Eigen::Map<const Vec>(b);
    for (int m = 0; m < nin; ++m) acc += Eigen::Map<const Vec>(w + m * NOUT) * c[m];
    Eigen::Map<Vec> zo(z);
    zo = acc;
    for (int t = 0; t < nt; ++t) {
      acc.setZero();
      for (int m = 0; m < nin; ++m) acc += Eigen::Map<const Vec>(w + m * NOUT) * tc[t * stride + m];
      Eigen::Map<Vec> tzo(tz + t * stride);
      tzo = acc;
    }
  } else {
    for (int k = 0; k < nout; ++k) z[k] = b[k];
    for (int m = 0; m < nin; ++m)
      for (int k = 0; k < nout; ++k) z[k] += w[m * nout + k] * c[m];
    for (int t = 0; t < nt; ++t) {
      for (int k = 0; k < nout; ++k) tz[t * stride + k] = 0;
      for (int m = 0; m < nin; ++m)
        for (int k = 0; k < nout; ++k) tz[t * stride + k] += w[m * nout + k] * tc[t * stride + m];
    }
  }
}

}  // namespace

AnnNet::AnnNet(std::vector<int> sizes, std::vector<Eigen::MatrixXd> weights,
               std::vector<Eigen::VectorXd> biases, std::vector<Range> input_ranges,
               std::vector<Range> output_ranges, HiddenActivation hidden)
    : sizes_(std::move(sizes)), weights_(std::move(weights)), biases_(std::move(biases)), hidden_(hidden) {
  if (sizes_.size() < 2) throw InputError("ANN: need at least 2 layers (input and output)");
  for (size_t j = 0; j < sizes_.size(); ++j)
    if (sizes_[j] < 1) throw InputError("ANN: layer " + std::to_string(j + 1) + " has no neurons");
  const size_t nl = sizes_.size() - 1;
  if (weights_.size() != nl || biases_.size() != nl)
    throw InputError("ANN: expected " + std::to_string(nl) + " weight and bias layers");
  for (size_t j = 0; j < nl; ++j) {
    if (weights_[j].rows() != sizes_[j + 1] || weights_[j].cols() != sizes_[j])
      throw InputError("ANN: weights of layer " + std::to_string(j + 2) + " must be " +
                       std::to_string(sizes_[j + 1]) + " x " + std::to_string(sizes_[j]));
    if (biases_[j].size() != sizes_[j + 1])
      throw InputError("ANN: biases of layer " + std::to_string(j + 2) + " must have " +
                       std::to_string(sizes_[j + 1]) + " entries");
    if (!weights_[j].allFinite() || !biases_[j].allFinite())
      throw InputError("ANN: layer " + std::to_string(j + 2) + " has a non-finite parameter");
  }
  set_ranges(std::move(input_ranges), std::move(output_ranges));
}

AnnNet AnnNet::zeros(const std::vector<int>& sizes, HiddenActivation hidden) {
  std::vector<Eigen::MatrixXd> w;
  std::vector<Eigen::VectorXd> b;
  for (size_t j = 1; j < sizes.size(); ++j) {
    w.push_back(Eigen::MatrixXd::Zero(sizes[j], sizes[j - 1]));
    b.push_back(Eigen::VectorXd::Zero(sizes[j]));
  }
  return AnnNet(sizes, std::move(w), std::move(b), std::vector<Range>(sizes.front()),
                std::vector<Range>(sizes.back()), hidden);
}

void AnnNet::set_ranges(std::vector<Range> input_ranges, std::vector<Range> output_ranges) {
  if (static_cast<int>(input_ranges.size()) != sizes_.front() ||
      static_cast<int>(output_ranges.size()) != sizes_.back())
    throw InputError("ANN: need one min/max pair per input and per output");
  for (const auto* rs : {&input_ranges, &output_ranges})
    for (const Range& r : *rs)
      if (!(std::isfinite(r.min) && std::isfinite(r.max) && r.min < r.max))
        throw InputError("ANN: a min/max pair must be finite with min < max");
  in_range_ = std::move(input_ranges);
  out_range_ = std::move(output_ranges);
  rebuild_packed();
}

int AnnNet::parameter_count() const {
  int n = 0;
  for (size_t j = 0; j < weights_.size(); ++j) n += weights_[j].size() + biases_[j].size();
  return n;
}

Eigen::VectorXd AnnNet::parameters() const {
  Eigen::VectorXd p(parameter_count());
  int o = 0;
  for (size_t j = 0; j < weights_.size(); ++j) {
    for (int k = 0; k < weights_[j].rows(); ++k)
      for (int m = 0; m < weights_[j].cols(); ++m) p[o++] = weights_[j](k, m);
    for (int k = 0; k < biases_[j].size(); ++k) p[o++] = biases_[j][k];
  }
  return p;
}

void AnnNet::set_parameters(const Eigen::VectorXd& p) {
  if (p.size() != parameter_count()) throw InputError("ANN: parameter vector has the wrong length");
  int o = 0;
  for (size_t j = 0; j < weights_.size(); ++j) {
    for (int k = 0; k < weights_[j].rows(); ++k)
      for (int m = 0; m < weights_[j].cols(); ++m) weights_[j](k, m) = p[o++];
    for (int k = 0; k < biases_[j].size(); ++k) biases_[j][k] = p[o++];
  }
  rebuild_packed();
}

void AnnNet::rebuild_packed() {
  packed_rows_.clear();
  packed_cols_.clear();
  max_width_ = *std::max_element(sizes_.begin(), sizes_.end());
  for (size_t j = 0; j < weights_.size(); ++j) {
    const Eigen::MatrixXd& w = weights_[j];
    std::vector<double> rm(static_cast<size_t>(w.size()));
    for (int k = 0; k < w.rows(); ++k)
      for (int m = 0; m < w.cols(); ++m) rm[static_cast<size_t>(k) * w.cols() + m] = w(k, m);
    packed_rows_.push_back(std::move(rm));
    const size_t pad = bias_stride(static_cast<int>(w.rows()));
    AlignedDoubles cm(pad + static_cast<size_t>(w.size()), 0.0);
    std::copy_n(biases_[j].data(), w.rows(), cm.data());
    std::copy_n(w.data(), w.size(), cm.data() + pad);  // Eigen's storage is column-major
    packed_cols_.push_back(std::move(cm));
  }
}

// model.md eq. (25) layer by layer; derivatives by forward propagation of one tangent per input
// (for two inputs this is cheaper than one reverse sweep per output and gives the same values).
ANNSPH_MULTIVERSION void AnnNet::evaluate(const double* x, double* y, double* jac) const {
  const int n1 = inputs(), nL = outputs(), W = max_width_;
  alignas(kCacheLine) double sa[kStackWidth], sb[kStackWidth], ta[kStackWidth * kStackInputs], tb[kStackWidth * kStackInputs];
  std::vector<double> heap;
  double *cur = sa, *nxt = sb, *tcur = ta, *tnxt = tb;
  if (W > kStackWidth || n1 > kStackInputs) {
    heap.assign(static_cast<size_t>(2 * W + 2 * W * n1), 0.0);
    cur = heap.data();
    nxt = cur + W;
    tcur = nxt + W;
    tnxt = tcur + W * n1;
  }
  for (int i = 0; i < n1; ++i) cur[i] = (x[i] - in_range_[i].min) / in_range_[i].span();  // model.md §7.2
  const int nt = jac ? n1 : 0;
  for (int i = 0; i < nt; ++i)
    for (int m = 0; m < n1; ++m) tcur[i * W + m] = (i == m) ? 1.0 : 0.0;

  const int nlayers = static_cast<int>(weights_.size());
  for (int j = 0; j < nlayers; ++j) {
    const int nin = sizes_[j], nout = sizes_[j + 1];
    const double* b = packed_cols_[j].data();
    const double* w = b + bias_stride(nout);
    switch (nout) {  // width-specialised kernels, inlined into each target clone
      case 3: layer_scalar<3>(nout, nin, w, b, cur, nxt, nt, tcur, tnxt, W); break;
      case 8: layer_scalar<8>(nout, nin, w, b, cur, nxt, nt, tcur, tnxt, W); break;
      case 16: layer_scalar<16>(nout, nin, w, b, cur, nxt, nt, tcur, tnxt, W); break;
      case 32: layer_scalar<32>(nout, nin, w, b, cur, nxt, nt, tcur, tnxt, W); break;
      default: layer_scalar<0>(nout, nin, w, b, cur, nxt, nt, tcur, tnxt, W);
    }
    if (j == nlayers - 1) {
      for (int k = 0; k < nout; ++k) {
        const double a = sigmoid(nxt[k]);
        nxt[k] = a;
        for (int i = 0; i < nt; ++i) tnxt[i * W + k] *= a * (1.0 - a);
      }
    } else if (hidden_ == HiddenActivation::kLeakyRelu) {
      for (int i = 0; i < nt; ++i)
        for (int k = 0; k < nout; ++k) tnxt[i * W + k] *= leaky_slope(nxt[k]);
      for (int k = 0; k < nout; ++k) nxt[k] = leaky(nxt[k]);
    } else {
      for (int k = 0; k < nout; ++k) {
        double f, sl;
        leaky_softplus(nxt[k], f, sl);
        nxt[k] = f;
        for (int i = 0; i < nt; ++i) tnxt[i * W + k] *= sl;
      }
    }
    std::swap(cur, nxt);
    std::swap(tcur, tnxt);
  }
  for (int o = 0; o < nL; ++o) {
    y[o] = out_range_[o].min + cur[o] * out_range_[o].span();  // model.md §7.2
    for (int i = 0; i < nt; ++i) jac[o * n1 + i] = tcur[i * W + o] * out_range_[o].span() / in_range_[i].span();
  }
}

// Blocks of kBlock states, neuron-major: row k of a block holds neuron k for the kBlock states,
// then for the tangents of each input, so one weight pass serves values and derivatives.
ANNSPH_MULTIVERSION void AnnNet::evaluate_batch(int n, const double* const* x, double* const* y, double* const* jac) const {
  static_assert(kBlock % kChunk == 0);
  const int n1 = inputs(), nL = outputs(), W = max_width_;
  const int nt = jac ? n1 : 0;
  const int ld = kBlock * (1 + nt);
  const int nlayers = static_cast<int>(weights_.size());
  AlignedDoubles buf(static_cast<size_t>(2) * W * ld);
  double* cur = buf.data();
  double* nxt = cur + static_cast<size_t>(W) * ld;

  for (int start = 0; start < n; start += kBlock) {
    const int nb = std::min(kBlock, n - start);
    for (int i = 0; i < n1; ++i) {
      double* row = cur + static_cast<size_t>(i) * ld;
      const double lo = in_range_[i].min, inv = 1.0 / in_range_[i].span();
      for (int s = 0; s < nb; ++s) row[s] = (x[i][start + s] - lo) * inv;  // model.md §7.2
      for (int s = nb; s < kBlock; ++s) row[s] = 0.0;
      for (int t = 0; t < nt; ++t) std::fill_n(row + kBlock * (1 + t), kBlock, t == i ? 1.0 : 0.0);
    }
    double* bufs[2] = {cur, nxt};
    for (int j = 0; j < nlayers; ++j)
      forward_layer_block(sizes_[j], sizes_[j + 1], packed_rows_[j].data(), biases_[j].data(), bufs[j % 2],
                          bufs[(j + 1) % 2], ld, nt, j == nlayers - 1, hidden_);
    if (nlayers % 2) std::swap(cur, nxt);
    for (int o = 0; o < nL; ++o) {
      const double* row = cur + static_cast<size_t>(o) * ld;
      const double lo = out_range_[o].min, sp = out_range_[o].span();
      for (int s = 0; s < nb; ++s) y[o][start + s] = lo + row[s] * sp;  // model.md §7.2
      for (int i = 0; i < nt; ++i) {
        const double f = sp / in_range_[i].span();
        for (int s = 0; s < nb; ++s) jac[o * n1 + i][start + s] = row[kBlock * (1 + i) + s] * f;
      }
    }
  }
}

}  // namespace annsph::eos
