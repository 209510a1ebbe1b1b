#include "neighbour_list.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "simd/simd.hpp"

#include <omp.h>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace annsph::sph {

void NeighbourList::build_at(const Particles& p, const Vec3Field& x) {
  const std::size_t n = p.n;
  if (n + kBias >= std::size_t{1} << (32 - kMaxLanes))
    throw std::runtime_error("neighbour search: " + std::to_string(n) + " particles stored on one rank, more than a window word indexes");
  // the positions are kept for the displacement test; x may be x_at_build_ itself (a restart)
  if (&x != &x_at_build_)
    for (int d = 0; d < 3; ++d) x_at_build_[d].assign(x[d].begin(), x[d].end());
  const Vec3Field& xb = x_at_build_;
  const double rc = 2 * p.h + skin_, rc2 = rc * rc;
  // cells half the cutoff wide, searched two cells out: 42 % fewer candidates than cells of rc
  const double cs = 0.5 * rc;
  int nc[3];
  double lo[3], hi[3];
  // counting sort of the candidates (the owned block, then the halo: other ranks' particles; stale
  // values elsewhere) into cells, in a deterministic order; positions copied in cell order so that
  // the candidate loop reads memory contiguously. The sort's own arrays are gone before the copies.
  auto cell_of = [&](std::size_t i, int c[3]) {
    for (int d = 0; d < 3; ++d) c[d] = std::min(nc[d] - 1, static_cast<int>((xb[d][i] - lo[d]) / cs));
  };
  std::vector<std::uint32_t> cell_start, cell_items;
  {
    std::vector<std::uint32_t> active;
    active.reserve(p.last - p.first + p.halo.size());
    for (std::size_t i = p.first; i < p.last; ++i) active.push_back(static_cast<std::uint32_t>(i));
    active.insert(active.end(), p.halo.begin(), p.halo.end());
    for (int d = 0; d < 3; ++d) {
      lo[d] = 1e300, hi[d] = -1e300;
      for (const std::uint32_t i : active) lo[d] = std::min(lo[d], xb[d][i]), hi[d] = std::max(hi[d], xb[d][i]);
    }
    if (active.empty()) lo[0] = lo[1] = lo[2] = hi[0] = hi[1] = hi[2] = 0;
    double cells = 1;  // counted in double first: a position far off (or not finite) must not overflow an int
    for (int d = 0; d < 3; ++d) cells *= std::isfinite(hi[d] - lo[d]) ? (hi[d] - lo[d]) / cs + 1 : 1e300;
    if (!(cells <= 200'000'000)) {
      x_at_build_[0].clear();  // no list was built at these positions
      throw std::runtime_error("neighbour search: particles spread over an absurd volume");
    }
    for (int d = 0; d < 3; ++d) nc[d] = std::max(1, static_cast<int>((hi[d] - lo[d]) / cs) + 1);
    const std::size_t na = active.size();
    std::vector<std::uint32_t> cell_index(na);  // below 2e8 (above)
    cell_start.assign(static_cast<std::size_t>(nc[0]) * nc[1] * nc[2] + 1, 0);
    for (std::size_t a = 0; a < na; ++a) {
      int c[3];
      cell_of(active[a], c);
      cell_index[a] = static_cast<std::uint32_t>((c[2] * nc[1] + c[1]) * nc[0] + c[0]);
      ++cell_start[cell_index[a] + 1];
    }
    for (std::size_t c = 0; c + 1 < cell_start.size(); ++c) cell_start[c + 1] += cell_start[c];
    cell_items.resize(na);
    std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t a = 0; a < na; ++a) cell_items[fill[cell_index[a]]++] = active[a];
  }
  const std::size_t na = cell_items.size();
  std::vector<double> cell_x(na), cell_y(na), cell_z(na);
  for (std::size_t k = 0; k < na; ++k)
    cell_x[k] = xb[0][cell_items[k]], cell_y[k] = xb[1][cell_items[k]], cell_z[k] = xb[2][cell_items[k]];
  // Writes i's neighbours to buf (grown, never shrunk: no per-row resizing) and returns their count.
  // Branch-free: every candidate is written and the count advances only for a neighbour (a quarter of
  // the candidates pass, at random: a branch would mispredict).
  auto visit = [&](std::size_t i, std::vector<std::uint32_t>& buf) {
    int c[3];
    cell_of(i, c);
    const double xi = xb[0][i], yi = xb[1][i], zi = xb[2][i];
    const int x0 = std::max(0, c[0] - 2), x1 = std::min(nc[0] - 1, c[0] + 2);
    // a row of up to five cells along x is one contiguous range of cell_items
    std::uint32_t kb[25], ke[25];
    int rows = 0;
    std::size_t candidates = 0;
    for (int dz = -2; dz <= 2; ++dz)
      for (int dy = -2; dy <= 2; ++dy) {
        const int cy = c[1] + dy, cz = c[2] + dz;
        if (cy < 0 || cz < 0 || cy >= nc[1] || cz >= nc[2]) continue;
        const long row = (static_cast<long>(cz) * nc[1] + cy) * nc[0];
        kb[rows] = cell_start[row + x0], ke[rows] = cell_start[row + x1 + 1];
        candidates += ke[rows] - kb[rows];
        ++rows;
      }
    if (buf.size() < candidates) buf.resize(candidates);
    std::uint32_t* const o = buf.data();
    std::size_t count = 0;
#if defined(__AVX512F__) && defined(__AVX512VL__)
    const __m512d vx = _mm512_set1_pd(xi), vy = _mm512_set1_pd(yi), vz = _mm512_set1_pd(zi), vr = _mm512_set1_pd(rc2);
    const __m256i self = _mm256_set1_epi32(static_cast<int>(i));
#endif
    for (int r = 0; r < rows; ++r) {
      std::uint32_t k = kb[r];
#if defined(__AVX512F__) && defined(__AVX512VL__)
      // eight candidates at a time, the neighbours packed in order into a register and stored whole (the
      // store's tail stays within buf: count never passes the candidates seen)
      for (; k + 8 <= ke[r]; k += 8) {
        const __m512d dxv = _mm512_sub_pd(vx, _mm512_loadu_pd(&cell_x[k]));
        const __m512d dyv = _mm512_sub_pd(vy, _mm512_loadu_pd(&cell_y[k]));
        const __m512d dzv = _mm512_sub_pd(vz, _mm512_loadu_pd(&cell_z[k]));
        const __m512d r2 = _mm512_fmadd_pd(dzv, dzv, _mm512_fmadd_pd(dyv, dyv, _mm512_mul_pd(dxv, dxv)));
        const __m256i items = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(&cell_items[k]));
        const __mmask8 m = _mm512_cmp_pd_mask(r2, vr, _CMP_LT_OQ) & _mm256_cmpneq_epi32_mask(items, self);
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(o + count), _mm256_maskz_compress_epi32(m, items));
        count += static_cast<unsigned>(std::popcount(static_cast<unsigned>(m)));
      }
