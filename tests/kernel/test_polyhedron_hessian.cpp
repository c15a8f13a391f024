// Pair Hessian: central differences of the exact gradient against second differences of the
// energy alone (a route that never calls the gradient), and translation invariance.
#include "polyhedron_hessian.h"
#include "polyhedron_rotation.h"
#include "shape_corpus.h"

#include <gtest/gtest.h>

#include <cmath>

using PolyGeom::Matrix12;
using PolyGeom::PairEnergyLaw;
using PolyGeom::PairHessian;
using PolyGeom::Pose;
using PolyGeom::Vec3;

namespace {

const char *NAMES[] = {"tetrahedron", "cube", "octahedron", "dodecahedron", "icosahedron"};

// E at the pair's poses moved by the 12-vector d: x += d, q <- exp(theta) q with one rotation
// vector per body (the chart in which the Hessian is taken)
double energy_at(const PolyGeom::ConvexShape &a, const Pose &pa, const PolyGeom::ConvexShape &b, const Pose &pb,
                 const PairEnergyLaw &law, const PolyGeom::Vector12 &d)
{
  Pose ma = pa, mb = pb;
  ma.x += d.segment<3>(0);
  mb.x += d.segment<3>(6);
  ma.q = (PolyGeom::rotation_exp(d.segment<3>(3)) * pa.q).normalized();
  mb.q = (PolyGeom::rotation_exp(d.segment<3>(9)) * pb.q).normalized();
  PolyGeom::OverlapCalculator calc;
  return law.energy(calc.volume(a, ma, b, mb), a.volume + b.volume);
}

// the pair of a given solid at a random overlapping pose, with the contact depth
bool random_contact(std::mt19937_64 &rng, const PolyGeom::ConvexShape &s, Pose &pa, Pose &pb, double &depth)
{
  PolyGeom::OverlapCalculator calc;
  PolyGeom::Overlap ov;
  std::normal_distribution<double> normal;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const Vec3 dir = Vec3(normal(rng), normal(rng), normal(rng)).normalized();
    pa = Pose{Vec3::Zero(), PolyTest::random_rotation(rng)};
    pb = Pose{1.9 * s.circumradius * std::uniform_real_distribution<double>(0.5, 1.0)(rng) * dir,
              PolyTest::random_rotation(rng)};
    if (calc.compute(s, pa, s, pb, ov, PolyGeom::WANT_CONTACT) && ov.depth > 0.01 && ov.depth < 0.2) {
      depth = ov.depth;
      return true;
    }
  }
  return false;
}

}    // namespace

TEST(PairHessian, MatchesSecondDifferencesOfTheEnergy)
{
  std::mt19937_64 rng(20261214);
  PairEnergyLaw law{1.0, 2.0};
  PairHessian ph;
  for (const char *name : NAMES) {
    const auto &s = PolyTest::platonic(name);
    for (int sample = 0; sample < 4; ++sample) {
      Pose pa, pb;
      double depth;
      ASSERT_TRUE(random_contact(rng, s, pa, pb, depth)) << name;
      Matrix12 h;
      ASSERT_TRUE(ph.hessian(s, pa, s, pb, law, h));
      // energy second differences with a step well inside the contact: smooth there
      const double step = 1e-3 * depth;
      const double reach = 2.0 * s.circumradius;
      Matrix12 fd;
      for (int k = 0; k < 12; ++k)
        for (int l = 0; l < 12; ++l) {
          PolyGeom::Vector12 ek = PolyGeom::Vector12::Zero(), el = PolyGeom::Vector12::Zero();
          const double sk = k % 6 < 3 ? step : step / reach, sl = l % 6 < 3 ? step : step / reach;
          ek[k] = sk;
          el[l] = sl;
          fd(k, l) = (energy_at(s, pa, s, pb, law, ek + el) - energy_at(s, pa, s, pb, law, ek - el) -
                      energy_at(s, pa, s, pb, law, el - ek) + energy_at(s, pa, s, pb, law, -ek - el)) /
                     (4.0 * sk * sl);
        }
      const double scale = h.cwiseAbs().maxCoeff();
      EXPECT_GT(scale, 0.0);
      EXPECT_LT((h - fd).cwiseAbs().maxCoeff(), 1e-4 * scale) << name << " sample " << sample << "\nanalytic-FD\n"
                                                              << h << "\nsecond differences\n"
                                                              << fd;
    }
  }
}

