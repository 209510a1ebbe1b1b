#pragma once
// Seeded random initialisation (He-scaled normal weights, zero biases), shared by the
// trainer's initial nets, the tests' random nets and the benchmark.
#include <cstdint>
#include <vector>

#include "annsph/eos/ann_net.hpp"

namespace annsph::eos {

AnnNet random_net(const std::vector<int>& sizes, std::uint64_t seed, std::vector<Range> input_ranges,
                  std::vector<Range> output_ranges, double bias_scale = 0.0);

}  // namespace annsph::eos