#endif
      for (; k < ke[r]; ++k) {
        const double dxv = xi - cell_x[k], dyv = yi - cell_y[k], dzv = zi - cell_z[k];
        o[count] = cell_items[k];
        count += (dxv * dxv + dyv * dyv + dzv * dzv < rc2) & (cell_items[k] != i);
      }
    }
    return count;
  };
  // A block's windows: each lane's search, then every partner j of lane l keyed by lane 0's partner j - l, the
  // lane's bit set in that key's mask. Lattice-ordered particles have their neighbours within a few thousand
  // indices, so the masks live in an array over the keys' range and a bitmap of the keys used gives them in
  // ascending order in linear time (a comparison sort's branches mispredict); a wider range (a disordered rod)
  // sorts (key, lane) pairs instead.
  const int W = simd::kLanes;
  static_assert(simd::kLanes <= kMaxLanes);
  auto block_windows = [&](std::size_t i0, int count, Scratch& s) {
    // each lane's neighbours j turned in place into their keys j - l + kBias (>= 1; below 2^24 by the check above)
    std::uint32_t lo = std::numeric_limits<std::uint32_t>::max(), hi = 0;
    std::size_t listed = 0;
    std::size_t len[kMaxLanes] = {};
    for (int l = 0; l < count; ++l) {
      len[l] = visit(i0 + l, s.list[l]);
      listed += len[l];
      for (std::size_t q = 0; q < len[l]; ++q) {
        const std::uint32_t key = s.list[l][q] + static_cast<std::uint32_t>(kBias - l);
        s.list[l][q] = key;
        lo = std::min(lo, key), hi = std::max(hi, key);
      }
    }
    if (listed == 0) return listed;
    const std::size_t span = std::size_t{hi - lo} + 1;
    if (span <= 1u << 16) {
      if (s.masks.size() < span) s.masks.resize(span, 0);
      s.bits.assign((span + 63) / 64, 0);
      for (int l = 0; l < count; ++l)
        for (std::size_t q = 0; q < len[l]; ++q) {
          const std::uint32_t k = s.list[l][q] - lo;
          s.masks[k] |= static_cast<std::uint8_t>(1u << l);
          s.bits[k >> 6] |= std::uint64_t{1} << (k & 63);
        }
      for (std::size_t w = 0; w < s.bits.size(); ++w)
        for (std::uint64_t bw = s.bits[w]; bw; bw &= bw - 1) {
          const std::size_t k = 64 * w + static_cast<unsigned>(std::countr_zero(bw));
          s.words.push_back((lo + static_cast<std::uint32_t>(k)) << kMaxLanes | s.masks[k]);
          s.masks[k] = 0;
        }
    } else {
      s.keyed.clear();
      for (int l = 0; l < count; ++l)
        for (std::size_t q = 0; q < len[l]; ++q) s.keyed.push_back(std::uint64_t{s.list[l][q]} << 3 | static_cast<unsigned>(l));
      std::sort(s.keyed.begin(), s.keyed.end());
      for (std::size_t q = 0; q < s.keyed.size();) {
        const std::uint64_t key = s.keyed[q] >> 3;
        unsigned mask = 0;
        for (; q < s.keyed.size() && s.keyed[q] >> 3 == key; ++q) mask |= 1u << (s.keyed[q] & 7);
        s.words.push_back(static_cast<std::uint32_t>(key << kMaxLanes | mask));
      }
    }
    return listed;
  };
  // The windows of kStore blocks are gathered in the thread's buffer and copied into their allocation, which keeps
  // its capacity from the last build.
  first_ = p.first, last_ = p.last, lanes_ = W;
  const std::size_t owned = last_ - first_, nblocks = (owned + W - 1) / W, nstore = (nblocks + kStore - 1) >> kStoreShift;
  end_.resize(nblocks);
  store_.resize(nstore);
  if (scratch_.size() < static_cast<std::size_t>(omp_get_max_threads())) scratch_.resize(omp_get_max_threads());
  std::size_t pairs = 0, windows = 0;
