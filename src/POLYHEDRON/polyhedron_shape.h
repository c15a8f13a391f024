/* -*- c++ -*- ----------------------------------------------------------
   POLYHEDRON package for LAMMPS: soft frictionless rigid convex polyhedra.
   Geometry kernel (plain C++17 + Eigen, no LAMMPS types).

   A convex polyhedron in its body frame, validated and centred on its centroid,
   and the readers for the two shape formats we accept: POLYHEDRON shape
   libraries (.poly, see doc/polyhedron_shape_format.rst) and OFF files.
------------------------------------------------------------------------- */

#ifndef POLYHEDRON_SHAPE_H
#define POLYHEDRON_SHAPE_H

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

namespace PolyGeom {

using Vec3 = Eigen::Vector3d;

// Any defect of a shape description; what() names file, shape and face or vertex.
class ShapeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Relative tolerance (times the circumradius) for planarity, convexity and duplicate vertices.
constexpr double SHAPE_TOLERANCE = 1.0e-9;

struct Edge {
  std::array<int, 2> vertex;    // vertex indices
  std::array<int, 2> face;      // the two faces meeting at the edge
};

// A vertex of the shape's surface graph in which every vertex has degree 3 (the form the
// polytope clipper works on): a vertex where k > 3 faces meet becomes k - 2 coincident vertices
// joined by edges of zero length.
struct GraphVertex {
  Vec3 pos;
  std::array<int, 3> nbr;     // neighbours, counter-clockwise seen from outside
  std::array<int, 3> face;    // face[i] lies between nbr[i] and nbr[(i + 1) % 3]
};

struct ConvexShape {
  std::string name;
  std::vector<Vec3> vertices;             // body frame, centroid at the origin
  std::vector<std::vector<int>> faces;    // vertex loops, counter-clockwise seen from outside
  std::vector<Vec3> normals;              // outward unit normal of each face
  std::vector<double> offsets;            // face plane: normals[f].dot(x) == offsets[f]
  std::vector<double> face_areas;
  std::vector<Edge> edges;
  std::vector<GraphVertex> graph;         // degree-3 surface graph
  std::vector<int> graph_vertex;          // the vertex each graph vertex sits on
  double volume = 0.0;
  double area = 0.0;
  double circumradius = 0.0;    // largest vertex distance from the centroid
  double inradius = 0.0;        // smallest face distance from the centroid
  double sphericity = 0.0;      // surface area of the equal-volume sphere over the area
};

// Validates a vertex/face description and derives all properties of the shape.
// Coplanar neighbouring faces (a triangulated OFF mesh) are merged into one face.
// `where` prefixes every error message (for instance "file 'x.poly' shape 'cube'").
ConvexShape make_shape(const std::string &name, std::vector<Vec3> vertices,
                       const std::vector<std::vector<int>> &faces, const std::string &where);

// All shapes of a POLYHEDRON shape library; `filename` is used in error messages.
std::vector<ConvexShape> read_shape_library(std::istream &in, const std::string &filename);

// One shape from an OFF file, named `name`.
ConvexShape read_off(std::istream &in, const std::string &filename, const std::string &name);

// Affine copy scaled by `factor` about the centroid.
ConvexShape scaled(const ConvexShape &shape, double factor);

// Wavefront OBJ text of the shape's surface (for OVITO and other viewers).
std::string to_obj(const ConvexShape &shape);

}    // namespace PolyGeom

#endif
