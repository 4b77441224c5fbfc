// A reproducible sum of doubles: the same bits for any order of the terms
// and any split into partial sums (threads, MPI ranks), at about the cost
// of a plain double loop, given a bound on the terms that every part
// agrees on (issue 17: every reduction must give what one process gives).
//
// Pre-rounding ("folding"), as in Demmel & Nguyen, "Fast reproducible
// floating-point summation", ARITH 21 (2013), and "Parallel reproducible
// summation", IEEE TC 64(7) (2015), Alg. 2 and 4: with |x| <= B = 2^e for
// each of at most n terms, L = ceil(log2(n + 1)) and s = e + L + 1, the
// constant sigma = 1.5 2^s puts sigma + x in [2^s, 2^(s+1)), where doubles
// are spaced u = 2^(s-52). So q = fl(sigma + x) - sigma is x rounded to a
// multiple of u, exactly, and r = x - q is exact (|r| <= u / 2). Every q
// is a multiple of u and n of them add up to less than 2^(s-1) + n u / 2
// < 2^53 u, so every partial sum of q's, in any order and grouping, is a
// double without rounding: the sum of the q's is exact, hence the same
// bits everywhere. The remainders r are folded the same way (B_2 = u / 2),
// and what the second fold leaves (|r_2| <= u_2 / 2 = 2^(e + 2L - 104)
// each) is dropped, the same bits being dropped wherever the term is
// added. value() is the first fold's sum plus the second's, one rounding.
// The error is at most n u_2 / 2 = 2^(e + 3L - 104) plus half an ulp of
// the result: for a million terms (L = 20), 2^-44 of the bound B, where a
// double loop's is up to n 2^-53 = 2^-33 of the sum of |x|.
//
// Each term adds 8 flops and a compare, no branch and no table (ExactSum,
// model/exact_sum.hpp, is exact without a bound, at several times the
// cost). The bound is the caller's to agree on and to check: max_abs()
// says whether it held (else the sum is to be redone with a bound from
// FoldBound::exponent_for()).
// Needs IEEE doubles rounding to nearest, without FMA contraction
// (-ffp-contract=off, CMakeLists.txt) nor -ffast-math.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace impact {

// The bound 2^e (with n terms at most) and the folds' constants.
class FoldBound {
 public:
  // Bounds beyond 2^kMaxExponent are refused (FoldedSum::finite()), so that
  // sigma stays a double; below 2^kMinExponent they are raised to it, so
  // that the second fold's spacing stays a normal double (2^-1003 at least).
  static constexpr int kMinExponent = -900, kMaxExponent = 900;

  FoldBound() : FoldBound(kMinExponent, 1) {}
  FoldBound(int e, long n) : e_(std::clamp(e, kMinExponent, kMaxExponent)) {
    int L = 0;  // ceil(log2(n + 1))
    while ((1L << L) < n + 1) ++L;
    const int s = e_ + L + 1;
    const int s2 = (s - 53) + L + 1;  // the second fold: B_2 = u / 2 = 2^(s-53)
    sigma1_ = 1.5 * std::ldexp(1.0, s);
    sigma2_ = 1.5 * std::ldexp(1.0, s2);
  }

  int exponent() const { return e_; }
  double bound() const { return std::ldexp(1.0, e_); }
  double sigma1() const { return sigma1_; }
  double sigma2() const { return sigma2_; }

  // The exponent of a bound for terms up to `max_abs`, with `margin`
  // binary orders to spare (so that terms growing from one sum to the
  // next rarely exceed it).
  static int exponent_for(double max_abs, int margin) {
    if (!(max_abs > 0)) return kMinExponent;
    if (!(max_abs <= std::numeric_limits<double>::max())) return kMaxExponent;  // inf
    int ex = 0;
    (void)std::frexp(max_abs, &ex);  // max_abs <= 2^ex
    return std::clamp(ex + margin, kMinExponent, kMaxExponent);
  }

 private:
  int e_;
  double sigma1_, sigma2_;
};

class FoldedSum {
 public:
  void add(double x, const FoldBound& b) {
    const double a = std::abs(x);
    // NaN compares false: counted as beyond any bound.
    max_abs_ = a > max_abs_ || a != a ? a : max_abs_;
    const double q1 = (b.sigma1() + x) - b.sigma1();
    const double r1 = x - q1;
    const double q2 = (b.sigma2() + r1) - b.sigma2();
    s1_ += q1;
    s2_ += q2;
  }
  // A partial sum of the same bound: exact, so any grouping gives the same.
  void add(const FoldedSum& o) {
    s1_ += o.s1_;
    s2_ += o.s2_;
    max_abs_ = o.max_abs_ > max_abs_ || o.max_abs_ != o.max_abs_ ? o.max_abs_ : max_abs_;
  }

  // Whether every term kept within the bound (else the sum is not exact in
  // its folds and is to be redone with a larger one).
  bool within(const FoldBound& b) const { return max_abs_ <= b.bound(); }
  // Whether the terms are finite and within the largest bound; the sum of
  // terms that are not is NaN.
  bool finite() const { return max_abs_ <= std::ldexp(1.0, FoldBound::kMaxExponent); }
  double max_abs() const { return max_abs_; }
  double value() const { return finite() ? s1_ + s2_ : std::numeric_limits<double>::quiet_NaN(); }

  // The parts, for a reduction elsewhere (MPI): the two folds add, the
  // largest term is a maximum.
  double fold1() const { return s1_; }
  double fold2() const { return s2_; }
  static FoldedSum from_parts(double s1, double s2, double max_abs) {
    FoldedSum f;
    f.s1_ = s1;
    f.s2_ = s2;
    f.max_abs_ = max_abs;
    return f;
  }

 private:
  double s1_ = 0, s2_ = 0, max_abs_ = 0;
};

}  // namespace impact
