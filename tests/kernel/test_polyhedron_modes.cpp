// Mode analysis: rattlers pruned one after another, and spectra with known participation ratios
// and zero-mode counts.
#include "polyhedron_modes.h"

#include <gtest/gtest.h>

#include <cmath>

using PolyGeom::find_rattlers;
using PolyGeom::spectrum_of;

TEST(Modes, RattlersArePrunedUntilEveryParticleLeftHasFourContacts)
{
  // a complete graph of 5 (4 contacts each) with a pendant chain 5-6-7 hanging on particle 0:
  // 7 has 1 contact, then 6 has 1, then 5 has 1 left; particle 8 touches nothing
  std::vector<std::pair<int, int>> contacts;
  for (int a = 0; a < 5; a++)
    for (int b = a + 1; b < 5; b++) contacts.emplace_back(a, b);
  contacts.insert(contacts.end(), {{0, 5}, {5, 6}, {6, 7}});
  const std::vector<bool> rattler = find_rattlers(9, contacts);
  for (int i = 0; i < 5; i++) EXPECT_FALSE(rattler[i]) << i;
  for (int i = 5; i < 9; i++) EXPECT_TRUE(rattler[i]) << i;
  // a 4-regular pair of particles cannot exist: two particles with one contact are both rattlers
  EXPECT_EQ(find_rattlers(2, {{0, 1}}), std::vector<bool>({true, true}));
}

TEST(Modes, SpectrumCountsZeroModesAndMeasuresParticipation)
{
  // 3 particles, 6 coordinates each: a "spring" matrix coupling the particles' x coordinates
  // (a ring: eigenvalues 0, 3, 3 in x) and a stiff local rotation of particle 1 alone
  const int n = 3;
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(6 * n, 6 * n);
  for (int i = 0; i < n; i++) {
    const int j = (i + 1) % n;
    h(6 * i, 6 * i) += 1.0;
    h(6 * j, 6 * j) += 1.0;
    h(6 * i, 6 * j) -= 1.0;
    h(6 * j, 6 * i) -= 1.0;
  }
  h(6 * 1 + 4, 6 * 1 + 4) = 10.0;
  const PolyGeom::Spectrum s = spectrum_of(h, 6, 1e-9);
  ASSERT_EQ(s.eigenvalues.size(), 18);
  EXPECT_EQ(s.zero, 15);    // the x translation and 14 untouched coordinates
  EXPECT_EQ(s.negative, 0);
  EXPECT_NEAR(s.eigenvalues[17], 10.0, 1e-12);
  EXPECT_NEAR(s.eigenvalues[15], 3.0, 1e-12);
  EXPECT_NEAR(s.eigenvalues[16], 3.0, 1e-12);
  // the local rotation: one particle of three, no centroid motion
  EXPECT_NEAR(s.participation[17], 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(s.translational[17], 0.0, 1e-12);
  // the ring's modes move centroids only
  EXPECT_NEAR(s.translational[15], 1.0, 1e-12);
  EXPECT_NEAR(s.threshold, 1e-8, 1e-20);
}

TEST(Modes, AnEmptyBackboneHasAnEmptySpectrum)
{
  const PolyGeom::Spectrum s = spectrum_of(Eigen::MatrixXd(0, 0), 6, 1e-8);
  EXPECT_EQ(s.eigenvalues.size(), 0);
  EXPECT_EQ(s.zero, 0);
  EXPECT_EQ(s.negative, 0);
}

TEST(Modes, NegativeCurvatureIsCountedAsUnstable)
{
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(3, 3);
  h.diagonal() << -1.0, 2.0, 0.0;
  const PolyGeom::Spectrum s = spectrum_of(h, 3, 1e-6);
  EXPECT_EQ(s.negative, 1);
  EXPECT_EQ(s.zero, 1);
  EXPECT_NEAR(s.participation[0], 1.0, 1e-12);    // one particle, all of it
}
