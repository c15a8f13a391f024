// Jamming fits: Student's t quantiles against tabulated values, exact lines, noisy lines whose
// intervals must cover the truth, and a synthetic expansion with known phi_J, beta and Z_J.
#include "polyhedron_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace PolyGeom;

TEST(PolyhedronFit, StudentTQuantilesMatchTables)
{
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.7062, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 2), 4.3027, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 10), 2.2281, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 30), 2.0423, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.5, 7), 0.0, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.025, 10), -2.2281, 1e-4);
}

TEST(PolyhedronFit, ExactLineHasZeroWidthInterval)
{
  const LineFit fit = fit_line({0.0, 1.0, 2.0, 3.0}, {1.5, 3.5, 5.5, 7.5});
  EXPECT_NEAR(fit.intercept, 1.5, 1e-14);
  EXPECT_NEAR(fit.slope, 2.0, 1e-14);
  EXPECT_NEAR(fit.intercept_ci95, 0.0, 1e-12);
}

TEST(PolyhedronFit, IntervalsCoverTheTruthAboutNinetyFivePercentOfTheTime)
{
  std::mt19937_64 rng(31415);
  std::normal_distribution<double> noise(0.0, 0.1);
  int covered = 0;
  const int trials = 2000;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> x, y;
    for (int i = 0; i < 8; ++i) {
      x.push_back(0.1 * i);
      y.push_back(0.6 + 3.0 * x.back() + noise(rng));
    }
    const LineFit fit = fit_line(x, y);
    covered += std::abs(fit.intercept - 0.6) <= fit.intercept_ci95;
  }
  EXPECT_NEAR(covered / (double) trials, 0.95, 0.015);
}

TEST(PolyhedronFit, SyntheticExpansionRecoversThresholdExponentAndContactNumber)
{
  // phi = 0.62 + 2 d, E = 3 (phi - 0.62)^6, Z = 8.6 + 4 (phi - 0.62)^(1/2)
  std::vector<double> phi, e, d, z;
  for (int k = 1; k <= 12; ++k) {
    const double depth = 1e-3 * k;
    phi.push_back(0.62 + 2.0 * depth);
    d.push_back(depth);
    e.push_back(3.0 * std::pow(phi.back() - 0.62, 6.0));
    z.push_back(8.6 + 4.0 * std::sqrt(phi.back() - 0.62));
  }
  phi.push_back(0.61);    // a state without contacts is left out
  e.push_back(0.0);
  d.push_back(0.0);
  z.push_back(0.0);
  const JammingFit fit = fit_jamming(phi, e, d, z);
  EXPECT_NEAR(fit.threshold.intercept, 0.62, 1e-12);
  EXPECT_EQ(fit.threshold.points, 12);
  EXPECT_NEAR(fit.energy.slope, 6.0, 1e-9);
  EXPECT_NEAR(fit.contacts.intercept, 8.6, 1e-9);
}
