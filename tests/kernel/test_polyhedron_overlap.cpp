// Overlap kernel: named hard cases with exact answers, the qhull oracle over random poses,
// finite-difference gradients, invariances and continuity.
#include "polyhedron_overlap.h"
#include "shape_corpus.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <new>

// Every heap allocation of this test program is counted, so that a test can tell that the
// kernel allocates nothing per call.
namespace {
std::atomic<long> allocations{0};
}
void *operator new(std::size_t n)
{
  ++allocations;
  if (void *p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void *p) noexcept { std::free(p); }
void operator delete(void *p, std::size_t) noexcept { std::free(p); }

using namespace PolyGeom;
using PolyTest::platonic;

namespace {

const char *NAMES[] = {"tetrahedron", "cube", "octahedron", "dodecahedron", "icosahedron"};
const double SQ3 = std::sqrt(3.0);

Quat axis_angle(double angle, const Vec3 &axis) { return Quat(Eigen::AngleAxisd(angle, axis.normalized())); }

Pose at(const Vec3 &x, const Quat &q = Quat::Identity()) { return Pose{x, q}; }

// Rotation taking the cube's body diagonal (1,1,1) onto -x, so a cube vertex points along -x.
Quat corner_towards_minus_x() { return Quat::FromTwoVectors(Vec3(1, 1, 1).normalized(), Vec3(-1, 0, 0)); }

Overlap overlap(const ConvexShape &a, const Pose &pa, const ConvexShape &b, const Pose &pb)
{
  OverlapCalculator calc;
  Overlap o;
  calc.compute(a, pa, b, pb, o);
  return o;
}

double volume(const ConvexShape &a, const Pose &pa, const ConvexShape &b, const Pose &pb)
{
  OverlapCalculator calc;
  return calc.volume(a, pa, b, pb);
}

Pose rotated(const Pose &p, const Vec3 &axis, double angle)
{
  return Pose{p.x, (axis_angle(angle, axis) * p.q).normalized()};
}

// Central differences of V in the translation and rotation of A and B; compared with the
// analytic gradients relative to the largest gradient component.
void expect_gradients_match_finite_differences(const ConvexShape &a, const Pose &pa, const ConvexShape &b,
                                               const Pose &pb, double rel_tol, double step = 1e-6)
{
  const Overlap o = overlap(a, pa, b, pb);
  ASSERT_GT(o.volume, 0.0);
  const double scale = std::max({o.grad_xA.norm(), o.grad_rotA.norm(), o.grad_rotB.norm()});
  for (int k = 0; k < 3; ++k) {
    const Vec3 e = Vec3::Unit(k);
    const double fd_x = (volume(a, at(pa.x + step * e, pa.q), b, pb) - volume(a, at(pa.x - step * e, pa.q), b, pb)) /
                        (2 * step);
    const double fd_ra = (volume(a, rotated(pa, e, step), b, pb) - volume(a, rotated(pa, e, -step), b, pb)) / (2 * step);
    const double fd_rb = (volume(a, pa, b, rotated(pb, e, step)) - volume(a, pa, b, rotated(pb, e, -step))) / (2 * step);
    const double fd_xb = (volume(a, pa, b, at(pb.x + step * e, pb.q)) - volume(a, pa, b, at(pb.x - step * e, pb.q))) /
                         (2 * step);
    EXPECT_NEAR(fd_x, o.grad_xA[k], rel_tol * scale) << "translation of A along " << k;
    EXPECT_NEAR(fd_xb, -o.grad_xA[k], rel_tol * scale) << "translation of B along " << k;
    EXPECT_NEAR(fd_ra, o.grad_rotA[k], rel_tol * scale) << "rotation of A about " << k;
    EXPECT_NEAR(fd_rb, o.grad_rotB[k], rel_tol * scale) << "rotation of B about " << k;
  }
}

Pose random_pose_near(std::mt19937_64 &rng, double reach)
{
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  Vec3 x;
  do x = Vec3(uni(rng), uni(rng), uni(rng));
  while (x.norm() > 1.0);
  return Pose{reach * x, PolyTest::random_rotation(rng)};
}

}    // namespace

/* ---------------- coplanar faces ---------------- */

TEST(PolyhedronOverlapHardCases, CoplanarFaceContactAtDepthZeroIsExactlyZero)
{
  const ConvexShape &cube = platonic("cube");
  const Overlap o = overlap(cube, at(Vec3::Zero()), cube, at(Vec3(1.0, 0.3, 0.2)));
  EXPECT_EQ(o.volume, 0.0);
  EXPECT_EQ(o.grad_xA.norm(), 0.0);
  EXPECT_EQ(o.topology, Topology::NONE);
  // the same contact seen through rotated frames, where the planes only meet to round-off
  const Quat q = axis_angle(0.7, Vec3(1, 2, 3));
  EXPECT_EQ(volume(cube, at(Vec3::Zero(), q), cube, at(q * Vec3(1.0, 0.3, 0.2), q)), 0.0);
}

TEST(PolyhedronOverlapHardCases, CoplanarFaceContactAtSmallDepths)
{
  const ConvexShape &cube = platonic("cube");
  for (double depth : {1e-12, 1e-9, 1e-6}) {
    SCOPED_TRACE(depth);
    const Overlap o = overlap(cube, at(Vec3::Zero()), cube, at(Vec3(1.0 - depth, 0.3, 0.2)));
    const double exact = depth * 0.7 * 0.8;
    // error bound: about SNAP_TOLERANCE * (sum of circumradii) / depth, relative
    EXPECT_NEAR(o.volume, exact, exact * 2e-13 / depth);
    EXPECT_NEAR(o.grad_xA.x(), 0.56, 1e-12);
    EXPECT_EQ(o.topology, Topology::FACE_FACE);
    EXPECT_NEAR(o.depth, depth, depth * 2e-13 / depth);
  }
}

TEST(PolyhedronOverlapHardCases, FaceFaceFullOverlapWithFlushSides)
{
  // B's side faces lie in A's side planes: every shared face must be counted once
  const ConvexShape &cube = platonic("cube");
  const double h = 0.25;
  const Overlap o = overlap(cube, at(Vec3::Zero()), cube, at(Vec3(1.0 - h, 0.0, 0.0)));
  EXPECT_NEAR(o.volume, h, 1e-15);
  EXPECT_NEAR((o.grad_xA - Vec3(1, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(o.grad_rotA.norm(), 0.0, 1e-15);
  EXPECT_NEAR((o.centroid - Vec3(0.5 - h / 2, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_EQ(o.topology, Topology::FACE_FACE);
  expect_gradients_match_finite_differences(cube, at(Vec3::Zero()), cube, at(Vec3(1.0 - h, 0.1, -0.2)), 1e-8);
}

TEST(PolyhedronOverlapHardCases, ParallelEdges)
{
  const ConvexShape &cube = platonic("cube");
  const Quat q = axis_angle(M_PI / 4, Vec3::UnitZ());
  for (double h : {1e-6, 1e-3, 0.1}) {
    const Overlap o = overlap(cube, at(Vec3::Zero(), q), cube, at(Vec3(std::sqrt(2.0) - h, 0, 0.3), q));
    EXPECT_NEAR(o.volume, h * h / 2 * 0.7, h * h * 0.35 * 5e-14 / h);    // relative bound ~ tolerance / depth
    EXPECT_EQ(o.topology, Topology::EDGE_EDGE);
  }
  expect_gradients_match_finite_differences(cube, at(Vec3::Zero(), q), cube, at(Vec3(std::sqrt(2.0) - 0.1, 0, 0.3), q),
                                            1e-7);
}

TEST(PolyhedronOverlapHardCases, VertexOnFace)
{
  const ConvexShape &cube = platonic("cube");
  const Quat q = corner_towards_minus_x();
  const double reach = SQ3 / 2;    // centre-to-corner distance
  EXPECT_EQ(volume(cube, at(Vec3::Zero()), cube, at(Vec3(0.5 + reach, 0.1, 0.05), q)), 0.0);
  for (double h : {1e-4, 1e-2, 0.1}) {
    const Overlap o = overlap(cube, at(Vec3::Zero()), cube, at(Vec3(0.5 + reach - h, 0.1, 0.05), q));
    // the depth h is known only to the rounding of the poses (~1e-15 absolute): relative error 3e-15 / h
    EXPECT_NEAR(o.volume, SQ3 / 2 * h * h * h, 3e-15 / h * h * h * h);
    EXPECT_EQ(o.topology, Topology::VERTEX_FACE);
    EXPECT_NEAR(o.depth, h / 3, 1e-10 * h);
  }
  expect_gradients_match_finite_differences(cube, at(Vec3::Zero()), cube, at(Vec3(0.5 + reach - 0.1, 0.1, 0.05), q),
                                            1e-7);
}

TEST(PolyhedronOverlapHardCases, VertexOnEdge)
{
  // B's corner sits exactly on A's edge x = y = 0.5 (A rotated so that edge faces +x).
  const ConvexShape &cube = platonic("cube");
  const Quat qa = axis_angle(-M_PI / 4, Vec3::UnitZ());
  const Quat qb = corner_towards_minus_x();
  const double edge = std::sqrt(0.5), reach = SQ3 / 2;
  EXPECT_EQ(volume(cube, at(Vec3::Zero(), qa), cube, at(Vec3(edge + reach, 0, 0.1), qb)), 0.0);
  const Pose pb = at(Vec3(edge + reach - 0.05, 0.01, 0.1), qb);
  const Overlap o = overlap(cube, at(Vec3::Zero(), qa), cube, pb);
  EXPECT_GT(o.volume, 0.0);
  EXPECT_NEAR(o.volume, PolyTest::oracle_volume(cube, at(Vec3::Zero(), qa), cube, pb), 1e-14);
  expect_gradients_match_finite_differences(cube, at(Vec3::Zero(), qa), cube, pb, 1e-7);
}

TEST(PolyhedronOverlapHardCases, CrossingEdgesOfTetrahedraCutATetrahedron)
{
  // The tetrahedron's vertices are (+-c, +-c, +-c) with an even number of minus signs, so its edge
  // at x = c runs along (0, 1, 1) and the edge at x = -c along (0, 1, -1). Shifted by 2c - h along
  // x, B's edge crosses A's at right angles: A ∩ B is {|y + z| <= x - c + h, |y - z| <= c - x},
  // a tetrahedron of volume h^3 / 3 with dV/dx_A = (h^2, 0, 0) and centroid (c - h / 2, 0, 0), the
  // most common shallow contact of tetrahedra (the kernel's per-face sums for 4-vertex intersections).
  const ConvexShape &tetra = platonic("tetrahedron");
  const double c = tetra.vertices[0].x();
  EXPECT_EQ(volume(tetra, at(Vec3::Zero()), tetra, at(Vec3(2 * c, 0.0, 0.0))), 0.0);
  for (double h : {1e-6, 1e-3, 0.1}) {
    const Overlap o = overlap(tetra, at(Vec3::Zero()), tetra, at(Vec3(2 * c - h, 0.0, 0.0)));
    const double rel = 3e-15 / h;    // the depth is known to the rounding of 2c - h
    EXPECT_NEAR(o.volume, h * h * h / 3, rel * h * h * h);
    EXPECT_NEAR((o.grad_xA - Vec3(h * h, 0.0, 0.0)).norm(), 0.0, rel * h * h);
    EXPECT_NEAR(o.depth, h / 3, rel * h);
    EXPECT_NEAR((o.centroid - Vec3(c - h / 2, 0.0, 0.0)).norm(), 0.0, 3e-15);
    EXPECT_EQ(o.topology, Topology::EDGE_EDGE);
  }
  const Pose tilted = at(Vec3(2 * c - 0.1, 0.02, -0.01), axis_angle(0.05, Vec3(0.3, 1, 0.2)));
  EXPECT_NEAR(volume(tetra, at(Vec3::Zero()), tetra, tilted), PolyTest::oracle_volume(tetra, at(Vec3::Zero()), tetra, tilted), 1e-15);
  expect_gradients_match_finite_differences(tetra, at(Vec3::Zero()), tetra, tilted, 1e-7);
}

TEST(PolyhedronOverlapHardCases, IdenticalPosesGiveTheParticleVolume)
{
  for (const char *name : NAMES) {
    const ConvexShape &s = platonic(name);
    const Pose p = at(Vec3(0.3, -0.2, 5.0), axis_angle(1.1, Vec3(0.2, 1, -0.4)));
    const Overlap o = overlap(s, p, s, p);
    EXPECT_NEAR(o.volume, s.volume, 1e-14) << name;
    EXPECT_NEAR(o.grad_xA.norm(), 0.0, 1e-13) << name;
    EXPECT_NEAR((o.centroid - p.x).norm(), 0.0, 1e-14) << name;
  }
}

TEST(PolyhedronOverlapHardCases, OneParticleInsideTheOther)
{
  const ConvexShape big = scaled(platonic("icosahedron"), 3.0), &small = platonic("tetrahedron");
  const Pose pb = at(Vec3(0.1, 0.05, -0.1), axis_angle(0.3, Vec3(1, 1, 0)));
  const Overlap o = overlap(big, at(Vec3::Zero()), small, pb);
  EXPECT_NEAR(o.volume, 1.0, 1e-14);
  EXPECT_NEAR(o.grad_xA.norm(), 0.0, 1e-14);    // A's boundary is outside B
  EXPECT_NEAR(overlap(small, pb, big, at(Vec3::Zero())).volume, 1.0, 1e-14);
}

TEST(PolyhedronOverlapHardCases, TinyOverlapsStayPositiveAndAccurate)
{
  // vertex-face: V = (sqrt3/2) h^3 for a cube corner along its diagonal
  const ConvexShape &cube = platonic("cube");
  const Quat q = corner_towards_minus_x();
  double worst = 0.0;
  for (double target = 1e-15; target <= 1.01e-9; target *= 10) {
    const double h = std::cbrt(2 * target / SQ3);
    const Overlap o = overlap(cube, at(Vec3::Zero()), cube, at(Vec3(0.5 + SQ3 / 2 - h, 0.1, 0.05), q));
    const double exact = SQ3 / 2 * h * h * h;
    ASSERT_TRUE(std::isfinite(o.volume));
    ASSERT_GT(o.volume, 0.0) << target;
    worst = std::max(worst, std::abs(o.volume - exact) / exact);
    EXPECT_TRUE(o.grad_xA.allFinite());
    EXPECT_EQ(o.topology, Topology::VERTEX_FACE);
  }
  // documented (doc/pair_polyhedron_overlap.rst, bench/README.md): 2e-11 at 1e-15 V_p
  EXPECT_LT(worst, 1e-10);
}

TEST(PolyhedronOverlapHardCases, DeepOverlap)
{
  const ConvexShape &cube = platonic("cube");
  const Overlap o = overlap(cube, at(Vec3::Zero()), cube, at(Vec3(0.3, 0.2, 0.1)));
  EXPECT_NEAR(o.volume, 0.7 * 0.8 * 0.9, 1e-15);
  EXPECT_NEAR((o.grad_xA - Vec3(0.8 * 0.9, 0.7 * 0.9, 0.7 * 0.8)).norm(), 0.0, 1e-14);
  EXPECT_EQ(o.topology, Topology::OTHER);
  expect_gradients_match_finite_differences(platonic("dodecahedron"), at(Vec3::Zero()), platonic("icosahedron"),
                                            at(Vec3(0.2, 0.1, 0.3), axis_angle(0.5, Vec3(1, 0, 1))), 1e-7);
}

TEST(PolyhedronOverlapHardCases, VerticesOfDegreeFourAndFive)
{
  // octahedron vertex (degree 4) into a cube face: a square pyramid, V = 2 h^3 / 3
  const ConvexShape &octa = platonic("octahedron"), &cube = platonic("cube"), &ico = platonic("icosahedron");
  const double r = octa.circumradius;
  for (double h : {1e-4, 1e-2}) {
    const Overlap o = overlap(cube, at(Vec3::Zero()), octa, at(Vec3(0.5 + r - h, 0.1, 0.2)));
    EXPECT_NEAR(o.volume, 2 * h * h * h / 3, 1e-12 * h * h * h);
    EXPECT_EQ(o.topology, Topology::VERTEX_FACE);
  }
  // icosahedron vertex (degree 5) into a cube face, checked against the oracle
  const Quat q = Quat::FromTwoVectors(ico.vertices[0].normalized(), Vec3(-1, 0, 0));
  const Pose pb = at(Vec3(0.5 + ico.circumradius - 0.05, 0.1, 0.0), q);
  const Overlap o = overlap(cube, at(Vec3::Zero()), ico, pb);
  EXPECT_NEAR(o.volume, PolyTest::oracle_volume(cube, at(Vec3::Zero()), ico, pb), 1e-14);
  EXPECT_EQ(o.topology, Topology::VERTEX_FACE);
  expect_gradients_match_finite_differences(cube, at(Vec3::Zero()), ico, pb, 1e-7);
}

TEST(PolyhedronOverlapHardCases, RotationsOfOneMicroRadianAndOnePicoRadian)
{
  const ConvexShape &cube = platonic("cube");
  const Pose pb = at(Vec3(0.9, 0.1, 0.2));
  const Overlap base = overlap(cube, at(Vec3::Zero()), cube, pb);
  for (double angle : {1e-12, 1e-6}) {
    const Overlap o = overlap(cube, at(Vec3::Zero()), cube, rotated(pb, Vec3(0.3, 1, 0.2), angle));
    const double predicted = base.volume + base.grad_rotB.dot(Vec3(0.3, 1, 0.2).normalized()) * angle;
    EXPECT_NEAR(o.volume, predicted, 1e-14 + angle * angle);
  }
}

TEST(PolyhedronOverlapHardCases, PeriodicImageFarFromOriginGivesTheSameAnswer)
{
  // the same pair translated by a large box vector (as for a periodic image) keeps its numbers
  const ConvexShape &a = platonic("tetrahedron"), &b = platonic("octahedron");
  const Pose pa = at(Vec3(0.1, 0.2, 0.3), axis_angle(0.4, Vec3(1, 2, 0)));
  const Pose pb = at(Vec3(0.9, 0.4, 0.1), axis_angle(2.0, Vec3(0, 1, 1)));
  const Vec3 shift(1000.0, -2000.0, 500.0);
  const Overlap o1 = overlap(a, pa, b, pb), o2 = overlap(a, at(pa.x + shift, pa.q), b, at(pb.x + shift, pb.q));
  ASSERT_GT(o1.volume, 0.0);
  EXPECT_NEAR(o2.volume, o1.volume, 1e-12 * o1.volume);
  EXPECT_NEAR((o2.grad_xA - o1.grad_xA).norm(), 0.0, 1e-12);
}

/* ---------------- oracle ---------------- */

namespace {

void expect_oracle_agreement(const ConvexShape &a, const ConvexShape &b, std::mt19937_64 &rng, int poses)
{
  const double reach = a.circumradius + b.circumradius;
  OverlapCalculator calc;
  int overlapping = 0;
  double worst = 0.0;
  for (int i = 0; i < poses; ++i) {
    const Pose pa{Vec3::Zero(), PolyTest::random_rotation(rng)};
    const Pose pb = random_pose_near(rng, reach);
    const double v = calc.volume(a, pa, b, pb), oracle = PolyTest::oracle_volume(a, pa, b, pb);
    ASSERT_GE(v, 0.0);
    worst = std::max(worst, std::abs(v - oracle));
    if (std::abs(v - oracle) > 1e-10 * std::min(a.volume, b.volume))
      ADD_FAILURE() << a.name << "-" << b.name << " pose " << i << ": V=" << v << " oracle=" << oracle;
    overlapping += v > 0;
  }
  EXPECT_GT(overlapping, poses / 10) << "the pose sampler should produce overlaps";
  ::testing::Test::RecordProperty(a.name + "-" + b.name + "-worst", std::to_string(worst));
}

}    // namespace

TEST(PolyhedronOverlapOracle, EveryPairOfPlatonicSolids)
{
  std::mt19937_64 rng(12345);
  for (const char *na : NAMES)
    for (const char *nb : NAMES) {
      if (std::string(na) > std::string(nb)) continue;
      expect_oracle_agreement(platonic(na), platonic(nb), rng, 10000);
    }
}

TEST(PolyhedronOverlapOracle, RandomConvexHulls)
{
  std::mt19937_64 rng(777);
  for (int i = 0; i < 10; ++i) {
    const ConvexShape a = PolyTest::random_hull(rng, 6 + 4 * i, "hull-a");
    const ConvexShape b = PolyTest::random_hull(rng, 30 - 2 * i, "hull-b");
    expect_oracle_agreement(a, b, rng, 1000);
  }
}

// Finely faceted shapes (hulls of up to 5000 points on an ellipsoid): no kernel error, no NaN,
// 0 <= V <= the smaller volume, the same V with A and B swapped, and the oracle where it is
// affordable (its cost grows with edges x faces).
TEST(PolyhedronOverlapOracle, FinelyFacetedHullsUpTo5000Vertices)
{
  std::mt19937_64 rng(4242);
  for (const int n : {200, 1000, 2000, 5000}) {
    const ConvexShape a = PolyTest::random_hull(rng, n, "fine-a"), b = PolyTest::random_hull(rng, n, "fine-b");
    const double reach = a.circumradius + b.circumradius;
    const int poses = n <= 2000 ? 300 : 60;
    OverlapCalculator calc;
    int overlapping = 0;
    for (int i = 0; i < poses; ++i) {
      const Pose pa{Vec3::Zero(), PolyTest::random_rotation(rng)};
      const Pose pb = random_pose_near(rng, reach);
      double v = -1.0, swapped = -1.0;
      ASSERT_NO_THROW(v = calc.volume(a, pa, b, pb)) << n << " vertices, pose " << i;
      ASSERT_NO_THROW(swapped = calc.volume(b, pb, a, pa)) << n << " vertices, pose " << i;
      ASSERT_TRUE(std::isfinite(v));
      EXPECT_GE(v, 0.0);
      EXPECT_LE(v, std::min(a.volume, b.volume) * (1 + 1e-12));
      EXPECT_EQ(v, swapped) << n << " vertices, pose " << i;
      if (n <= 1000 && i % 10 == 0)
        EXPECT_NEAR(v, PolyTest::oracle_volume(a, pa, b, pb), 1e-9 * std::min(a.volume, b.volume))
            << n << " vertices, pose " << i;
      overlapping += v > 0;
    }
    EXPECT_GT(overlapping, poses / 10) << n << " vertices";
  }
}

// Hulls of awkward point sets: cubes with jittered corners and near-face points (near-coplanar
// faces, short edges), thin discs with an apex (near-coplanar clusters), ellipsoids. A set that
// make_shape refuses must say why; every shape built must give finite, swap-symmetric volumes
// that match the oracle.
TEST(PolyhedronOverlapOracle, HullsOfJitteredCubesThinDiscsAndEllipsoids)
{
  std::mt19937_64 rng(777);
  struct Kind {
    std::string name;
    std::function<std::vector<Vec3>(int)> points;
  };
  const std::vector<Kind> kinds = {
      {"cube jitter 1e-12", [&](int n) { return PolyTest::points_near_cube(rng, n, 1e-12); }},
      {"cube jitter 1e-7", [&](int n) { return PolyTest::points_near_cube(rng, n, 1e-7); }},
      {"cube jitter 1e-3", [&](int n) { return PolyTest::points_near_cube(rng, n, 1e-3); }},
      {"disc 1e-3 thick", [&](int n) { return PolyTest::points_near_plane(rng, n, 1e-3); }},
      {"disc 1e-9 thick", [&](int n) { return PolyTest::points_near_plane(rng, n, 1e-9); }},
      {"ellipsoid", [&](int n) { return PolyTest::points_on_ellipsoid(rng, n); }},
  };
  OverlapCalculator calc;
  int built = 0, refused = 0, compared = 0;
  for (const Kind &kind : kinds)
    for (const int n : {4, 12, 60, 400}) {
      ConvexShape a, b;
      try {
        a = PolyTest::hull_of(kind.points(n), "a");
        b = PolyTest::hull_of(kind.points(n), "b");
      } catch (std::exception &e) {
        // a refusal is fine if it says what is wrong (here: sliver triangles of nearly coplanar
        // points that this test orients by a cross product and so gets wrong, caught by make_shape)
        EXPECT_GT(std::string(e.what()).size(), 20u) << kind.name << " " << n;
        std::printf("refused %s, %d points: %s\n", kind.name.c_str(), n, e.what());
        ++refused;
        continue;
      }
      ++built;
      const double reach = a.circumradius + b.circumradius;
      for (int i = 0; i < 40; ++i) {
        const Pose pa{Vec3::Zero(), PolyTest::random_rotation(rng)};
        const Pose pb = random_pose_near(rng, reach);
        double v = -1.0, swapped = -1.0;
        ASSERT_NO_THROW(v = calc.volume(a, pa, b, pb)) << kind.name << " " << n << " pose " << i;
        ASSERT_NO_THROW(swapped = calc.volume(b, pb, a, pa)) << kind.name << " " << n << " pose " << i;
        ASSERT_TRUE(std::isfinite(v));
        EXPECT_GE(v, 0.0);
        EXPECT_LE(v, std::min(a.volume, b.volume) * (1 + 1e-12));
        EXPECT_EQ(v, swapped) << kind.name << " " << n << " pose " << i;
        if (i % 4 == 0) {
          EXPECT_NEAR(v, PolyTest::oracle_volume(a, pa, b, pb), 1e-9 * std::min(a.volume, b.volume))
              << kind.name << " " << n << " pose " << i;
          ++compared;
        }
      }
    }
  std::printf("awkward hulls: %d built, %d refused with a message, %d volumes against the oracle\n", built,
              refused, compared);
  EXPECT_GT(built, 15);
}

// Lattice-like scenes: right-angle and 45-degree orientations on a grid of centre offsets put
// faces in common planes, edges on common lines and vertices on faces, edges and vertices,
// exactly or within 1e-13; every cut then runs through vertices of the other shape.
TEST(PolyhedronOverlapOracle, DegenerateGridScenes)
{
  std::vector<Quat> turns{Quat::Identity(), axis_angle(M_PI / 2, Vec3::UnitX()), axis_angle(M_PI / 2, Vec3::UnitY()),
                          axis_angle(M_PI, Vec3::UnitZ()), axis_angle(M_PI / 4, Vec3::UnitZ()),
                          corner_towards_minus_x()};
  std::mt19937_64 rng(31);
  std::uniform_int_distribution<int> grid(-4, 4);
  std::uniform_real_distribution<double> jitter(-1e-13, 1e-13);
  OverlapCalculator calc;
  int overlapping = 0;
  for (int i = 0; i < 6000; ++i) {
    const ConvexShape &a = platonic(NAMES[i % 5]), &b = platonic(NAMES[(i / 5) % 5]);
    const double step = i % 3 == 0 ? 0.25 : (i % 3 == 1 ? 0.125 : 1.0 / 3.0);
    const Pose pa{Vec3::Zero(), turns[rng() % turns.size()]};
    Pose pb{step * Vec3(grid(rng), grid(rng), grid(rng)), turns[rng() % turns.size()]};
    if (i % 2) pb.x += Vec3(jitter(rng), jitter(rng), jitter(rng));
    Overlap o;
    ASSERT_NO_THROW(calc.compute(a, pa, b, pb, o)) << a.name << "-" << b.name << " scene " << i;
    ASSERT_GE(o.volume, 0.0);
    overlapping += o.volume > 0.0;
    if (i % 3 == 0) {
      const double oracle = PolyTest::oracle_volume(a, pa, b, pb);
      EXPECT_NEAR(o.volume, oracle, 1e-10 * std::min(a.volume, b.volume)) << a.name << "-" << b.name << " scene " << i;
    }
  }
  EXPECT_GT(overlapping, 1000);
}

/* ---------------- gradients and invariances ---------------- */

TEST(PolyhedronOverlapGradients, FiniteDifferencesForRandomPoses)
{
  std::mt19937_64 rng(4242);
  for (const char *na : NAMES)
    for (const char *nb : NAMES) {
      const ConvexShape &a = platonic(na), &b = platonic(nb);
      int checked = 0;
      while (checked < 40) {
        const Pose pa{Vec3::Zero(), PolyTest::random_rotation(rng)};
        const Pose pb = random_pose_near(rng, a.circumradius + b.circumradius);
        if (volume(a, pa, b, pb) < 1e-6) continue;
        SCOPED_TRACE(std::string(na) + "-" + nb + " pose " + std::to_string(checked));
        expect_gradients_match_finite_differences(a, pa, b, pb, 1e-6);
        ++checked;
      }
    }
}

TEST(PolyhedronOverlapGradients, CommonRigidMotionAndSwapInvariance)
{
  std::mt19937_64 rng(99);
  for (int i = 0; i < 500; ++i) {
    const ConvexShape &a = platonic(NAMES[i % 5]), &b = platonic(NAMES[(i / 5) % 5]);
    const Pose pa{Vec3::Zero(), PolyTest::random_rotation(rng)};
    const Pose pb = random_pose_near(rng, a.circumradius + b.circumradius);
    const Overlap o = overlap(a, pa, b, pb);
    if (o.volume == 0.0) continue;
    const Quat g = PolyTest::random_rotation(rng);
    const Vec3 shift(3.0, -1.0, 2.5);
    const Overlap moved = overlap(a, at(g * pa.x + shift, g * pa.q), b, at(g * pb.x + shift, g * pb.q));
    EXPECT_NEAR(moved.volume, o.volume, 1e-13);
    EXPECT_NEAR((moved.grad_xA - g * o.grad_xA).norm(), 0.0, 1e-12);
    EXPECT_NEAR((moved.grad_rotA - g * o.grad_rotA).norm(), 0.0, 1e-12);
    EXPECT_NEAR((moved.centroid - (g * o.centroid + shift)).norm(), 0.0, 1e-12);

    const Overlap swapped = overlap(b, pb, a, pa);
    EXPECT_NEAR(swapped.volume, o.volume, 1e-13);
    EXPECT_NEAR((swapped.grad_xA + o.grad_xA).norm(), 0.0, 1e-12);
    EXPECT_NEAR((swapped.grad_rotA - o.grad_rotB).norm(), 0.0, 1e-12);
    EXPECT_NEAR((swapped.grad_rotB - o.grad_rotA).norm(), 0.0, 1e-12);
    // no net torque: rotating both about the pair's common point leaves V unchanged
    EXPECT_NEAR((o.grad_rotA + o.grad_rotB + pa.x.cross(o.grad_xA) - pb.x.cross(o.grad_xA)).norm(), 0.0, 1e-12);
  }
}

// Which particle of a pair LAMMPS calls i depends on the domain decomposition; the kernel
// must not let that choice change a single bit.
TEST(PolyhedronOverlapGradients, SwappingTheParticlesChangesNoBit)
{
  std::mt19937_64 rng(7);
  int overlapping = 0;
  for (int i = 0; i < 3000; ++i) {
    const ConvexShape &a = platonic(NAMES[i % 5]), &b = platonic(NAMES[(i / 5) % 5]);
    const Pose pa = random_pose_near(rng, 3.0);
    Pose pb{pa.x + random_pose_near(rng, a.circumradius + b.circumradius).x, PolyTest::random_rotation(rng)};
    // a third of the pairs aligned, half of those offset along one body axis: coplanar faces and
    // ties between the two ways of clipping
    if (i % 3 == 2) pb.q = pa.q;
    if (i % 6 == 5) pb.x = pa.x + pa.q * Vec3(0.6 * (pb.x - pa.x).norm(), 0.0, 0.0);
    const Overlap o = overlap(a, pa, b, pb), swapped = overlap(b, pb, a, pa);
    overlapping += o.volume > 0.0;
    EXPECT_EQ(swapped.volume, o.volume);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(swapped.grad_xA[k], -o.grad_xA[k]);
      EXPECT_EQ(swapped.grad_rotA[k], o.grad_rotB[k]);
      EXPECT_EQ(swapped.grad_rotB[k], o.grad_rotA[k]);
      EXPECT_EQ(swapped.centroid[k], o.centroid[k]);
    }
    EXPECT_EQ(swapped.topology, o.topology);
  }
  EXPECT_GT(overlapping, 500);
}

TEST(PolyhedronOverlapCost, WhatIsNotAskedForIsNotComputedAndTheRestIsTheSameBits)
{
  // the cheaper calls skip the torque and contact sums; what they do compute must not depend on
  // what they skip
  std::mt19937_64 rng(13);
  OverlapCalculator calc;
  int overlapping = 0;
  for (int i = 0; i < 3000; ++i) {
    const ConvexShape &a = platonic(NAMES[i % 5]), &b = platonic(NAMES[(i / 5) % 5]);
    const Pose pa = random_pose_near(rng, 3.0);
    const Pose pb{pa.x + random_pose_near(rng, a.circumradius + b.circumradius).x, PolyTest::random_rotation(rng)};
    Overlap all, torques, gradient, volume;
    const bool hit = calc.compute(a, pa, b, pb, all, WANT_ALL);
    EXPECT_EQ(calc.compute(a, pa, b, pb, torques, WANT_GRADIENT | WANT_TORQUE), hit);
    EXPECT_EQ(calc.compute(a, pa, b, pb, gradient, WANT_GRADIENT), hit);
    EXPECT_EQ(calc.compute(a, pa, b, pb, volume, WANT_VOLUME), hit);
    overlapping += hit;
    for (const Overlap *o : {&torques, &gradient, &volume}) EXPECT_EQ(o->volume, all.volume);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(torques.grad_xA[k], all.grad_xA[k]);
      EXPECT_EQ(gradient.grad_xA[k], all.grad_xA[k]);
      EXPECT_EQ(torques.grad_rotA[k], all.grad_rotA[k]);
      EXPECT_EQ(torques.grad_rotB[k], all.grad_rotB[k]);
      EXPECT_EQ(gradient.grad_rotA[k], 0.0);
      EXPECT_EQ(volume.grad_xA[k], 0.0);
      EXPECT_EQ(torques.centroid[k], 0.0);
    }
    EXPECT_EQ(torques.topology, Topology::NONE);
  }
  EXPECT_GT(overlapping, 500);
}

TEST(PolyhedronOverlapCost, CallsAfterTheFirstOnTheSameShapesAllocateNothing)
{
  std::vector<std::pair<Pose, Pose>> poses;
  std::mt19937_64 rng(11);
  for (int i = 0; i < 400; ++i) {
    const Pose pa = random_pose_near(rng, 3.0);
    poses.push_back({pa, Pose{pa.x + random_pose_near(rng, 2.5).x, PolyTest::random_rotation(rng)}});
  }
  OverlapCalculator calc;
  Overlap o;
  auto all_pairs = [&] {
    int overlapping = 0;
    for (const char *na : NAMES)
      for (const char *nb : NAMES)
        for (const auto &p : poses) overlapping += calc.compute(platonic(na), p.first, platonic(nb), p.second, o);
    return overlapping;
  };
  const int warm = all_pairs();
  const long before = allocations;
  EXPECT_EQ(all_pairs(), warm);
  EXPECT_EQ(allocations - before, 0);
  EXPECT_GT(warm, 1000);
}

TEST(PolyhedronOverlapContinuity, ScriptedPathsAcrossTopologyChanges)
{
  // A tetrahedron sweeps past and rotates against a cube: vertex-face, edge-face, edge-edge and
  // deeper contacts follow each other. V must change by no more than |dV/ds| ds plus a
  // second-order term, i.e. no jumps.
  const ConvexShape &cube = platonic("cube"), &tet = platonic("tetrahedron");
  const int steps = 4000;
  const double ds = 1.0 / steps;
  OverlapCalculator calc;
  Overlap prev, cur;
  for (int path = 0; path < 2; ++path) {
    double worst = 0.0;
    for (int i = 0; i <= steps; ++i) {
      const double s = i * ds;
      const Pose pb = path == 0 ? at(Vec3(1.2 - 0.6 * s, 0.8 * s - 0.4, 0.1), axis_angle(0.3, Vec3(1, 1, 0)))
                                : at(Vec3(1.0, 0.05, 0.1), axis_angle(2 * M_PI * s, Vec3(0.2, 1, 0.3)));
      calc.compute(cube, at(Vec3::Zero()), tet, pb, cur);
      if (i > 0) {
        const double dv = std::abs(cur.volume - prev.volume);
        const double slope = std::max({prev.grad_xA.norm(), prev.grad_rotB.norm(), cur.grad_xA.norm(),
                                       cur.grad_rotB.norm()});
        worst = std::max(worst, dv / ((slope + 1e-3) * ds * 7.0));
      }
      prev = cur;
    }
    EXPECT_LT(worst, 1.0) << "path " << path;
  }
}
