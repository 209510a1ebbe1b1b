#include "migrate.hpp"

#include <algorithm>

namespace annsph::parallel {
namespace {
constexpr int kMigrateTag = 704;
Range overlap(const Range& a, const Range& b) {
  const std::size_t f = std::max(a.first, b.first), l = std::min(a.last, b.last);
  return f < l ? Range{f, l} : Range{f, f};
}
}  // namespace

std::size_t migrate(const Comm& comm, const std::vector<Range>& from, const std::vector<Range>& to, std::size_t base,
                    std::span<AlignedDoubles* const> fields) {
  if (comm.serial()) return 0;
  const MpiTimer timer(comm);
  const int me = comm.rank(), nr = comm.size();
  std::vector<AlignedDoubles*> live;
  for (auto* f : fields)
    if (!f->empty()) live.push_back(f);
  const std::size_t nf = live.size();
  struct Move {
    int rank;
    Range ids;
    std::vector<double> buf;
  };
  std::vector<Move> out, in;
  for (int r = 0; r < nr; ++r) {
    if (r == me) continue;
    const Range s = overlap(from[me], to[r]), g = overlap(to[me], from[r]);
    if (s.size()) out.push_back({r, s, {}});
    if (g.size()) in.push_back({r, g, std::vector<double>(g.size() * nf)});
  }
  std::vector<MPI_Request> req;
  req.reserve(out.size() + in.size());
  for (auto& m : in) {
    req.emplace_back();
    MPI_Irecv(m.buf.data(), static_cast<int>(m.buf.size()), MPI_DOUBLE, m.rank, kMigrateTag, comm.handle(), &req.back());
  }
  for (auto& m : out) {
    m.buf.resize(m.ids.size() * nf);
    for (std::size_t f = 0; f < nf; ++f)
      std::copy(live[f]->begin() + (m.ids.first - base), live[f]->begin() + (m.ids.last - base),
                m.buf.begin() + f * m.ids.size());
    req.emplace_back();
    MPI_Isend(m.buf.data(), static_cast<int>(m.buf.size()), MPI_DOUBLE, m.rank, kMigrateTag, comm.handle(), &req.back());
    comm.count_send(8 * m.buf.size());
  }
  MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);
  std::size_t received = 0;
  for (const auto& m : in) {
    for (std::size_t f = 0; f < nf; ++f)
      std::copy(m.buf.begin() + f * m.ids.size(), m.buf.begin() + (f + 1) * m.ids.size(),
                live[f]->begin() + (m.ids.first - base));
    received += m.ids.size();
  }
  return received;
}

}  // namespace annsph::parallel
