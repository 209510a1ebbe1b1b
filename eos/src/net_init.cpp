#include "annsph/eos/net_init.hpp"

#include <cmath>
#include <random>

namespace annsph::eos {

AnnNet random_net(const std::vector<int>& sizes, std::uint64_t seed, std::vector<Range> input_ranges,
                  std::vector<Range> output_ranges, double bias_scale) {
  std::mt19937_64 rng(seed);  // mt19937_64 output is specified by the standard: same nets everywhere
  std::vector<Eigen::MatrixXd> w;
  std::vector<Eigen::VectorXd> b;
  // Box-Muller on the raw engine: std::normal_distribution is implementation-defined.
  auto uniform = [&] { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53; };
  auto normal = [&] { return std::sqrt(-2.0 * std::log(uniform())) * std::cos(2.0 * M_PI * uniform()); };
  for (size_t j = 1; j < sizes.size(); ++j) {
    const double s = std::sqrt(2.0 / sizes[j - 1]);
    Eigen::MatrixXd m(sizes[j], sizes[j - 1]);
    for (int k = 0; k < m.rows(); ++k)
      for (int c = 0; c < m.cols(); ++c) m(k, c) = s * normal();
    Eigen::VectorXd v(sizes[j]);
    for (int k = 0; k < v.size(); ++k) v[k] = bias_scale * normal();
    w.push_back(std::move(m));
    b.push_back(std::move(v));
  }
  return AnnNet(sizes, std::move(w), std::move(b), std::move(input_ranges), std::move(output_ranges));
}

}  // namespace annsph::eos
