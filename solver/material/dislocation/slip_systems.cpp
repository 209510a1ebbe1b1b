#include "slip_systems.hpp"

#include <cmath>

namespace annsph::material {

SlipSystems::SlipSystems() {
  const double normals[4][3] = {{1, 1, 1}, {-1, 1, 1}, {1, -1, 1}, {1, 1, -1}};
  int d = 0;
  for (const auto& nn : normals) {
    // the three <110> directions perpendicular to this normal
    const double cand[6][3] = {{1, -1, 0}, {1, 0, -1}, {0, 1, -1}, {1, 1, 0}, {1, 0, 1}, {0, 1, 1}};
    for (const auto& c : cand) {
      if (nn[0] * c[0] + nn[1] * c[1] + nn[2] * c[2] != 0) continue;
      for (int k = 0; k < 3; ++k) n[d][k] = nn[k] / std::sqrt(3.0), b[d][k] = c[k] / std::sqrt(2.0);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) M0[d][3 * i + j] = 0.5 * (b[d][i] * n[d][j] + n[d][i] * b[d][j]);
      ++d;
    }
  }
}

const SlipSystems& fcc_slip_systems() {
  static const SlipSystems s;
  return s;
}

namespace {
std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
double unit(std::uint64_t x) { return (static_cast<double>(x >> 11) + 0.5) * 0x1.0p-53; }
}  // namespace

void random_rotation(std::uint64_t seed, std::uint64_t index, double* Q) {
  const std::uint64_t h = splitmix(seed * 0x100000001B3ull ^ splitmix(index));
  const double u1 = unit(h), u2 = unit(splitmix(h + 1)), u3 = unit(splitmix(h + 2));
  const double a = std::sqrt(1 - u1), c = std::sqrt(u1), tp = 2 * M_PI;
  const double qx = a * std::sin(tp * u2), qy = a * std::cos(tp * u2), qz = c * std::sin(tp * u3), qw = c * std::cos(tp * u3);
  Q[0] = 1 - 2 * (qy * qy + qz * qz), Q[1] = 2 * (qx * qy - qz * qw), Q[2] = 2 * (qx * qz + qy * qw);
  Q[3] = 2 * (qx * qy + qz * qw), Q[4] = 1 - 2 * (qx * qx + qz * qz), Q[5] = 2 * (qy * qz - qx * qw);
  Q[6] = 2 * (qx * qz - qy * qw), Q[7] = 2 * (qy * qz + qx * qw), Q[8] = 1 - 2 * (qx * qx + qy * qy);
}

}  // namespace annsph::material
