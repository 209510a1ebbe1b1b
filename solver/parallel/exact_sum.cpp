#include "exact_sum.hpp"

#include <algorithm>
#include <limits>

namespace annsph::parallel {

namespace {
__extension__ typedef unsigned __int128 UWide;
}  // namespace

void ExactSum::carry() {
  w_[kTerms] += kAddsPerCarry - budget_;
  budget_ = kAddsPerCarry;
  for (int k = 0; k + 1 < kLimbs; ++k) {
    const std::int64_t c = w_[k] >> 32;  // floor division by 2^32, also of negative limbs
    w_[k] &= kMask;
    w_[k + 1] += c;
  }
}

void ExactSum::add_special(std::uint64_t u) {
  const std::uint64_t f = u & kFraction;
  const bool negative = (u >> 63) != 0;
  if ((u >> 52 & 0x7ff) == 0) {
    if (f == 0) {
      ++w_[kTerms], w_[kNegativeZeros] += negative;
      return;
    }
    const auto m = static_cast<std::int64_t>(f);  // subnormal: f 2^-1074
    return deposit(negative ? -m : m, 0);
  }
  ++w_[kTerms];
  ++w_[f != 0 ? kNaNs : negative ? kMinusInfs : kPlusInfs];
}

void ExactSum::pack(std::int64_t* words) const {
  ExactSum a = *this;
  a.carry();
  std::copy(a.w_.begin(), a.w_.end(), words);
}

ExactSum ExactSum::unpack(const std::int64_t* words) {
  ExactSum a;
  std::copy(words, words + kWords, a.w_.begin());
  a.carry();  // a sum of packed words has limbs up to 2^63: normalise before the next add
  return a;
}

ExactSum& ExactSum::operator+=(const ExactSum& other) {
  std::array<std::int64_t, kWords> b;
  other.pack(b.data());
  carry();
  for (int k = 0; k < kWords; ++k) w_[k] += b[k];
  carry();
  return *this;
}

double ExactSum::value() const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  ExactSum a = *this;
  a.carry();
  auto& w = a.w_;
  if (w[kNaNs] > 0 || (w[kPlusInfs] > 0 && w[kMinusInfs] > 0)) return std::numeric_limits<double>::quiet_NaN();
  if (w[kPlusInfs] > 0) return inf;
  if (w[kMinusInfs] > 0) return -inf;
  const bool negative = w[kLimbs - 1] < 0;  // the lower limbs are in [0, 2^32)
  if (negative) {
    for (int k = 0; k < kLimbs; ++k) w[k] = -w[k];
    a.carry();
  }
  int t = kLimbs - 1;
  while (t >= 0 && w[t] == 0) --t;
  if (t < 0) return w[kTerms] > 0 && w[kNegativeZeros] == w[kTerms] ? -0.0 : 0.0;
  if (t == kLimbs - 1) return negative ? -inf : inf;  // 2^1038 or more

  // The magnitude is an integer M in units of 2^-1074. Its top three limbs (at least 65 significant
  // bits when there are three) give the 53 bits, the rounding bit and part of the sticky bit.
  const int lo = std::max(t - 2, 0);
  UWide top = 0;
  for (int k = t; k >= lo; --k) top = top << 32 | static_cast<std::uint64_t>(w[k]);
  bool sticky = false;
  for (int k = 0; k < lo; ++k) sticky |= w[k] != 0;
  const auto hi64 = static_cast<std::uint64_t>(top >> 64), lo64 = static_cast<std::uint64_t>(top);
  const int length = hi64 ? 128 - std::countl_zero(hi64) : 64 - std::countl_zero(lo64);
  std::uint64_t bits;
  if (length <= 53) {
    bits = lo64;  // M < 2^53 is exact and its own bit pattern (subnormal below 2^52, else exponent 1)
  } else {
    // M = q 2^r + rest, q in [2^52, 2^53): the double q 2^(r' - 1074) has the bit pattern
    // (r' << 52) + q, r' = 32 lo + r, and a q rounded up to 2^53 carries into the exponent by itself.
    const int r = length - 53;
    std::uint64_t q = static_cast<std::uint64_t>(top >> r);
    const bool half = ((top >> (r - 1)) & 1) != 0;
    sticky |= (top & ((static_cast<UWide>(1) << (r - 1)) - 1)) != 0;
    q += half && (sticky || (q & 1));
    bits = (static_cast<std::uint64_t>(32 * lo + r) << 52) + q;
    bits = std::min(bits, std::bit_cast<std::uint64_t>(inf));
  }
  return std::bit_cast<double>(bits | (negative ? std::uint64_t{1} << 63 : 0));
}

}  // namespace annsph::parallel
