// The exact sum (parallel/exact_sum.hpp) against references that do not share its arithmetic: 128-bit
// integers for terms on a common grid, IEEE addition for two terms (correctly rounded by definition),
// the exact error of a TwoSum, and a Shewchuk expansion of many terms of any magnitude.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <thread>
#include <vector>

#include "parallel/exact_sum.hpp"

using annsph::parallel::ExactSum;

namespace {
__extension__ typedef __int128 Int128;

using Words = std::array<std::int64_t, ExactSum::kWords>;
Words words(const ExactSum& s) {
  Words w;
  s.pack(w.data());
  return w;
}
ExactSum exact(const std::vector<double>& x) {
  ExactSum s;
  for (double v : x) s.add(v);
  return s;
}
double sum_of(std::initializer_list<double> x) { return exact(std::vector<double>(x)).value(); }
std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// m 2^e, m of up to 53 random bits, e uniform in [e_lo, e_hi], random sign: a large dynamic range
double random_term(std::mt19937_64& g, int e_lo, int e_hi) {
  const auto m = static_cast<double>(g() >> 11);
  const int e = std::uniform_int_distribution<int>(e_lo, e_hi)(g);
  const double x = std::ldexp(m, e);
  return g() & 1 ? -x : x;
}

// Shewchuk's grow-expansion: nonoverlapping components whose exact sum is the exact sum of the terms
void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bv = s - a, av = s - bv;
  e = (a - av) + (b - bv);
}
std::vector<double> expansion(const std::vector<double>& x) {
  std::vector<double> h;
  for (double v : x) {
    std::vector<double> next;
    double q = v;
    for (double c : h) {
      double s, e;
      two_sum(q, c, s, e);
      if (e != 0) next.push_back(e);
      q = s;
    }
    if (q != 0) next.push_back(q);
    h = std::move(next);
  }
  return h;
}
}  // namespace

// Terms on the grid 2^-40 (exponents -40 to 20): their exact sum is an integer of the grid, summed in
// 128 bits; the conversion of a 128-bit integer to double rounds to nearest, ties to even.
TEST(ExactSum, EqualsTheRoundedSumOfIntegersOnAGrid) {
  std::mt19937_64 g(11);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> x(1 + g() % 2000);
    Int128 ref = 0;
    for (double& v : x) {
      v = random_term(g, -40, 20);
      ref += static_cast<Int128>(std::ldexp(v, 40));
    }
    if (trial % 3 == 0) {  // most of it cancels: the total is far below the terms
      const double big = std::ldexp(1.0, 70);
      x.push_back(big), x.push_back(-big);
    }
    const double want = std::ldexp(static_cast<double>(ref), -40);
    EXPECT_EQ(bits(exact(x).value()), bits(want)) << "trial " << trial;
  }
}

// Two terms: IEEE addition is the exact sum rounded to nearest, so the two must agree bit for bit, for
// any bit patterns (normal, subnormal, zero, infinite, NaN) and for nearly cancelling pairs.
TEST(ExactSum, TwoTermsEqualIeeeAddition) {
  std::mt19937_64 g(12);
  long bad = 0;
  for (int i = 0; i < 200000; ++i) {
    double a = std::bit_cast<double>(g()), b = std::bit_cast<double>(g());
    if (i % 4 == 1) b = -a * (1 + std::ldexp(static_cast<double>(g() % 1000), -52));  // cancellation
    if (i % 4 == 2) b = std::ldexp(a, -static_cast<int>(g() % 60));                    // overlapping
    if (i % 4 == 3) b = std::bit_cast<double>(g() & 0x801fffffffffffff);               // tiny, subnormal
    const double want = a + b, got = sum_of({a, b});
    bad += std::isnan(want) ? !std::isnan(got) : bits(got) != bits(want);
  }
  EXPECT_EQ(bad, 0);
}

