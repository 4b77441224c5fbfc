// An exact sum of doubles: the same result, bit for bit, whatever the order
// and grouping of the terms (issue 17: "every reduction runs in a fixed
// order", so that N ranks or T threads give what one does).
//
// A floating-point sum depends on its order; a fixed order across ranks
// means gathering every term to one place. Instead the terms go into a
// fixed-point register wide enough for every double, 2^-1074 to 2^1024,
// which adds without rounding (Kulisch's long accumulator: U. Kulisch,
// "Computer Arithmetic and Validity", 2nd ed., de Gruyter 2013, ch. 7;
// the same idea as ReproBLAS's reproducible sums, Demmel & Nguyen, IEEE
// TC 64(7), 2015, without their binning). The register is exact, so any
// split into partial sums (threads, ranks) and any order of merging them
// gives the same register, and value() rounds it once, to nearest (ties to
// even): the correctly rounded sum, which a plain double loop only
// approaches.
//
// Layout: 68 digits of 32 bits, digit k worth 2^(32 k - 1074), each held
// in an int64 so that a term (53 bits shifted by < 32: three digits) adds
// without carrying; carries are propagated every 2^30 additions (each
// adds less than 2^32 to a digit, so no digit leaves +-2^62) and before
// reading. NaN and infinities are counted apart and given back as IEEE
// sums would (inf + -inf = NaN).
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace impact {

class ExactSum {
  __extension__ typedef unsigned __int128 U128;  // GCC and Clang: 128-bit integers

 public:
  void add(double x) {
    const auto bits = std::bit_cast<std::uint64_t>(x);
    const int biased = static_cast<int>((bits >> 52) & 0x7ff);
    std::uint64_t m = bits & ((std::uint64_t{1} << 52) - 1);
    if (biased == 0x7ff) {  // IEEE 754: all-ones exponent, inf or NaN
      (m != 0 ? nan_ : (bits >> 63 ? neg_inf_ : pos_inf_)) = true;
      return;
    }
    // x = +-m 2^(pos - 1074): normal numbers carry the hidden bit and
    // biased exponent E gives the lowest bit's weight 2^(E - 1075), so pos
    // = E - 1; subnormals (E = 0) have it at 2^-1074, pos = 0.
    int pos = 0;
    if (biased > 0) {
      m |= std::uint64_t{1} << 52;
      pos = biased - 1;
    }
    if (m == 0) return;
    const U128 v = static_cast<U128>(m) << (pos % 32);
    const int k = pos / 32;
    const auto d0 = static_cast<std::int64_t>(v & kMask);
    const auto d1 = static_cast<std::int64_t>((v >> 32) & kMask);
    const auto d2 = static_cast<std::int64_t>(v >> 64);
    // The sign without a branch (terms of either sign in any order would
    // mispredict): (d ^ s) - s is d for s = 0 and -d for s = -1.
    const auto sign = -static_cast<std::int64_t>(bits >> 63);
    digit_[k] += (d0 ^ sign) - sign;
    digit_[k + 1] += (d1 ^ sign) - sign;
    digit_[k + 2] += (d2 ^ sign) - sign;
    if (++adds_ == kCarryEvery) normalise();
  }

  void add(const ExactSum& o) {
    ExactSum b = o;
    b.normalise();
    normalise();
    for (int k = 0; k < kDigits; ++k) digit_[k] += b.digit_[k];
    nan_ = nan_ || b.nan_;
    pos_inf_ = pos_inf_ || b.pos_inf_;
    neg_inf_ = neg_inf_ || b.neg_inf_;
    normalise();  // each digit held at most two normalised digits
  }

  ExactSum& operator+=(double x) {
    add(x);
    return *this;
  }
  ExactSum& operator-=(double x) {
    add(-x);  // exact: a double's negative is a double
    return *this;
  }
  ExactSum& operator+=(const ExactSum& o) {
    add(o);
    return *this;
  }

  // The register as kWords integers, for a reduction elsewhere (MPI_SUM on
  // int64 adds registers: the digits come normalised, below 2^32, so 2^30
  // registers add without overflow; NaN and the infinities as counts).
  static constexpr int kWords = 68 + 3;
  void to_words(std::int64_t* out) const {
    ExactSum s = *this;
    s.normalise();
    for (int k = 0; k < kDigits; ++k) out[k] = s.digit_[k];
    out[kDigits] = nan_;
    out[kDigits + 1] = pos_inf_;
    out[kDigits + 2] = neg_inf_;
  }
  static ExactSum from_words(const std::int64_t* in) {
    ExactSum s;
    for (int k = 0; k < kDigits; ++k) s.digit_[k] = in[k];
    s.nan_ = in[kDigits] != 0;
    s.pos_inf_ = in[kDigits + 1] != 0;
    s.neg_inf_ = in[kDigits + 2] != 0;
    s.normalise();
    return s;
  }

  // The sum rounded to the nearest double (ties to even); +-inf beyond the
  // double range.
  double value() const {
    if (nan_ || (pos_inf_ && neg_inf_)) return std::numeric_limits<double>::quiet_NaN();
    if (pos_inf_) return std::numeric_limits<double>::infinity();
    if (neg_inf_) return -std::numeric_limits<double>::infinity();
    ExactSum s = *this;
    s.normalise();
    // Normalised: digits 0..kDigits-2 in [0, 2^32), the top one signed.
    const bool negative = s.digit_[kDigits - 1] < 0;
    if (negative) s.negate();
    int top = kDigits - 1;
    while (top >= 0 && s.digit_[top] == 0) --top;
    if (top < 0) return 0.0;
    // The top three digits (up to 96 bits) and whether anything lies below.
    U128 hi = 0;
    for (int k = top; k > top - 3; --k)
      hi = (hi << 32) | static_cast<std::uint64_t>(k >= 0 ? s.digit_[k] : 0);
    bool sticky = false;
    for (int k = top - 3; k >= 0 && !sticky; --k) sticky = s.digit_[k] != 0;
    int bits = 0;
    for (U128 t = hi; t != 0; t >>= 1) ++bits;
    // hi's lowest bit weighs 2^(32 (top - 2) - 1074).
    int scale = 32 * (top - 2) - 1074;
    // Keep 53 bits (fewer where the result is subnormal: its lowest bit
    // weighs 2^-1074), round the rest to nearest, ties to even.
    int keep = 53;
    if (scale + bits - keep < -1074) keep = bits - (-1074 - scale);
    std::uint64_t q = 0;
    if (bits > keep) {
      const int drop = bits - keep;
      const U128 rest = hi & ((static_cast<U128>(1) << drop) - 1);
      const U128 half = static_cast<U128>(1) << (drop - 1);
      q = static_cast<std::uint64_t>(hi >> drop);
      if (rest > half || (rest == half && (sticky || (q & 1)))) ++q;
      scale += drop;
    } else {
      q = static_cast<std::uint64_t>(hi);  // exact: hi is the whole value
    }
    const double r = std::ldexp(static_cast<double>(q), scale);  // exact (or +-inf)
    return negative ? -r : r;
  }

 private:
  static constexpr int kDigits = 68;  // 32 x 68 - 1074 = 1102 > 1024 + 32
  static_assert(kWords == kDigits + 3);
  static constexpr std::uint64_t kMask = 0xffffffffu;
  static constexpr int kCarryEvery = 1 << 30;

  // Carries so that digits 0..kDigits-2 lie in [0, 2^32); the value, in the
  // top digit's sign, is unchanged.
  void normalise() {
    std::int64_t carry = 0;
    for (int k = 0; k < kDigits - 1; ++k) {
      const std::int64_t d = digit_[k] + carry;
      carry = d >> 32;  // floor division by 2^32 (arithmetic shift)
      digit_[k] = d - carry * (std::int64_t{1} << 32);
    }
    digit_[kDigits - 1] += carry;
    adds_ = 0;
  }

  // The register's negative, for a normalised register: stays normalised.
  void negate() {
    std::int64_t borrow = 0;
    for (int k = 0; k < kDigits - 1; ++k) {
      std::int64_t d = -digit_[k] - borrow;
      borrow = d < 0 ? 1 : 0;
      if (d < 0) d += std::int64_t{1} << 32;
      digit_[k] = d;
    }
    digit_[kDigits - 1] = -digit_[kDigits - 1] - borrow;
  }

  std::array<std::int64_t, kDigits> digit_{};
  int adds_ = 0;
  bool nan_ = false, pos_inf_ = false, neg_inf_ = false;
};

}  // namespace impact
