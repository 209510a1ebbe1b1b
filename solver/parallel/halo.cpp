#include "halo.hpp"

#include <algorithm>
#include <limits>

namespace annsph::parallel {
namespace {
constexpr int kPlanTag = 701, kFieldTag = 702;
// two slabs whose gap along the axis is below the reach exchange halos (symmetric)
bool near(const double* a, const double* b, double reach) {
  if (a[0] > a[1] || b[0] > b[1]) return false;  // an empty slab
  return a[0] - reach <= b[1] && b[0] - reach <= a[1];
}
}  // namespace

void Halo::plan(const Comm& comm, std::size_t first, std::size_t last, std::size_t base, std::span<const double> z,
                double reach) {
  peers_.clear();
  received_.clear();
  if (comm.serial()) return;
  const MpiTimer timer(comm);
  const int me = comm.rank(), nr = comm.size();
  const Range own{first, last};
  double ext[2] = {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (std::size_t i = own.first; i < own.last; ++i) ext[0] = std::min(ext[0], z[i]), ext[1] = std::max(ext[1], z[i]);
  std::vector<double> all(2 * nr);
  comm.count_collective(sizeof ext);
  MPI_Allgather(ext, 2, MPI_DOUBLE, all.data(), 2, MPI_DOUBLE, comm.handle());
  for (int r = 0; r < nr; ++r) {
    if (r == me || !near(ext, &all[2 * r], reach)) continue;
    Peer p{r, {}, {}};
    const double lo = all[2 * r] - reach, hi = all[2 * r + 1] + reach;
    for (std::size_t i = own.first; i < own.last; ++i)
      if (z[i] >= lo && z[i] <= hi) p.send.push_back(static_cast<std::uint32_t>(base + i));
    peers_.push_back(std::move(p));
  }
  std::vector<MPI_Request> req(peers_.size());
  for (std::size_t k = 0; k < peers_.size(); ++k) {
    MPI_Isend(peers_[k].send.data(), static_cast<int>(peers_[k].send.size()), MPI_UINT32_T, peers_[k].rank, kPlanTag,
              comm.handle(), &req[k]);
    comm.count_send(4 * peers_[k].send.size());
  }
  for (auto& p : peers_) {  // peers are in rank order and own ascending blocks: received_ stays sorted
    MPI_Status st;
    MPI_Probe(p.rank, kPlanTag, comm.handle(), &st);
    int count = 0;
    MPI_Get_count(&st, MPI_UINT32_T, &count);
    p.recv.resize(count);
    MPI_Recv(p.recv.data(), count, MPI_UINT32_T, p.rank, kPlanTag, comm.handle(), MPI_STATUS_IGNORE);
    received_.insert(received_.end(), p.recv.begin(), p.recv.end());
  }
  MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);
}

void Halo::localise(std::size_t base) {
  const auto shift = [base](std::vector<std::uint32_t>& v) {
    for (auto& i : v) i = static_cast<std::uint32_t>(i - base);
  };
  for (auto& p : peers_) shift(p.send), shift(p.recv);
  shift(received_);
}

std::size_t Halo::sent() const {
  std::size_t s = 0;
  for (const auto& p : peers_) s += p.send.size();
  return s;
}

void Halo::exchange(const Comm& comm, std::span<AlignedDoubles* const> fields) const {
  if (comm.serial() || peers_.empty()) return;
  const MpiTimer timer(comm);
  const std::size_t nf = fields.size();
  std::vector<std::vector<double>> out(peers_.size()), in(peers_.size());
  std::vector<MPI_Request> req(2 * peers_.size());
  for (std::size_t k = 0; k < peers_.size(); ++k) {
    const Peer& p = peers_[k];
    in[k].resize(p.recv.size() * nf);
    MPI_Irecv(in[k].data(), static_cast<int>(in[k].size()), MPI_DOUBLE, p.rank, kFieldTag, comm.handle(), &req[2 * k]);
    auto& b = out[k];
    b.resize(p.send.size() * nf);
    for (std::size_t f = 0; f < nf; ++f) {
      const double* src = fields[f]->data();
      double* dst = b.data() + f * p.send.size();
      for (std::size_t s = 0; s < p.send.size(); ++s) dst[s] = src[p.send[s]];
    }
    MPI_Isend(b.data(), static_cast<int>(b.size()), MPI_DOUBLE, p.rank, kFieldTag, comm.handle(), &req[2 * k + 1]);
    comm.count_send(8 * b.size());
  }
  MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);
  for (std::size_t k = 0; k < peers_.size(); ++k) {
    const Peer& p = peers_[k];
    for (std::size_t f = 0; f < nf; ++f) {
      double* dst = fields[f]->data();
      const double* src = in[k].data() + f * p.recv.size();
      for (std::size_t s = 0; s < p.recv.size(); ++s) dst[p.recv[s]] = src[s];
    }
  }
}

}  // namespace annsph::parallel
