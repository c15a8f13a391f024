// Shape library: properties against closed forms, every validation failure, readers.
#include "polyhedron_shape.h"
#include "shape_corpus.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

using namespace PolyGeom;
using PolyTest::platonic;
using ::testing::HasSubstr;

namespace {

struct ClosedForm {
  const char *name;
  int nv, nf, ne;
  double edge_for_unit_volume, circumradius_per_edge, area_per_edge2, sphericity;
};

const double SQ5 = std::sqrt(5.0);
const ClosedForm PLATONIC[] = {
    {"tetrahedron", 4, 4, 6, std::cbrt(6.0 * std::sqrt(2.0)), std::sqrt(6.0) / 4, std::sqrt(3.0), 0.671},
    {"cube", 8, 6, 12, 1.0, std::sqrt(3.0) / 2, 6.0, 0.806},
    {"octahedron", 6, 8, 12, std::cbrt(3.0 / std::sqrt(2.0)), 1 / std::sqrt(2.0), 2 * std::sqrt(3.0), 0.846},
    {"dodecahedron", 20, 12, 30, std::cbrt(4.0 / (15 + 7 * SQ5)), std::sqrt(3.0) * (1 + SQ5) / 4,
     3 * std::sqrt(25 + 10 * SQ5), 0.910},
    {"icosahedron", 12, 20, 30, std::cbrt(12.0 / (5 * (3 + SQ5))), std::sqrt(10 + 2 * SQ5) / 4,
     5 * std::sqrt(3.0), 0.939},
};

ConvexShape parse(const std::string &text)
{
  std::istringstream in(text);
  return read_shape_library(in, "test.poly").front();
}

std::string failure(const std::string &text)
{
  try {
    parse(text);
  } catch (const ShapeError &e) {
    return e.what();
  }
  return "no error";
}

const char *CUBE_VERTICES = "vertices 8\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n";
const char *CUBE_FACES = "faces 6\n4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";

std::string cube_with(const std::string &vertices, const std::string &faces)
{
  return "shape box\n" + vertices + faces;
}

}    // namespace

TEST(PolyhedronShape, PlatonicSolidsMatchClosedForms)
{
  for (const auto &c : PLATONIC) {
    SCOPED_TRACE(c.name);
    const ConvexShape &s = platonic(c.name);
    EXPECT_EQ((int) s.vertices.size(), c.nv);
    EXPECT_EQ((int) s.faces.size(), c.nf);
    EXPECT_EQ((int) s.edges.size(), c.ne);
    EXPECT_NEAR(s.volume, 1.0, 1e-14);
    const double a = c.edge_for_unit_volume;
    EXPECT_NEAR(s.circumradius, c.circumradius_per_edge * a, 1e-14);
    EXPECT_NEAR(s.area, c.area_per_edge2 * a * a, 1e-13);
    EXPECT_NEAR(s.sphericity, c.sphericity, 5e-4);
    for (const auto &e : s.edges) EXPECT_NEAR((s.vertices[e.vertex[0]] - s.vertices[e.vertex[1]]).norm(), a, 1e-14);
  }
}

TEST(PolyhedronShape, TheShapesBeyondThePaperMatchClosedForms)
{
  // potentials/beyond.poly: a truncated tetrahedron (edge a, V = 23 sqrt(2) a^3 / 12, area
  // 7 sqrt(3) a^2, circumradius sqrt(22) a / 4) and a cuboid s x s x 2s, both of unit volume
  std::ifstream in(std::string(POLYHEDRON_POTENTIALS_DIR) + "/beyond.poly");
  const std::vector<ConvexShape> shapes = read_shape_library(in, "beyond.poly");
  ASSERT_EQ(shapes.size(), 2u);
  const double sphere_area = std::cbrt(M_PI) * std::cbrt(36.0);    // of the unit-volume sphere
  const ConvexShape &t = shapes[0];
  const double a = std::cbrt(12.0 / (23.0 * std::sqrt(2.0)));
  EXPECT_EQ(t.name, "truncated_tetrahedron");
  EXPECT_EQ((int) t.vertices.size(), 12);
  EXPECT_EQ((int) t.faces.size(), 8);
  EXPECT_EQ((int) t.edges.size(), 18);
  EXPECT_NEAR(t.volume, 1.0, 1e-14);
  EXPECT_NEAR(t.area, 7.0 * std::sqrt(3.0) * a * a, 1e-13);
  EXPECT_NEAR(t.circumradius, std::sqrt(22.0) * a / 4.0, 1e-14);
  EXPECT_NEAR(t.sphericity, sphere_area / t.area, 1e-13);
  for (const auto &e : t.edges) EXPECT_NEAR((t.vertices[e.vertex[0]] - t.vertices[e.vertex[1]]).norm(), a, 1e-14);
  const ConvexShape &c = shapes[1];
  const double side = std::cbrt(0.5);
  EXPECT_EQ(c.name, "cuboid");
  EXPECT_EQ((int) c.faces.size(), 6);
  EXPECT_NEAR(c.volume, 1.0, 1e-14);
  EXPECT_NEAR(c.area, 10.0 * side * side, 1e-13);
  EXPECT_NEAR(c.circumradius, std::sqrt(6.0) * side / 2.0, 1e-14);
  int long_edges = 0;
  for (const auto &e : c.edges)
    long_edges += std::fabs((c.vertices[e.vertex[0]] - c.vertices[e.vertex[1]]).norm() - 2.0 * side) < 1e-14;
  EXPECT_EQ(long_edges, 4);
}

