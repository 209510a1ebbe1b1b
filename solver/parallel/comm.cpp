#include "comm.hpp"

#include <algorithm>
#include <cstdlib>

namespace annsph::parallel {

namespace {
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}
}  // namespace

Environment::Environment(int& argc, char**& argv) {
  if (!launched_by_mpi()) return;
  MPI_Init(&argc, &argv);
  initialised_ = true;
}

Environment::~Environment() {
  if (initialised_) MPI_Finalize();
}

Comm Comm::world() {
  Comm c;
  int init = 0;
  MPI_Initialized(&init);
  if (!init) return c;
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size == 1) return c;
  c.comm_ = MPI_COMM_WORLD;
  c.size_ = size;
  MPI_Comm_rank(MPI_COMM_WORLD, &c.rank_);
  return c;
}

namespace {
template <class T>
T reduce(const Comm& c, T v, MPI_Datatype t, MPI_Op op) {
  if (c.serial()) return v;
  const MpiTimer timer(c);
  c.count_collective(sizeof(T));
  T r{};
  MPI_Allreduce(&v, &r, 1, t, op, c.handle());
  return r;
}
}  // namespace

double Comm::sum(double v) const { return reduce(*this, v, MPI_DOUBLE, MPI_SUM); }
double Comm::max(double v) const { return reduce(*this, v, MPI_DOUBLE, MPI_MAX); }
double Comm::min(double v) const { return reduce(*this, v, MPI_DOUBLE, MPI_MIN); }
long Comm::sum(long v) const { return reduce(*this, v, MPI_LONG, MPI_SUM); }
std::uint64_t Comm::min(std::uint64_t v) const { return reduce(*this, v, MPI_UINT64_T, MPI_MIN); }
bool Comm::any(bool v) const { return reduce(*this, static_cast<int>(v), MPI_INT, MPI_LOR) != 0; }

void Comm::sum(std::int64_t* v, int n) const {
  if (serial()) return;
  const MpiTimer timer(*this);
  count_collective(8 * static_cast<std::size_t>(n));
  MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_INT64_T, MPI_SUM, comm_);
}

bool Comm::bcast(bool v, int root) const {
  if (serial()) return v;
  const MpiTimer timer(*this);
  int x = v;
  count_collective(rank_ == root ? sizeof x : 0);
  MPI_Bcast(&x, 1, MPI_INT, root, comm_);
  return x != 0;
}

void Comm::bcast(std::string& s, int root) const {
  if (serial()) return;
  const MpiTimer timer(*this);
  long len = static_cast<long>(s.size());
  count_collective(rank_ == root ? sizeof len : 0);
  count_collective(rank_ == root ? s.size() : 0);
  MPI_Bcast(&len, 1, MPI_LONG, root, comm_);
  s.resize(static_cast<std::size_t>(len));
  MPI_Bcast(s.data(), static_cast<int>(len), MPI_CHAR, root, comm_);
}

std::vector<double> Comm::allgather(double v) const {
  std::vector<double> all(size_, v);
  if (serial()) return all;
  const MpiTimer timer(*this);
  count_collective(sizeof v);
  MPI_Allgather(&v, 1, MPI_DOUBLE, all.data(), 1, MPI_DOUBLE, comm_);
  return all;
}

void Comm::sum(std::span<ExactSum> s) const {
  if (serial() || s.empty()) return;
  std::vector<std::int64_t> words(s.size() * ExactSum::kWords);
  for (std::size_t i = 0; i < s.size(); ++i) s[i].pack(words.data() + i * ExactSum::kWords);
  sum(words.data(), static_cast<int>(words.size()));
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = ExactSum::unpack(words.data() + i * ExactSum::kWords);
}

void Comm::gather(const double* mine, std::size_t count, AlignedDoubles& whole, const std::vector<Range>& ranges,
                  int root) const {
  if (serial()) {
    whole.assign(mine, mine + count);
    return;
  }
  const MpiTimer timer(*this);
  std::vector<int> counts(size_), displs(size_);
  for (int r = 0; r < size_; ++r)
    counts[r] = static_cast<int>(ranges[r].size()), displs[r] = static_cast<int>(ranges[r].first);
  if (rank_ == root) whole.resize(ranges.back().last);
  count_collective(8 * count);
  MPI_Gatherv(mine, static_cast<int>(count), MPI_DOUBLE, rank_ == root ? whole.data() : nullptr, counts.data(),
              displs.data(), MPI_DOUBLE, root, comm_);
}

}  // namespace annsph::parallel