#pragma omp parallel reduction(+ : pairs, windows)
  {
    Scratch& s = scratch_[omp_get_thread_num()];
#pragma omp for schedule(dynamic, 1)
    for (std::size_t a = 0; a < nstore; ++a) {
      s.words.clear();
      const std::size_t b1 = std::min(nblocks, (a + 1) << kStoreShift);
      for (std::size_t b = a << kStoreShift; b < b1; ++b) {
        const std::size_t i0 = first_ + b * W;
        pairs += block_windows(i0, static_cast<int>(std::min<std::size_t>(W, last_ - i0)), s);
        end_[b] = static_cast<std::uint32_t>(s.words.size());
      }
      store_[a].assign(s.words.begin(), s.words.end());
      windows += s.words.size();
    }
  }
  pairs_ = pairs, windows_ = windows;
  ++builds_;
}

std::size_t NeighbourList::list_bytes() const {
  std::size_t b = 4 * end_.capacity() + sizeof(std::vector<std::uint32_t>) * store_.capacity();
  for (const auto& v : store_) b += 4 * v.capacity();
  return b;
}

namespace {
constexpr double kFixedPoint = 1099511627776.0;  // 2^40 per metre

// std::llround (halves away from zero) without the call: below 2^52, x - trunc(x) is exact. Larger, infinite or
// NaN values (a particle far off, which the state check reports) take llround itself.
inline std::int64_t round_to_integer(double x) {
  if (!(std::fabs(x) < 0x1p52)) [[unlikely]]
    return std::llround(x);
  const double t = std::trunc(x), d = x - t;
  return static_cast<std::int64_t>(t) + (d >= 0.5) - (d <= -0.5);
}
}

void NeighbourList::displacement_sum(const Particles& p, std::int64_t sum[3]) const {
  for (int d = 0; d < 3; ++d) {
    std::int64_t s = 0;  // integers: the sum is exact, so it does not depend on how it is split
#pragma omp parallel for reduction(+ : s) schedule(static)
    for (std::size_t i = p.first; i < p.last; ++i) s += round_to_integer((p.x[d][i] - x_at_build_[d][i]) * kFixedPoint);
    sum[d] = s;
  }
}

void NeighbourList::mean_displacement(const std::int64_t sum[3], std::size_t n, double c[3]) {
  for (int d = 0; d < 3; ++d) c[d] = static_cast<double>(sum[d]) / kFixedPoint / static_cast<double>(n);
}

bool NeighbourList::moved(const Particles& p, const double c[3]) const {
  const double lim2 = 0.25 * skin_ * skin_;
  bool moved = false;
#pragma omp parallel for reduction(|| : moved) schedule(static)
  for (std::size_t i = p.first; i < p.last; ++i) {
    const double dx = p.x[0][i] - x_at_build_[0][i] - c[0], dy = p.x[1][i] - x_at_build_[1][i] - c[1],
                 dz = p.x[2][i] - x_at_build_[2][i] - c[2];
    if (dx * dx + dy * dy + dz * dz > lim2) moved = true;
  }
  return moved;
}

std::vector<std::uint32_t> NeighbourList::neighbours(std::size_t i) const {
  std::vector<std::uint32_t> out;
  if (i < first_ || i >= last_) return out;
  const std::size_t b = (i - first_) / static_cast<std::size_t>(lanes_);
  const int l = static_cast<int>(i - block_first(b));
  const Windows ws = windows_of_block(b);
  for (const std::uint32_t* w = ws.begin; w != ws.end; ++w)
    if ((window_mask(*w) >> l) & 1) out.push_back(static_cast<std::uint32_t>(window_first(*w) + l));
  return out;
}

bool NeighbourList::update(const Particles& p) {
  const bool m = moved_beyond_skin(p, [](std::int64_t*) {}, [](bool b) { return b; });
  if (m) build(p);
  return m;
}

}  // namespace annsph::sph
