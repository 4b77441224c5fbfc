// FoldedSum (model/folded_sum.hpp): the same bits for any order and any
// split into partial sums given one bound, within its error bound of the
// exact sum (ExactSum), and it says when a term exceeded the bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "model/exact_sum.hpp"
#include "model/folded_sum.hpp"

namespace impact {
namespace {

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

double max_abs(const std::vector<double>& xs) {
  double m = 0;
  for (double x : xs) m = std::max(m, std::abs(x));
  return m;
}

double folded(const std::vector<double>& xs, const FoldBound& b) {
  FoldedSum s;
  for (double x : xs) s.add(x, b);
  return s.value();
}

// Terms like a body's energy increments: of both signs, over 40 binary
// orders below the largest, where a double loop's result depends on the
// order.
std::vector<double> energy_like(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> mant(1.0, 2.0), expo(-40, 0);
  std::vector<double> xs;
  for (int i = 0; i < n; ++i) {
    const double x = 3.7e-3 * std::ldexp(mant(rng), static_cast<int>(expo(rng)));
    xs.push_back(rng() % 3 ? x : -x);
  }
  return xs;
}

TEST(FoldedSum, SameBitsForAnyOrderAndAnySplit) {
  const std::vector<double> xs = energy_like(100000, 5);
  const FoldBound b(FoldBound::exponent_for(max_abs(xs), 4), static_cast<long>(xs.size()));
  const double reference = folded(xs, b);
  std::mt19937_64 rng(9);
  bool loop_differs = false;
  double loop_reference = 0;
  for (double x : xs) loop_reference += x;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> ys = xs;
    std::shuffle(ys.begin(), ys.end(), rng);
    // Partial sums over random chunks (threads, ranks), merged backwards.
    std::vector<FoldedSum> parts;
    for (std::size_t i = 0; i < ys.size();) {
      const std::size_t n = std::min(ys.size() - i, 1 + rng() % 5000);
      FoldedSum p;
      for (std::size_t j = i; j < i + n; ++j) p.add(ys[j], b);
      parts.push_back(p);
      i += n;
    }
    FoldedSum all;
    for (auto it = parts.rbegin(); it != parts.rend(); ++it) all.add(*it);
    ASSERT_EQ(bits(all.value()), bits(reference)) << "trial " << trial;
    ASSERT_TRUE(all.within(b));
    double loop = 0;
    for (double y : ys) loop += y;
    loop_differs = loop_differs || bits(loop) != bits(loop_reference);
  }
  EXPECT_TRUE(loop_differs);  // the test would pass for a plain loop otherwise
}

// The error bound of folded_sum.hpp: n u_2 / 2 = 2^(e + 3L - 104) of the
// dropped remainders, plus the final rounding (half an ulp of the sum).
TEST(FoldedSum, WithinItsErrorBoundOfTheExactSum) {
  for (int n : {1, 10, 1000, 200000}) {
    const std::vector<double> xs = energy_like(n, static_cast<unsigned>(n));
    const int e = FoldBound::exponent_for(max_abs(xs), 4);
    const FoldBound b(e, n);
    ExactSum exact;
    for (double x : xs) exact.add(x);
    const double want = exact.value();
    int L = 0;
    while ((1L << L) < n + 1) ++L;
    const double bound = std::ldexp(1.0, e + 3 * L - 104) +
                         0.5 * (std::nextafter(std::abs(want), 1e300) - std::abs(want));
    EXPECT_LE(std::abs(folded(xs, b) - want), bound) << n << " terms";
  }
  // A sum that cancels to far below its terms: the folds keep it where a
  // double loop, adding 1e-3 to 1e16 first, loses it.
  const FoldBound b(FoldBound::exponent_for(1e16, 4), 3);
  EXPECT_NEAR(folded({1e16, 1e-3, -1e16}, b), 1e-3, std::ldexp(1.0, 58 + 6 - 104));
}

TEST(FoldedSum, SaysWhenATermExceedsItsBound) {
  const FoldBound b(10, 100);  // 2^10 = 1024
  FoldedSum s;
  s.add(1000.0, b);
  s.add(-1024.0, b);
  EXPECT_TRUE(s.within(b));
  s.add(1025.0, b);
  EXPECT_FALSE(s.within(b));
  EXPECT_TRUE(s.finite());
  EXPECT_EQ(s.max_abs(), 1025.0);
  // The bound for it: 2^11 >= 1025, and the margin on top.
  EXPECT_EQ(FoldBound::exponent_for(1025.0, 0), 11);
  EXPECT_EQ(FoldBound::exponent_for(1024.0, 0), 11);  // frexp: 1024 = 0.5 2^11
  EXPECT_EQ(FoldBound::exponent_for(1025.0, 4), 15);
  EXPECT_EQ(FoldBound::exponent_for(0.0, 4), FoldBound::kMinExponent);
  EXPECT_EQ(FoldBound::exponent_for(1e300, 4), FoldBound::kMaxExponent);
  EXPECT_EQ(FoldBound::exponent_for(std::numeric_limits<double>::infinity(), 4),
            FoldBound::kMaxExponent);
  EXPECT_TRUE(FoldedSum{}.within(FoldBound{}));
}

TEST(FoldedSum, NonFiniteTermsGiveNaN) {
  const FoldBound b(0, 10);
  for (double bad : {std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity(), -std::ldexp(1.0, 950)}) {
    FoldedSum s, t;
    s.add(0.5, b);
    s.add(bad, b);
    s.add(0.25, b);
    EXPECT_FALSE(s.finite()) << bad;
    EXPECT_TRUE(std::isnan(s.value())) << bad;
    t.add(0.5, b);
    t.add(s);  // and through a merge
    EXPECT_TRUE(std::isnan(t.value())) << bad;
  }
}

// The extremes of the bounds: the smallest keeps the second fold's spacing
// a normal double, the largest keeps sigma finite.
TEST(FoldedSum, ExtremeBounds) {
  const double tiny = std::ldexp(1.0, -905), huge = std::ldexp(1.0, 890);
  const FoldBound lo(FoldBound::exponent_for(tiny, 4), 1000), hi(FoldBound::kMaxExponent, 1000);
  EXPECT_EQ(lo.exponent(), FoldBound::kMinExponent);
  EXPECT_TRUE(std::isfinite(hi.sigma1()));
  EXPECT_EQ(folded({tiny, tiny, -tiny}, lo), tiny);
  EXPECT_EQ(folded({huge, -huge, huge}, hi), huge);
}

}  // namespace
}  // namespace impact
