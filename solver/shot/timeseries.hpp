#pragma once
// DIR/timeseries.csv: one row of the rod's state (SI, units in the header) per call.
#include <memory>
#include <ostream>
#include <string>

#include "../run/simulation.hpp"

namespace annsph::shot {

class Timeseries {
 public:
  // Rank 0 (writer) writes. A resumed run drops the rows from the checkpoint's time on (the run
  // before wrote them; the resumed run writes them again) and appends.
  Timeseries(const std::string& dir, bool writer, bool resumed, double resumed_at);
  void row(run::Simulation& sim);  // collective
  void close();

 private:
  bool writer_;
  std::unique_ptr<std::ostream> out_;  // opened with O_NOFOLLOW: never through a planted symlink
};

}  // namespace annsph::shot
