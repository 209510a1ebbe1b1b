#pragma once
// Wall seconds a rank spent in each phase of its steps (sph-bench and summary.json report them).
#include <chrono>

namespace annsph::run {

struct PhaseTimes {
  double neighbours = 0, eos = 0, sph = 0, material = 0, integrate = 0, output = 0;
};

// Adds the seconds from its construction to the end of its scope to one phase.
class PhaseTimer {
 public:
  explicit PhaseTimer(double& phase) : phase_(phase), t0_(std::chrono::steady_clock::now()) {}
  ~PhaseTimer() { phase_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

 private:
  double& phase_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace annsph::run
