// ExactSum: the same bits whatever the order and grouping of the terms, and the exact sum rounded.
#include "exact_sum.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using PolyGeom::ExactSum;

namespace {

double exact_sum(const std::vector<double> &terms)
{
  ExactSum sum;
  for (double t : terms) sum.add(t);
  return sum.value();
}

// terms over 60 decades and both signs, as the energies and forces of a packing near jamming span
std::vector<double> wide_terms(std::mt19937_64 &rng, int n)
{
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0), decade(-40.0, 20.0);
  std::vector<double> terms(n);
  for (double &t : terms) t = mantissa(rng) * std::pow(10.0, decade(rng));
  return terms;
}

}    // namespace

TEST(ExactSum, CancellationAndRoundingAreExact)
{
  EXPECT_EQ(exact_sum({1e300, 1.0, -1e300}), 1.0);
  EXPECT_EQ(exact_sum({1.0, 1e-300, -1.0}), 1e-300);
  // the doubles nearest 0.1, 0.2 and 0.3 sum to 2^-55 exactly
  EXPECT_EQ(exact_sum({0.1, 0.2, -0.3}), std::ldexp(1.0, -55));
  // the smallest subnormal and the largest finite double
  const double tiny = std::numeric_limits<double>::denorm_min(), huge = std::numeric_limits<double>::max();
  EXPECT_EQ(exact_sum({tiny, tiny, tiny}), 3.0 * tiny);
  EXPECT_EQ(exact_sum({huge, -huge, tiny}), tiny);
  EXPECT_EQ(exact_sum({huge, 0.5 * huge, -huge}), 0.5 * huge);
  EXPECT_EQ(exact_sum({}), 0.0);
  // 2^53 + 1 is not a double, but (2^53 + 1) - 2^53 is
  EXPECT_EQ(exact_sum({9007199254740992.0, 1.0, -9007199254740992.0}), 1.0);
  EXPECT_EQ(exact_sum({-2.5, -0.25}), -2.75);
}

TEST(ExactSum, NonFiniteTermsGiveTheIeeeAnswer)
{
  const double inf = HUGE_VAL, nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(exact_sum({1.0, inf}), inf);
  EXPECT_EQ(exact_sum({-inf, 2.0}), -inf);
  EXPECT_TRUE(std::isnan(exact_sum({inf, -inf})));
  EXPECT_TRUE(std::isnan(exact_sum({1.0, nan})));
}

TEST(ExactSum, AnyOrderAndGroupingGiveTheSameBits)
{
  std::mt19937_64 rng(7);
  std::vector<double> terms = wide_terms(rng, 5000);
  const double reference = exact_sum(terms);
  double plain_lowest = HUGE_VAL, plain_highest = -HUGE_VAL;
  for (int shuffle = 0; shuffle < 20; shuffle++) {
    std::shuffle(terms.begin(), terms.end(), rng);
    EXPECT_EQ(exact_sum(terms), reference);
    // the same terms in groups (one accumulator per MPI rank), merged in a random order
    const int groups = 1 + shuffle % 7;
    std::vector<ExactSum> parts(groups);
    for (std::size_t k = 0; k < terms.size(); k++) parts[k % groups].add(terms[k]);
    ExactSum merged;
    for (int g = groups - 1; g >= 0; g--) merged.merge(parts[g]);
    EXPECT_EQ(merged.value(), reference);
    // and through the words an MPI reduction adds
    std::vector<std::int64_t> words(ExactSum::WORDS, 0);
    for (auto &part : parts) {
      const std::int64_t *w = part.words_to_reduce();
      for (int k = 0; k < ExactSum::WORDS; k++) words[k] += w[k];
    }
    EXPECT_EQ(ExactSum::from_words(words.data()).value(), reference);
    double plain = 0.0;
    for (double t : terms) plain += t;
    plain_lowest = std::min(plain_lowest, plain);
    plain_highest = std::max(plain_highest, plain);
  }
  // a plain sum of these terms does depend on the order (else this test proves nothing)
  EXPECT_LT(plain_lowest, plain_highest);
  // and the exact one lies within an ulp of the long double sum of the sorted terms' magnitudes
  std::sort(terms.begin(), terms.end(), [](double a, double b) { return std::fabs(a) < std::fabs(b); });
  long double careful = 0.0L;
  for (double t : terms) careful += t;
  EXPECT_LE(std::fabs((double) careful - reference), 2.0 * std::fabs(std::nextafter(reference, HUGE_VAL) - reference));
}
