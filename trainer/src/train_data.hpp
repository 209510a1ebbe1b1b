#pragma once
// The training set as the trainer sees it: read from the md stage's HDF5, validated, split
// into training and held-out parts by a seeded shuffle, and normalised the way the EOS file
// will store it (inputs to [0,1] by the data range, outputs by a padded range so that sigmoid
// targets sit inside (0,1), away from where the net cannot go).
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "annsph/eos/ann_net.hpp"

namespace annsph::trainer {

struct RawSet {  // SI, one entry per pair
  std::vector<double> rho, E, P, T, K;
  long size() const { return static_cast<long>(rho.size()); }
};

// Reads /dataset (and /validation/dataset when present). Errors name the file and dataset.
RawSet read_raw_set(const std::string& h5_path, const std::string& group, bool required);

struct Normaliser {
  std::vector<eos::Range> in, out;        // as stored in the EOS file (out padded)
  std::vector<eos::Range> out_data;       // unpadded data ranges: the error scale
  static Normaliser from_data(const RawSet& d, double pad_fraction);
};

struct Batch {       // normalised, columns are samples
  Eigen::MatrixXd X;  // 2 x n
  Eigen::MatrixXd Y;  // 3 x n
  long n() const { return X.cols(); }
};

Batch normalise(const RawSet& d, const Normaliser& nz);
// Seeded shuffle; the held-out part gets round(fraction * n) samples.
void split(const Batch& all, double heldout_fraction, std::uint64_t seed, Batch& train, Batch& heldout);

}  // namespace annsph::trainer