// The rounding error of a + b is a double (TwoSum); the exact sum of a, b and -(a + b) is that error.
TEST(ExactSum, RecoversTheRoundingErrorOfAnAddition) {
  std::mt19937_64 g(13);
  long bad = 0;
  for (int i = 0; i < 100000; ++i) {
    const double a = random_term(g, -1074, 960), b = random_term(g, -1074, 960);
    double s, e;
    two_sum(a, b, s, e);
    bad += bits(sum_of({a, b, -s})) != bits(e == 0 ? 0.0 : e);
  }
  EXPECT_EQ(bad, 0);
}

TEST(ExactSum, TiesRoundToEven) {
  const double u = std::ldexp(1.0, -53);  // half an ulp of 1
  EXPECT_EQ(sum_of({1, u}), 1.0);
  EXPECT_EQ(sum_of({1, u, std::ldexp(1.0, -1000)}), 1 + 2 * u);  // just above the tie
  EXPECT_EQ(sum_of({1 + 2 * u, u}), 1 + 4 * u);                  // odd: up to even
  EXPECT_EQ(sum_of({-1, -u}), -1.0);
  const double max = std::numeric_limits<double>::max();
  EXPECT_EQ(sum_of({max, std::ldexp(1.0, 970)}), std::numeric_limits<double>::infinity());  // tie above max
  EXPECT_EQ(sum_of({max, std::ldexp(1.0, 969)}), max);
}

TEST(ExactSum, LargeCancellation) {
  EXPECT_EQ(sum_of({1e300, 1, -1e300}), 1.0);
  EXPECT_EQ(sum_of({1e300, -1e300, 1e-300}), 1e-300);
  const double max = std::numeric_limits<double>::max();
  EXPECT_EQ(sum_of({max, max, -max}), max);  // no overflow on the way
  EXPECT_EQ(sum_of({max, max, max, -max, -max}), max);
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(sum_of({max, tiny, -max}), tiny);
  EXPECT_EQ(sum_of({tiny, tiny, tiny}), 3 * tiny);
  EXPECT_EQ(sum_of({std::numeric_limits<double>::min(), -tiny}), std::numeric_limits<double>::min() - tiny);
  std::vector<double> x;
  for (int k = 0; k < 1000; ++k) x.push_back(std::ldexp(1.0, k - 500)), x.push_back(-std::ldexp(1.0, k - 500));
  x.push_back(0.1);
  EXPECT_EQ(exact(x).value(), 0.1);
}

TEST(ExactSum, ZerosAndSpecialValues) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(bits(ExactSum().value()), bits(0.0));  // no terms: +0
  EXPECT_EQ(bits(sum_of({-0.0})), bits(-0.0));
  EXPECT_EQ(bits(sum_of({-0.0, -0.0})), bits(-0.0));
  EXPECT_EQ(bits(sum_of({-0.0, 0.0})), bits(0.0));
  EXPECT_EQ(bits(sum_of({1.5, -1.5})), bits(0.0));  // exact cancellation: +0
  EXPECT_EQ(bits(sum_of({-0.0, -1.5})), bits(-1.5));
  EXPECT_EQ(sum_of({1, inf, 2}), inf);
  EXPECT_EQ(sum_of({-inf, 1e308, -inf}), -inf);
  EXPECT_TRUE(std::isnan(sum_of({inf, -inf})));
  EXPECT_TRUE(std::isnan(sum_of({1, nan, 2})));
  EXPECT_TRUE(std::isnan(sum_of({inf, -nan})));
  const double max = std::numeric_limits<double>::max();
  EXPECT_EQ(sum_of({max, max}), inf);  // a total beyond the range rounds to infinity
  EXPECT_EQ(sum_of({-max, -max, -max}), -inf);
  // and the counts survive a merge: -0 only if every part had only -0
  ExactSum a = exact({-0.0}), b = exact({-0.0}), c;
  a += b;
  EXPECT_EQ(bits(a.value()), bits(-0.0));
  a += c;  // an empty part adds no terms
  EXPECT_EQ(bits(a.value()), bits(-0.0));
  a += exact({0.0});
  EXPECT_EQ(bits(a.value()), bits(0.0));
  ExactSum d = exact({inf});
  d += exact({-inf});
  EXPECT_TRUE(std::isnan(d.value()));
}

