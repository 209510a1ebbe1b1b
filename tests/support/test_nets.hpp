#pragma once
// Nets the tests build themselves (never hand-copied numbers) and an independent evaluator.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <unistd.h>

#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "annsph/common/error.hpp"
#include "annsph/eos/ann_net.hpp"
#include "annsph/eos/annp_format.hpp"
#include "annsph/eos/net_init.hpp"

namespace annsph::test {

// The net as Cu.EOS.ANNp text, and back (errors name "net.ANNp").
inline std::string annp_text(const eos::AnnNet& net) {
  std::ostringstream s;
  eos::write_annp(s, net);
  return s.str();
}
inline eos::AnnNet annp_from_text(const std::string& t) {
  std::istringstream s(t);
  return eos::read_annp(s, "net.ANNp");
}

// The batched evaluation of states given one column per input; returns one column per output.
inline std::vector<std::vector<double>> evaluate_columns(const eos::AnnNet& net, const std::vector<std::vector<double>>& x) {
  const int n = x.empty() ? 0 : static_cast<int>(x[0].size());
  std::vector<std::vector<double>> y(net.outputs(), std::vector<double>(n));
  std::vector<const double*> xp;
  std::vector<double*> yp;
  for (auto& v : x) xp.push_back(v.data());
  for (auto& v : y) yp.push_back(v.data());
  net.evaluate_batch(n, xp.data(), yp.data());
  return y;
}

inline std::vector<eos::Range> eos_inputs() { return {{7000, 10000}, {-2e5, 1.5e6}}; }
inline std::vector<eos::Range> eos_outputs() { return {{-2e10, 1.2e11}, {50, 1200}, {5e10, 6e11}}; }

inline eos::AnnNet random_eos_net(std::uint64_t seed, std::vector<int> sizes = {2, 16, 16, 16, 16, 3},
                                  eos::HiddenActivation hidden = eos::HiddenActivation::kLeakyRelu) {
  std::vector<eos::Range> in, out;
  for (int i = 0; i < sizes.front(); ++i) in.push_back(i < 2 ? eos_inputs()[i] : eos::Range{-1.0, 1.0 + i});
  for (int o = 0; o < sizes.back(); ++o) out.push_back(o < 3 ? eos_outputs()[o] : eos::Range{0.0, 1.0 + o});
  eos::AnnNet net = eos::random_net(sizes, seed, in, out, 0.3);
  net.set_hidden_activation(hidden);
  return net;
}

// Independent evaluation of model.md eqs. (25)-(27) (or (26s)): naive loops in long double, straight from the text.
inline std::vector<long double> reference_eval(const eos::AnnNet& net, const std::vector<double>& x) {
  std::vector<long double> z(x.size());
  for (size_t i = 0; i < x.size(); ++i)
    z[i] = ((long double)x[i] - net.input_ranges()[i].min) /
           ((long double)net.input_ranges()[i].max - net.input_ranges()[i].min);
  for (int j = 0; j + 1 < net.layers(); ++j) {
    const auto& w = net.weights(j);
    std::vector<long double> nz(w.rows());
    for (int k = 0; k < w.rows(); ++k) {
      long double a = net.biases(j)[k];
      for (int m = 0; m < w.cols(); ++m) a += (long double)w(k, m) * z[m];
      if (j + 2 == net.layers()) nz[k] = 1.0L / (1.0L + std::exp(-a));
      else if (net.hidden_activation() == eos::HiddenActivation::kLeakyRelu) nz[k] = a >= 0 ? a : 0.01L * a;
      else nz[k] = 0.01L * a + 0.99L * (std::log1p(std::exp(a)) - std::log(2.0L));  // model.md eq. (26s)
    }
    z = nz;
  }
  for (size_t o = 0; o < z.size(); ++o)
    z[o] = net.output_ranges()[o].min + z[o] * ((long double)net.output_ranges()[o].max - net.output_ranges()[o].min);
  return z;
}

// A 2-2-3 net whose hidden layer is the identity on the normalised box, so that each output is
// exactly min + span * sigmoid(a X_rho + c X_E + d): a known function with known derivatives.
struct KnownNet {
  double a[3] = {2.0, -1.0, 0.5}, c[3] = {1.0, 3.0, -0.5}, d[3] = {-1.0, -1.5, 0.2};
  eos::AnnNet net() const {
    Eigen::MatrixXd w1 = Eigen::MatrixXd::Identity(2, 2), w2(3, 2);
    Eigen::VectorXd b1 = Eigen::VectorXd::Zero(2), b2(3);
    for (int o = 0; o < 3; ++o) w2(o, 0) = a[o], w2(o, 1) = c[o], b2[o] = d[o];
    return eos::AnnNet({2, 2, 3}, {w1, w2}, {b1, b2}, eos_inputs(), eos_outputs());
  }
  static double sig(double z) { return 1.0 / (1.0 + std::exp(-z)); }
  double X(int i, double v) const { return (v - eos_inputs()[i].min) / eos_inputs()[i].span(); }
  double value(int o, double rho, double E) const {
    return eos_outputs()[o].min + eos_outputs()[o].span() * sig(a[o] * X(0, rho) + c[o] * X(1, E) + d[o]);
  }
  double deriv(int o, int i, double rho, double E) const {
    const double s = sig(a[o] * X(0, rho) + c[o] * X(1, E) + d[o]);
    return eos_outputs()[o].span() * s * (1 - s) * (i == 0 ? a[o] : c[o]) / eos_inputs()[i].span();
  }
};

inline std::filesystem::path temp_dir(const std::string& name) {
  auto p = std::filesystem::temp_directory_path() / ("annsph_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

inline std::string fmt_double(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

inline double rel(double a, double b) { return std::fabs(a - b) / std::max(std::fabs(b), 1e-300); }

}  // namespace annsph::test
