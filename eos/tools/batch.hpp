#pragma once
// Batch evaluation for eos-query: streams points through the EOS in chunks, so millions of
// points never sit in memory at once. The mode follows from the input columns.
#include <cstdint>
#include <string>
#include <vector>

#include "annsph/eos/ann_eos.hpp"

namespace annsph::eos::query {

enum class Mode { RhoE, RhoT, PT };

struct Columns {  // one chunk, structure of arrays, SI
  std::vector<double> a, b;  // the two given quantities, in Mode order
};

struct Solved {
  std::vector<double> rho, E, P, T, K;
  std::vector<std::uint8_t> in_range;
  long failed = 0;  // inverse queries with no solution (rows written as NaN)
};

// Solves one chunk: forward through the batched call, inverse point by point.
Solved solve_chunk(const AnnEos& eos, Mode mode, const Columns& in);

long batch_csv(const AnnEos& eos, const std::string& in, const std::string& out);
long batch_hdf5(const AnnEos& eos, const std::string& in, const std::string& out);

}  // namespace annsph::eos::query
