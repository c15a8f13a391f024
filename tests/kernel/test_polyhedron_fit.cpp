// Jamming fits: Student's t quantiles against tabulated values, exact lines, noisy lines whose
// intervals must cover the truth, and a synthetic expansion with known phi_J, beta and Z_J.
#include "polyhedron_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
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
  EXPECT_NEAR(fit.phi_j, 0.62, 1e-12);
  EXPECT_EQ(fit.threshold.points, 4);    // d <= d_0 / 4 holds 3 states: the 4 shallowest
  EXPECT_NEAR(fit.beta, 6.0, 1e-9);
  EXPECT_NEAR(fit.z_j, 8.6, 1e-9);
  EXPECT_FALSE(fit.bounded);
  EXPECT_FALSE(fit.pressure.valid());    // no pressures given
}

TEST(PolyhedronFit, SyntheticPressuresGiveTheirExponent)
{
  // p = 0.7 (phi - 0.62)^5 (= dE/dphi for beta = 6), one state at zero pressure left out
  std::vector<double> phi, e, d, z, p;
  for (int k = 1; k <= 12; ++k) {
    const double depth = 1e-3 * k;
    phi.push_back(0.62 + 2.0 * depth);
    d.push_back(depth);
    e.push_back(3.0 * std::pow(phi.back() - 0.62, 6.0));
    z.push_back(8.6);
    p.push_back(k == 1 ? 0.0 : 0.7 * std::pow(phi.back() - 0.62, 5.0));
  }
  const JammingFit fit = fit_jamming(phi, e, d, z, p);
  ASSERT_TRUE(fit.pressure.valid());
  EXPECT_EQ(fit.pressure.points, 3);    // the window's 4 states but the one at p = 0
  EXPECT_NEAR(fit.p_exponent, 5.0, 1e-9);
  EXPECT_NEAR(std::exp(fit.pressure.intercept), 0.7, 1e-9);
  EXPECT_FALSE(fit.modulus.valid());    // no moduli given
}

TEST(PolyhedronFit, SyntheticShearModuliGiveTheirExponentApartFromThePressure)
{
  // G = 0.2 (phi - 0.62)^4, p = 0.7 (phi - 0.62)^5; a state whose G was not measured (0) is left
  // out of the G fit only; with one more left out (G < 0: an unstable direction) 2 states remain,
  // and a line through 2 states has no interval: no fit
  std::vector<double> phi, e, d, z, p, g;
  for (int k = 1; k <= 12; ++k) {
    const double depth = 1e-3 * k;
    phi.push_back(0.62 + 2.0 * depth);
    d.push_back(depth);
    e.push_back(3.0 * std::pow(phi.back() - 0.62, 6.0));
    z.push_back(8.6);
    p.push_back(0.7 * std::pow(phi.back() - 0.62, 5.0));
    g.push_back(k == 1 ? 0.0 : 0.2 * std::pow(phi.back() - 0.62, 4.0));
  }
  const JammingFit fit = fit_jamming(phi, e, d, z, p, g);
  ASSERT_TRUE(fit.modulus.valid());
  EXPECT_EQ(fit.pressure.points, 4);
  EXPECT_EQ(fit.modulus.points, 3);
  EXPECT_NEAR(fit.g_exponent, 4.0, 1e-9);
  EXPECT_NEAR(std::exp(fit.modulus.intercept), 0.2, 1e-9);
  EXPECT_NEAR(fit.p_exponent, 5.0, 1e-9);
  g[1] = -1e-9;
  EXPECT_FALSE(fit_jamming(phi, e, d, z, p, g).modulus.valid());
}

namespace {

// An expansion towards phi_J = 0.62 the way the protocol approaches it (phi - phi_J shrinking
// geometrically), with a curved phi(d), scatter in E, d and Z, and the given exponent.
void noisy_expansion(std::mt19937_64 &rng, double beta, std::vector<double> &phi, std::vector<double> &e,
                     std::vector<double> &d, std::vector<double> &z)
{
  std::normal_distribution<double> n;
  phi.clear();
  e.clear();
  d.clear();
  z.clear();
  for (int k = 0; k < 14; ++k) {
    const double x = 0.12 * std::pow(0.72, k);
    phi.push_back(0.62 + x);
    e.push_back(5.0 * std::pow(x, beta) * std::exp(0.05 * n(rng)));
    d.push_back((0.25 * x + 0.8 * x * x) * (1.0 + 0.01 * n(rng)));
    z.push_back(8.6 + 4.0 * std::sqrt(x) + 0.05 * n(rng));
  }
}

}    // namespace

TEST(PolyhedronFit, IntervalsCoverTheTruthInNoisyCurvedExpansions)
{
  for (double beta : {2.0, 6.0}) {
    std::mt19937_64 rng(2718 + (int) beta);
    int phi_covered = 0, beta_covered = 0, z_covered = 0;
    double widest = 0.0;
    const int replicas = 200;
    for (int r = 0; r < replicas; ++r) {
      std::vector<double> phi, e, d, z;
      noisy_expansion(rng, beta, phi, e, d, z);
      const JammingFit fit = fit_jamming(phi, e, d, z);
      ASSERT_TRUE(fit.energy.valid());
      phi_covered += std::abs(fit.phi_j - 0.62) <= fit.phi_j_ci95;
      beta_covered += std::abs(fit.beta - beta) <= fit.beta_ci95;
      z_covered += std::abs(fit.z_j - 8.6) <= fit.z_j_ci95;
      widest = std::max(widest, fit.phi_j_ci95);
    }
    EXPECT_GE(phi_covered, 0.9 * replicas) << "beta " << beta;
    EXPECT_GE(beta_covered, 0.9 * replicas) << "beta " << beta;
    EXPECT_GE(z_covered, 0.9 * replicas) << "beta " << beta;
    EXPECT_LT(widest, 0.01) << "intervals must stay informative";
    std::printf("beta %.0f: phi_J covered %d, beta %d, Z_J %d of %d; widest phi_J interval %.2e\n", beta, phi_covered,
                beta_covered, z_covered, replicas, widest);
  }
}

TEST(PolyhedronFit, ThresholdNeverAboveTheLowestJammedState)
{
  // the shallow states extrapolate to 0.65, but a jammed state (E > 0, deep contacts, e.g. a
  // rearranged packing) sits at 0.645: phi_J cannot be above it
  const std::vector<double> phi = {0.70, 0.68, 0.66, 0.655, 0.6525, 0.645}, d = {0.04, 0.012, 0.004, 0.002, 0.001, 0.03};
  const std::vector<double> e = {1e-5, 1e-7, 1e-8, 5e-9, 2e-9, 1e-6}, z(6, 9.0);
  const JammingFit fit = fit_jamming(phi, e, d, z);
  EXPECT_TRUE(fit.bounded);
  EXPECT_EQ(fit.phi_j, 0.645);
}
