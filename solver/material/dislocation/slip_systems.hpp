#pragma once
// The 12 {111}<110> slip systems of FCC (model.md §3) in the crystal frame, and the lattice
// orientation of a particle as one rotation Q (M_d = Q M0_d Q^T: equivalent to integrating
// model.md eq. (12) for 12 tensors, at a twelfth of the cost).
#include <array>
#include <cstdint>

namespace annsph::material {

inline constexpr int kSlipSystems = 12;

struct SlipSystems {
  std::array<std::array<double, 9>, kSlipSystems> M0;  // (b^ n^ + n^ b^) / 2, crystal frame
  std::array<std::array<double, 3>, kSlipSystems> b, n;
  SlipSystems();
};

const SlipSystems& fcc_slip_systems();

// Uniform random rotation (Shoemake's quaternion method) from a counter-based hash of
// (seed, index): the same particle gets the same grain whatever the thread count.
void random_rotation(std::uint64_t seed, std::uint64_t index, double* Q);

}  // namespace annsph::material