// Any order gives the same accumulator, word for word, and that of the Shewchuk expansion of the terms.
TEST(ExactSum, AnyOrderGivesTheSameAccumulator) {
  std::mt19937_64 g(14);
  std::vector<double> x(3000);
  for (double& v : x) v = random_term(g, -1074, 960);
  const Words w = words(exact(x));
  const double v = exact(x).value();
  const Words e = words(exact(expansion(x)));  // fewer terms: the same limbs, other term counts
  EXPECT_TRUE(std::equal(e.begin(), e.begin() + ExactSum::kLimbs, w.begin()));
  EXPECT_EQ(bits(exact(expansion(x)).value()), bits(v));
  for (int k = 0; k < 20; ++k) {
    std::shuffle(x.begin(), x.end(), g);
    EXPECT_EQ(words(exact(x)), w);
    EXPECT_EQ(bits(exact(x).value()), bits(v));
  }
  std::sort(x.begin(), x.end());
  EXPECT_EQ(bits(exact(x).value()), bits(v));
}

// Parts merged in any order, by += or by adding the packed words (as an MPI_SUM does), give the
// accumulator of all terms; also when the parts were summed by threads.
TEST(ExactSum, MergedPartsEqualOneAccumulator) {
  std::mt19937_64 g(15);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> x(1 + g() % 5000);
    for (double& v : x) v = random_term(g, -1074, 960);
    const ExactSum all = exact(x);
    const int parts = 1 + static_cast<int>(g() % 17);
    std::vector<std::size_t> cut{0, x.size()};
    for (int k = 1; k < parts; ++k) cut.push_back(g() % (x.size() + 1));
    std::sort(cut.begin(), cut.end());
    std::vector<ExactSum> part(cut.size() - 1);
    std::vector<std::thread> threads;
    for (std::size_t k = 0; k + 1 < cut.size(); ++k)
      threads.emplace_back([&, k] {
        for (std::size_t i = cut[k]; i < cut[k + 1]; ++i) part[k].add(x[i]);
      });
    for (auto& t : threads) t.join();
    std::shuffle(part.begin(), part.end(), g);
    ExactSum merged;
    Words sum{};
    for (const ExactSum& p : part) {
      merged += p;
      const Words w = words(p);
      for (int k = 0; k < ExactSum::kWords; ++k) sum[k] += w[k];
    }
    EXPECT_EQ(words(merged), words(all));
    EXPECT_EQ(words(ExactSum::unpack(sum.data())), words(all));
    EXPECT_EQ(bits(merged.value()), bits(all.value()));
  }
}

// More adds than one carry pass covers, against the 128-bit reference; and the headroom of packed
// words: 2^31 accumulators with every limb at its largest normalised value add without overflow.
TEST(ExactSum, LongSumsAndManyPartsStayExact) {
  std::mt19937_64 g(16);
  ExactSum s;
  Int128 ref = 0;
  for (long i = 0; i < (3L << 20) + 7; ++i) {
    const double v = random_term(g, -20, 20);
    s.add(v), ref += static_cast<Int128>(std::ldexp(v, 20));
  }
  EXPECT_EQ(bits(s.value()), bits(std::ldexp(static_cast<double>(ref), -20)));

  Words w{};
  for (int k = 0; k <= 40; ++k) w[k] = 0xffffffff;  // 2^(32 * 41 - 1074) - 2^-1074 = 2^238 - 2^-1074
  EXPECT_EQ(ExactSum::unpack(w.data()).value(), std::ldexp(1.0, 238));
  for (int k = 0; k <= 40; ++k) w[k] *= std::int64_t{1} << 31;
  w[ExactSum::kLimbs] = std::int64_t{1} << 31;  // the term counts add too
  const ExactSum many = ExactSum::unpack(w.data());
  EXPECT_EQ(many.value(), std::ldexp(1.0, 269));
  ExactSum up = many;
  up.add(-std::ldexp(1.0, 269));
  EXPECT_EQ(up.value(), -std::ldexp(1.0, -1043));  // the exact remainder, 2^31 units of 2^-1074
}