TEST(PolyhedronShape, CentroidMovesToOriginAndPlanesAreOutward)
{
  const ConvexShape s = parse(cube_with(CUBE_VERTICES, CUBE_FACES));
  EXPECT_NEAR(s.volume, 1.0, 1e-15);
  Vec3 mean = Vec3::Zero();
  for (const Vec3 &v : s.vertices) mean += v;
  EXPECT_LT((mean / 8.0).norm(), 1e-15);
  for (std::size_t f = 0; f < s.faces.size(); ++f) {
    EXPECT_NEAR(s.offsets[f], 0.5, 1e-15);
    for (int v : s.faces[f]) EXPECT_NEAR(s.normals[f].dot(s.vertices[v]), s.offsets[f], 1e-15);
  }
  EXPECT_NEAR(s.inradius, 0.5, 1e-15);
}

TEST(PolyhedronShape, ValidationFailuresNameTheCulprit)
{
  EXPECT_THAT(failure(cube_with(CUBE_VERTICES, "faces 5\n4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n")),
              HasSubstr("not closed"));
  EXPECT_THAT(failure(cube_with(CUBE_VERTICES, "faces 6\n4 0 1 2 3\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n")),
              HasSubstr("inconsistently oriented"));
  EXPECT_THAT(failure(cube_with(CUBE_VERTICES, "faces 6\n4 1 2 3 0\n4 7 6 5 4\n4 4 5 1 0\n4 5 6 2 1\n4 6 7 3 2\n4 7 4 0 3\n")),
              HasSubstr("oriented inward"));
  EXPECT_THAT(failure(cube_with("vertices 8\n0 0 0\n1 0 0\n1 1 0.01\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n", CUBE_FACES)),
              HasSubstr("shape 'box': face 0 is not planar"));
  EXPECT_THAT(failure(cube_with("vertices 8\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n0.5 0.5 0.8\n0 1 1\n",
                                "faces 10\n4 0 3 2 1\n4 0 1 5 4\n4 3 0 4 7\n3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 4 5 6\n3 4 6 7\n4 0 0 0 0\n")),
              HasSubstr("lists vertex 0 twice"));
  EXPECT_THAT(failure(cube_with("vertices 8\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n0.5 0.5 0.8\n0 1 1\n",
                                "faces 9\n4 0 3 2 1\n4 0 1 5 4\n4 3 0 4 7\n3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 4 5 6\n3 4 6 7\n")),
              HasSubstr("not convex"));
  EXPECT_THAT(failure(cube_with("vertices 9\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n0 0 0\n", CUBE_FACES)),
              HasSubstr("vertices 0 and 8 coincide"));
  EXPECT_THAT(failure(cube_with("vertices 9\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n5 5 5\n", CUBE_FACES)),
              HasSubstr("vertex 8 is not used"));
  EXPECT_THAT(failure(cube_with(CUBE_VERTICES, "faces 6\n4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 9\n")),
              HasSubstr("face 5 refers to vertex 9"));
  EXPECT_THAT(failure("shape flat\nvertices 4\n0 0 0\n1 0 0\n0 1 0\n1 1 0\nfaces 4\n3 0 1 2\n3 0 2 1\n3 1 3 2\n3 1 2 3\n"),
              HasSubstr("test.poly"));
  EXPECT_THAT(failure("shape box\nvertices 8\n0 0 zero\n"), HasSubstr("line 3: expected a finite number, found 'zero'"));
  EXPECT_THAT(failure("shape box\nvertices 8\n0 0 0\n"), HasSubstr("file ends"));
  EXPECT_THAT(failure("solid box\n"), HasSubstr("line 1: expected 'shape NAME'"));
  EXPECT_THAT(failure(cube_with(CUBE_VERTICES, CUBE_FACES) + cube_with(CUBE_VERTICES, CUBE_FACES)),
              HasSubstr("defined twice"));
  EXPECT_THAT(failure(cube_with(CUBE_VERTICES, CUBE_FACES)), HasSubstr("no error"));
}

