#pragma once
// The solver's view of MPI: a communicator that is a single rank (no MPI call at all) unless MPI
// was initialised and the world has more than one rank. Everything a step needs across ranks is
// here: reductions of a few scalars, the owner's broadcast of a message, and the gather of owned
// blocks for outputs. Reductions of min/max/any/integers are exact, so decisions taken on them (the
// step size, neighbour-list rebuilds, failures) are the same on every rank and for every rank count.
#include <mpi.h>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "annsph/common/aligned_allocator.hpp"
#include "exact_sum.hpp"
#include "partition.hpp"

namespace annsph::parallel {

// What a rank has sent since the start, counted where it is sent (here and in halo.cpp, migrate.cpp).
// Units: bytes of payload, messages.
struct Traffic {
  double bytes = 0;   // point to point: halo plans and exchanges, migration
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
  // Exact totals over all ranks, in place: each rank adds its own terms, in any order and split over
  // any number of threads, to one ExactSum per quantity; one Allreduce of all their limbs leaves on
  // every rank the accumulators of all terms, whose values are the same bit for bit for any rank and
  // thread count (docs/model.md §6.8). A latency of ~log2(ranks) hops, 8 ExactSum::kWords bytes each.
  void sum(std::span<ExactSum> s) const;
  // Root ends with the whole field (of ranges.back().last values, in global-id order): rank r sends
  // its `count` values of the ids [ranges[r].first, ranges[r].last).
  void gather(const double* mine, std::size_t count, AlignedDoubles& whole, const std::vector<Range>& ranges,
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