TEST(PairHessian, AlignedCubesAlongTheBodyDiagonalMatchTheClosedForm)
{
  // aligned cubes of side L offset by d along each axis overlap in a cube: V = (L - d)^3, so with
  // m = 2 and B moved by t along the unit diagonal n (d = d0 + t / sqrt 3)
  //   E = V^2 / (2 * 2 L^3),  E'' = 2.5 (L - d)^4 / L^3,
  // of which the stiffness part (Y / Vs) (dV/dt)^2 = 1.5 (L - d)^4 / L^3, the pre-stress part the rest
  const auto &cube = PolyTest::platonic("cube");
  const double side = std::cbrt(cube.volume);
  PairEnergyLaw law{1.0, 2.0};
  PairHessian ph;
  for (double offset : {0.05, 0.3, 0.7}) {
    const double d = offset * side;
    Pose pa{Vec3::Zero(), PolyGeom::Quat::Identity()}, pb{Vec3(d, d, d), PolyGeom::Quat::Identity()};
    PolyGeom::OverlapCalculator calc;
    PolyGeom::Overlap ov;
    ASSERT_TRUE(calc.compute(cube, pa, cube, pb, ov, PolyGeom::WANT_GRADIENT));
    ASSERT_NEAR(ov.volume, std::pow(side - d, 3.0), 1e-12 * cube.volume);
    PolyGeom::Vector12 v = PolyGeom::Vector12::Zero();
    v.segment<3>(6) = Vec3::Ones().normalized();
    Matrix12 h, k;
    ASSERT_TRUE(ph.hessian(cube, pa, cube, pb, law, h));
    ASSERT_TRUE(ph.stiffness(cube, pa, cube, pb, law, k));
    const double scale = std::pow(side - d, 4.0) / cube.volume;
    EXPECT_NEAR(v.dot(h * v), 2.5 * scale, 1e-6 * scale) << "offset " << offset;
    EXPECT_NEAR(v.dot(k * v), 1.5 * scale, 1e-9 * scale) << "offset " << offset;
    // the stiffness part has rank one: grad V grad V^T
    EXPECT_NEAR(k.trace(), k.norm(), 1e-9 * k.norm());
  }
}

TEST(PairHessian, MovingBothBodiesAlikeCostsNothing)
{
  std::mt19937_64 rng(7);
  PairEnergyLaw law{2.5, 1.5};
  PairHessian ph;
  for (const char *name : NAMES) {
    const auto &s = PolyTest::platonic(name);
    Pose pa, pb;
    double depth;
    ASSERT_TRUE(random_contact(rng, s, pa, pb, depth));
    Matrix12 h;
    ASSERT_TRUE(ph.hessian(s, pa, s, pb, law, h));
    for (int k = 0; k < 3; ++k) {
      PolyGeom::Vector12 shift = PolyGeom::Vector12::Zero();
      shift[k] = shift[6 + k] = 1.0;
      EXPECT_LT((h * shift).norm(), 1e-6 * h.norm()) << name << " translation " << k;
    }
  }
}

TEST(PairHessian, NoOverlapGivesFalseAndZero)
{
  const auto &s = PolyTest::platonic("cube");
  PairHessian ph;
  Matrix12 h;
  EXPECT_FALSE(ph.hessian(s, Pose{}, s, Pose{Vec3(3.0, 0, 0), PolyGeom::Quat::Identity()}, PairEnergyLaw{}, h));
  EXPECT_EQ(h.norm(), 0.0);
}
