/* -*- c++ -*- ----------------------------------------------------------
   POLYHEDRON package for LAMMPS: soft frictionless rigid convex polyhedra.
   Plain C++17, no LAMMPS types.

   ExactSum: a sum of doubles that does not depend on the order of its
   terms. Every finite double is an integer multiple of 2^-1074, so each
   term is added as that integer into 32-bit digits held in 64-bit words
   (a long accumulator, as in Kulisch's exact dot product); integer
   addition is exact and associative, so any order of adding, and any
   grouping of partial accumulators (one per MPI rank, merged word by word),
   gives the same digits. value() rounds the exact sum to a double the same
   way every time (within an ulp of it). Used where a result must not depend
   on how the particles are spread over ranks.
------------------------------------------------------------------------- */

#ifndef POLYHEDRON_EXACT_SUM_H
#define POLYHEDRON_EXACT_SUM_H

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace PolyGeom {

class ExactSum {
 public:
  // digits of 32 bits from 2^-1074 up to past 2^1024, then the counts of NaN, +inf and -inf terms
  static constexpr int DIGITS = 68;
  static constexpr int WORDS = DIGITS + 3;

  void add(double x)
  {
    if (!std::isfinite(x)) {
      ++words_[DIGITS + (std::isnan(x) ? 0 : x > 0.0 ? 1 : 2)];
      return;
    }
    if (x == 0.0) return;
    int exponent;
    const double fraction = std::frexp(std::fabs(x), &exponent);    // |x| = fraction 2^exponent
    // |x| = mantissa 2^(exponent - 53) = mantissa 2^(bit - 1074), exactly
    auto mantissa = (std::uint64_t) std::ldexp(fraction, 53);
    int bit = exponent - 53 + 1074;
    if (bit < 0) {    // subnormal: mantissa >> -bit, whose bits shifted out are zero
      mantissa >>= -bit;
      bit = 0;
    }
    const int digit = bit / 32;
    const unsigned __int128 shifted = (unsigned __int128) mantissa << (bit % 32);
    const std::int64_t sign = x < 0.0 ? -1 : 1;
    for (int k = 0; k < 3; ++k) words_[digit + k] += sign * (std::int64_t) ((shifted >> (32 * k)) & 0xffffffffu);
    // each word takes 2^31 terms below 2^32 before it could overflow
    if (++terms_ == (1u << 30)) carry();
  }

  void merge(const ExactSum &other)
  {
    for (int k = 0; k < WORDS; ++k) words_[k] += other.words_[k];
    carry();
  }

  // the words with their carries done, for a sum over MPI ranks (MPI_INT64_T, MPI_SUM: exact for
  // up to 2^30 ranks); from_words() takes such a sum back
  const std::int64_t *words_to_reduce()
  {
    carry();
    return words_.data();
  }
  static ExactSum from_words(const std::int64_t *words)
  {
    ExactSum sum;
    for (int k = 0; k < WORDS; ++k) sum.words_[k] = words[k];
    sum.carry();
    return sum;
  }

  double value() const
  {
    const std::int64_t nan = words_[DIGITS], plus = words_[DIGITS + 1], minus = words_[DIGITS + 2];
    if (nan || (plus && minus)) return std::numeric_limits<double>::quiet_NaN();
    if (plus) return HUGE_VAL;
    if (minus) return -HUGE_VAL;
    ExactSum copy = *this;
    copy.carry();
    auto &w = copy.words_;
    // digits 0..DIGITS-2 now in [0, 2^32), the top one signed: make the magnitude's digits positive
    const bool negative = w[DIGITS - 1] < 0;
    if (negative) {
      for (int k = 0; k < DIGITS; ++k) w[k] = -w[k];
      copy.carry();
    }
    int top = DIGITS - 1;
    while (top >= 0 && w[top] == 0) --top;
    if (top < 0) return 0.0;
    // the top three digits hold at least 65 significant bits; the rest cannot change the rounding
    // but by an ulp at most, and the same digits always give the same double
    double sum = 0.0;
    for (int k = top; k >= 0 && k > top - 3; --k) sum += std::ldexp((double) w[k], 32 * k - 1074);
    return negative ? -sum : sum;
  }

 private:
  std::array<std::int64_t, WORDS> words_{};
  std::uint32_t terms_ = 0;

  // every digit but the top one into [0, 2^32), carries moved up (arithmetic shifts: floor)
  void carry()
  {
    for (int k = 0; k < DIGITS - 1; ++k) {
      const std::int64_t up = words_[k] >> 32;
      words_[k] -= up * (std::int64_t(1) << 32);
      words_[k + 1] += up;
    }
    terms_ = 0;
  }
};

}    // namespace PolyGeom

#endif