TEST(PolyhedronShape, TriangulatedOffMergesCoplanarFaces)
{
  std::ostringstream off;
  off << "OFF\n# a unit cube split into 12 triangles\n8 12 0\n";
  off << "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n";
  off << "3 0 3 2\n3 0 2 1\n3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n";
  std::istringstream in(off.str());
  const ConvexShape s = read_off(in, "cube.off", "cube");
  EXPECT_EQ(s.faces.size(), 6u);
  EXPECT_EQ(s.edges.size(), 12u);
  EXPECT_NEAR(s.volume, 1.0, 1e-15);
  EXPECT_NEAR(s.sphericity, platonic("cube").sphericity, 1e-14);
}

TEST(PolyhedronShape, RandomHullsAreValidAndMatchQhullVolume)
{
  std::mt19937_64 rng(20261212);
  for (int i = 0; i < 20; ++i) {
    const ConvexShape s = PolyTest::random_hull(rng, 8 + 3 * i, "hull");
    Pose p;
    EXPECT_NEAR(PolyTest::oracle_volume(s, p, s, p), s.volume, 1e-12);
  }
}

namespace {

// The clipper's degree-3 graph: symmetric links, each face traversed consistently from both ends
// of an edge, sum(deg - 2) vertices, and fans about each face's vertices reproduce area x normal.
void expect_consistent_graph(const ConvexShape &s)
{
  const auto &g = s.graph;
  int expected = 0;
  for (std::size_t v = 0; v < s.vertices.size(); ++v) {
    int degree = 0;
    for (const auto &loop : s.faces) degree += (int) std::count(loop.begin(), loop.end(), (int) v);
    expected += degree - 2;
  }
  ASSERT_EQ((int) g.size(), expected) << s.name;
  std::vector<Vec3> area2(s.faces.size(), Vec3::Zero());
  std::vector<int> apex(s.faces.size(), -1);
  for (int v = 0; v < (int) g.size(); ++v)
    for (int k = 0; k < 3; ++k) {
      const int w = g[v].nbr[k];
      ASSERT_GE(w, 0) << s.name;
      ASSERT_LT(w, (int) g.size()) << s.name;
      const auto &back = g[w].nbr;
      const int j = (int) (std::find(back.begin(), back.end(), v) - back.begin());
      ASSERT_LT(j, 3) << s.name << ": vertex " << v << " is not a neighbour of its neighbour " << w;
      EXPECT_EQ(g[w].face[(j + 2) % 3], g[v].face[k]) << s.name << ": face of edge " << v << "->" << w;
      EXPECT_NE(g[v].face[k], g[v].face[(k + 1) % 3]) << s.name;
      const int f = g[v].face[k];
      if (apex[f] < 0) apex[f] = v;
      area2[f] += (g[v].pos - g[apex[f]].pos).cross(g[w].pos - g[apex[f]].pos);
    }
  for (std::size_t f = 0; f < s.faces.size(); ++f)
    EXPECT_NEAR((0.5 * area2[f] - s.face_areas[f] * s.normals[f]).norm(), 0.0, 1e-12) << s.name << " face " << f;
}

}    // namespace

TEST(PolyhedronShape, DegreeThreeGraphIsConsistent)
{
  for (const ConvexShape &s : PolyTest::platonic_solids()) expect_consistent_graph(s);
  EXPECT_EQ(PolyTest::platonic("icosahedron").graph.size(), 36u);    // 12 vertices of degree 5
  std::mt19937_64 rng(11);
  for (int i = 0; i < 20; ++i) expect_consistent_graph(PolyTest::random_hull(rng, 8 + 3 * i, "hull"));
}

TEST(PolyhedronShape, ObjExportListsEveryVertexAndFace)
{
  const std::string obj = to_obj(platonic("dodecahedron"));
  EXPECT_EQ(std::count(obj.begin(), obj.end(), '\n'), 2 + 20 + 12);
  EXPECT_THAT(obj, HasSubstr("f 4 2 1 3 7"));
}
