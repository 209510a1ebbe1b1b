#pragma once
// The exact sum of doubles, whatever the order and the split of its terms: a fixed-point accumulator
// wide enough for every finite double (2^-1074 up to 2^1024 and carries beyond), rounded once, to the
// nearest double (ties to even), when the value is asked for. Partial accumulators (one per thread,
// one per rank) add limb by limb, so any split of the terms into any number of parts, merged in any
// order, gives the same total bit for bit (docs/model.md §6.8). Written here because no Debian 12
// package offers one (ReproBLAS, xsum and the like are not packaged).
//
// Limb k holds the multiples of 2^(32k - 1074), 32 significant bits in a signed 64-bit word. An add
// puts the low part of the shifted mantissa (below 2^32) into one limb and the rest (below 2^53) into
// the next, two read-modify-writes and no carry; a carry pass every 2^9 adds (~70 ns) keeps every limb
// far from 2^63 (about 1,000 adds would fit). A normalised accumulator (every limb but the top one in
// [0, 2^32), the top one signed) has 31 bits of headroom: up to 2^31 of them (ranks, threads) add
// limb-wise, e.g. by MPI_SUM over int64, without overflow.
//
// Special values come out as IEEE addition of the same terms would give them in any order: a NaN term,
// or +inf with -inf, gives NaN (the default quiet NaN, not an input's payload); else an infinite term
// gives that infinity. A finite total that rounds beyond the largest double gives +-inf; an ordered
// sum can overflow on the way where the exact one does not (1e308 + 1e308 - 1e308 is 1e308 here).
// No terms sum to +0, only -0 terms to -0, terms that cancel exactly to +0.
#include <array>
#include <bit>
#include <cstdint>

namespace annsph::parallel {

class ExactSum {
 public:
  static constexpr int kLimbs = 67;           // deposits reach limb 64; 65 and 66 take the carries
  static constexpr int kWords = kLimbs + 5;   // the limbs, then the term counts below

  void add(double x) {
    const auto u = std::bit_cast<std::uint64_t>(x);
    const int e = static_cast<int>(u >> 52) & 0x7ff;
    if (e == 0 || e == 0x7ff) [[unlikely]] {
      if (u == 0) {  // +0 inline: most terms of the anvil's sum are (add_special's count, without the call)
        ++w_[kTerms];
        return;
      }
      return add_special(u);
    }
    const std::int64_t neg = -static_cast<std::int64_t>(u >> 63);
    const auto m = static_cast<std::int64_t>((u & kFraction) | kHidden);
    deposit((m ^ neg) - neg, e - 1);
  }
  ExactSum& operator+=(double x) { return add(x), *this; }
  ExactSum& operator+=(const ExactSum& other);  // the terms of both

  double value() const;  // the exact total, rounded to nearest (ties to even)

  // kWords normalised words: the limb-wise sum of the words of several accumulators (at most 2^31)
  // is the words of their merge.
  void pack(std::int64_t* words) const;
  static ExactSum unpack(const std::int64_t* words);

 private:
  static constexpr std::uint64_t kFraction = (std::uint64_t{1} << 52) - 1, kHidden = std::uint64_t{1} << 52;
  static constexpr std::int64_t kMask = 0xffffffff;
  static constexpr std::int64_t kAddsPerCarry = std::int64_t{1} << 9;
  enum : int { kTerms = kLimbs, kNegativeZeros, kNaNs, kPlusInfs, kMinusInfs };

  // m (|m| < 2^53) times 2^(p - 1074), p >= 0
  void deposit(std::int64_t m, int p) {
    const int k = p >> 5, s = p & 31;
    w_[k] += static_cast<std::int64_t>((static_cast<std::uint64_t>(m) << s) & kMask);
    w_[k + 1] += m >> (32 - s);
    if (--budget_ == 0) [[unlikely]]
      carry();
  }
  void add_special(std::uint64_t u);  // zeros, subnormals, infinities, NaNs
  void carry();                       // normalise in place, and count the adds since the last pass

  std::array<std::int64_t, kWords> w_{};
  std::int64_t budget_ = kAddsPerCarry;  // adds left before a carry pass is due
};

}  // namespace annsph::parallel
