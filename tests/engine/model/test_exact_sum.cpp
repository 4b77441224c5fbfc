// ExactSum (model/exact_sum.hpp): exact, so the same bits for any order and
// any split into partial sums, and rounded once to nearest.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "model/exact_sum.hpp"

namespace impact {
namespace {

double exact(const std::vector<double>& xs) {
  ExactSum s;
  for (double x : xs) s.add(x);
  return s.value();
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// Terms over the whole exponent range with both signs, the kind of set on
// which a double loop's result depends most on the order.
std::vector<double> wild_terms(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> mant(1.0, 2.0), expo(-1000, 1000);
  std::vector<double> xs;
  for (int i = 0; i < n; ++i) {
    const double x = std::ldexp(mant(rng), static_cast<int>(expo(rng)));
    xs.push_back(rng() & 1 ? x : -x);
  }
  return xs;
}

TEST(ExactSum, CancellationThatADoubleLoopLoses) {
  // 1e16 + 1 rounds to 1e16 in double, so the loop gives 0.
  EXPECT_EQ(exact({1e16, 1.0, -1e16}), 1.0);
  EXPECT_EQ(exact({1e300, 1e-300, -1e300}), 1e-300);
  EXPECT_EQ(exact({}), 0.0);
  EXPECT_EQ(exact({0.0, -0.0}), 0.0);
}

// Two terms: IEEE 754 addition is itself the correctly rounded sum, so
// value() must give a + b to the bit, ties to even included. Random pairs
// of every relative scale, and the ties made on purpose.
TEST(ExactSum, TwoTermsRoundAsIeeeAddition) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mant(1.0, 2.0);
  std::uniform_int_distribution<int> expo(-1070, 1020), gap(0, 60);
  for (int i = 0; i < 200000; ++i) {
    const int e = expo(rng);
    const double a = std::ldexp(mant(rng), e) * (rng() & 1 ? 1 : -1);
    const double b = std::ldexp(mant(rng), std::max(-1074, e - gap(rng))) * (rng() & 1 ? 1 : -1);
    ASSERT_EQ(bits(exact({a, b})), bits(a + b)) << a << " + " << b;
  }
  const double u = std::ldexp(1.0, -53);                           // half an ulp of 1
  EXPECT_EQ(exact({1.0, u}), 1.0);                                 // tie: to even
  EXPECT_EQ(exact({1.0 + 2 * u, u}), 1.0 + 4 * u);                 // tie: to even (up)
  EXPECT_EQ(exact({1.0, u, std::ldexp(1.0, -200)}), 1.0 + 2 * u);  // above the tie
  EXPECT_EQ(exact({1.0, u, -std::ldexp(1.0, -200)}), 1.0);         // below it
}

TEST(ExactSum, SameBitsForAnyOrderAndAnySplit) {
  const std::vector<double> xs = wild_terms(20000, 11);
  const double reference = exact(xs);
  std::mt19937_64 rng(3);
  bool loop_differs = false;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> ys = xs;
    std::shuffle(ys.begin(), ys.end(), rng);
    // Partial sums over random chunks (threads, ranks), merged backwards.
    std::vector<ExactSum> parts;
    std::size_t i = 0;
    while (i < ys.size()) {
      const std::size_t n = 1 + rng() % 3000;
      ExactSum p;
      for (std::size_t k = i; k < std::min(ys.size(), i + n); ++k) p.add(ys[k]);
      parts.push_back(p);
      i += n;
    }
    ExactSum merged;
    for (auto it = parts.rbegin(); it != parts.rend(); ++it) merged += *it;
    ASSERT_EQ(bits(merged.value()), bits(reference)) << "trial " << trial;
    ASSERT_EQ(bits(exact(ys)), bits(reference)) << "trial " << trial;
    double loop = 0;
    for (double y : ys) loop += y;
    loop_differs = loop_differs || bits(loop) != bits(reference);
  }
  // The set is one on which the order matters to a double loop: otherwise
  // the test would show nothing.
  EXPECT_TRUE(loop_differs);
}

// A set whose exact sum is known: pairs x, -x cancel exactly, leaving the
// residual r, whatever the order.
TEST(ExactSum, PairsThatCancelLeaveTheResidual) {
  std::vector<double> xs = wild_terms(5000, 5);
  const std::size_t n = xs.size();
  for (std::size_t i = 0; i < n; ++i) xs.push_back(-xs[i]);
  const double r = 0.1234567890123;
  xs.push_back(r);
  std::shuffle(xs.begin(), xs.end(), std::mt19937_64(1));
  EXPECT_EQ(bits(exact(xs)), bits(r));
}

TEST(ExactSum, SubnormalsOverflowAndNonFinite) {
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(exact({tiny, tiny, tiny}), 3 * tiny);
  EXPECT_EQ(exact({tiny, -tiny}), 0.0);
  EXPECT_EQ(exact({std::numeric_limits<double>::min(), -tiny}),
            std::numeric_limits<double>::min() - tiny);
  const double big = std::numeric_limits<double>::max();
  EXPECT_EQ(exact({big, big}), std::numeric_limits<double>::infinity());
  EXPECT_EQ(exact({-big, -big}), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(exact({big, big, -big}), big);  // exact inside, in range at the end
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(exact({1.0, inf}), inf);
  EXPECT_TRUE(std::isnan(exact({inf, -inf})));
  EXPECT_TRUE(std::isnan(exact({1.0, std::nan("")})));
}

// Against a plain loop on benign terms (one sign, similar sizes) the two
// agree within the loop's error bound, n eps sum |x| (Higham, "Accuracy and
// Stability of Numerical Algorithms", 2nd ed., eq. 4.4).
TEST(ExactSum, AgreesWithALoopOnBenignTerms) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  std::vector<double> xs(100000);
  double loop = 0, abs_sum = 0;
  for (double& x : xs) {
    x = u(rng);
    loop += x;
    abs_sum += std::abs(x);
  }
  EXPECT_NEAR(exact(xs), loop, xs.size() * std::numeric_limits<double>::epsilon() * abs_sum);
  EXPECT_NE(exact(xs), 0.0);
}

// to_words / from_words: registers added as integers, word by word (what
// MPI_SUM on int64 does with them), are the merged register.
TEST(ExactSum, WordsAddAsRegisters) {
  const std::vector<double> xs = wild_terms(30000, 21);
  const double reference = exact(xs);
  std::vector<std::int64_t> total(ExactSum::kWords, 0), words(ExactSum::kWords);
  for (std::size_t part = 0; part < 7; ++part) {
    ExactSum p;
    for (std::size_t i = part; i < xs.size(); i += 7) p.add(xs[i]);
    p.to_words(words.data());
    for (int k = 0; k < ExactSum::kWords; ++k) total[k] += words[k];
  }
  EXPECT_EQ(bits(ExactSum::from_words(total.data()).value()), bits(reference));
  ExactSum nan;
  nan.add(std::numeric_limits<double>::quiet_NaN());
  nan.to_words(words.data());
  for (int k = 0; k < ExactSum::kWords; ++k) total[k] += words[k];
  EXPECT_TRUE(std::isnan(ExactSum::from_words(total.data()).value()));
}

}  // namespace
}  // namespace impact
