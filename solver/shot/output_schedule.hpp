#pragma once
// What a shot writes when (the scene's /output): a time-series row every timeseries_every_steps
// steps, a snapshot and a checkpoint every snapshot_every_s and checkpoint_every_s of simulated
// time, a progress line every progress_every_s wall seconds, and the final state.
#include <string>

#include "../run/simulation.hpp"
#include "timeseries.hpp"
#include "wall_clock.hpp"

namespace annsph::shot {

class OutputSchedule {
 public:
  // Every rank builds one (outputs are collective); rank 0 writes, except the HDF5 snapshots and the
  // checkpoint, which every rank writes its particles of.
  OutputSchedule(run::Simulation& sim, const std::string& dir, bool resumed, bool quiet, const WallClock& wall);
  void start();       // collective: the initial row (not on a resumed run)
  void after_step();  // collective: what is due after the step just taken
  void finish();      // collective: the last row, snapshots/final.* and the checkpoint
  double seconds() const { return seconds_; }  // wall seconds the outputs due after steps took

 private:
  void snapshot(const std::string& stem);  // collective: snapshots/STEM.h5 + .xmf, STEM.xyz
  void progress();
  run::Simulation& sim_;
  std::string dir_, checkpoint_;
  bool writer_, resumed_, quiet_;
  const WallClock& wall_;
  Timeseries ts_;
  double next_snapshot_, next_checkpoint_, next_progress_ = 0;
  int snapshot_index_ = 0;
  double seconds_ = 0;
};

}  // namespace annsph::shot
