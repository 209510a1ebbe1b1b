#pragma once
// The solver's view of MPI: a communicator that is a single rank (no MPI call at all) unless MPI
// was initialised and the world has more than one rank. Everything a step needs across ranks is
// here: reductions of a few scalars, the owner's broadcast of a message, and the gather of owned
// blocks for outputs. Reductions of min/max/any/integers are exact, so decisions taken on them (the
// step size, neighbour-list rebuilds, failures) are the same on every rank and for every rank count.
#include <mpi.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "partition.hpp"

namespace annsph::parallel {

// What a rank has sent since the start, counted where it is sent (here and in halo.cpp, migrate.cpp).
// Units: bytes of payload, messages.
struct Traffic {
  double bytes = 0;   // point to point: halo plans and exchanges, migration, the ordered-sum chain
  long messages = 0;
  long collectives = 0;          // reductions, broadcasts, gathers: each a latency of ~log2(ranks) hops
  double collective_bytes = 0;   // this rank's contribution to them
};

class Comm {
 public:
  Comm() = default;        // one rank
  static Comm world();     // MPI_COMM_WORLD when MPI is initialised, else one rank
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool serial() const { return size_ == 1; }
  MPI_Comm handle() const { return comm_; }

  double sum(double v) const;
  double max(double v) const;
  double min(double v) const;
  long sum(long v) const;
  void sum(std::int64_t* v, int n) const;  // in place, exact
  std::uint64_t min(std::uint64_t v) const;
  bool any(bool v) const;
  bool bcast(bool v, int root) const;
  void bcast(std::string& s, int root) const;
  std::vector<double> allgather(double v) const;  // one value per rank, in rank order
  // Sums in the order one rank would form them, so that the totals are the same bit for bit on any
  // rank and thread count: rank r continues rank r-1's partial sums (add(acc) adds this rank's terms
  // to acc, one after the other in ascending global id) and passes them on; every rank gets the last
  // rank's totals. Needs what the slabs give: rank r's global ids all below rank r+1's. A chain:
  // its latency grows with the rank count (a few such sums per step).
  void ordered_sum(std::span<double> acc, const std::function<void(std::span<double>)>& add) const;
  // Root ends with the whole field (of ranges.back().last values, in global-id order): rank r sends
  // its `count` values of the ids [ranges[r].first, ranges[r].last).
  void gather(const double* mine, std::size_t count, std::vector<double>& whole, const std::vector<Range>& ranges,
              int root) const;

  // Wall seconds this rank spent inside MPI (waiting for the others included), shared by copies.
  double seconds_in_mpi() const { return *mpi_s_; }
  void add_mpi_time(double s) const { *mpi_s_ += s; }
  const Traffic& traffic() const { return *traffic_; }
  void count_send(std::size_t bytes) const { traffic_->bytes += static_cast<double>(bytes), ++traffic_->messages; }
  void count_collective(std::size_t bytes) const {
    traffic_->collective_bytes += static_cast<double>(bytes), ++traffic_->collectives;
  }

 private:
  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1;
  std::shared_ptr<double> mpi_s_ = std::make_shared<double>(0.0);
  std::shared_ptr<Traffic> traffic_ = std::make_shared<Traffic>();
};

// MPI for the lifetime of main(), initialised only when a launcher (mpirun, srun) started the
// process: a plain start stays one rank and skips MPI's start-up, which the many short runs of a
// calibration and of the tests would otherwise pay each time (bench/results/design_measurements.md).
class Environment {
 public:
  Environment(int& argc, char**& argv);
  ~Environment();
  Environment(const Environment&) = delete;
  Environment& operator=(const Environment&) = delete;

 private:
  bool initialised_ = false;
};

// Adds the lifetime of the scope to the communicator's MPI time.
class MpiTimer {
 public:
  explicit MpiTimer(const Comm& c) : c_(c), t0_(MPI_Wtime()) {}
  ~MpiTimer() { c_.add_mpi_time(MPI_Wtime() - t0_); }
  MpiTimer(const MpiTimer&) = delete;
  MpiTimer& operator=(const MpiTimer&) = delete;

 private:
  const Comm& c_;
  double t0_;
};

}  // namespace annsph::parallel
