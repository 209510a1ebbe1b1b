#pragma once
// Wall seconds since the shot started (progress lines, summary.json).
#include <chrono>

namespace annsph::shot {

class WallClock {
 public:
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }

 private:
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

}  // namespace annsph::shot
