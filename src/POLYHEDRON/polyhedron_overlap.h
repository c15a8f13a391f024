/* -*- c++ -*- ----------------------------------------------------------
   POLYHEDRON package for LAMMPS: soft frictionless rigid convex polyhedra.
   Geometry kernel (plain C++17 + Eigen, no LAMMPS types).

   Exact intersection of two convex polyhedra in arbitrary poses: volume V,
   its translational and rotational gradients, centroid, contact depth,
   normal and contact topology.

   Method: the boundary of A∩B is (faces of A clipped to B) ∪ (faces of B
   clipped to A). Each clipped face f contributes its area A_f and centroid
   c_f; with a reference point r inside the intersection
       V         = 1/3 Σ_f A_f (d_f - n_f·r)       (d_f, n_f: exact face plane)
       dV/dx_A   = Σ_{f in A} A_f n_f              (outward normals)
       dV/dθ_A   = Σ_{f in A} A_f (c_f - x_A) × n_f
   Work happens in A's body frame so A's planes are exact.

   Degeneracies: signed distances within SNAP_TOLERANCE of a plane count as
   zero. A face lying in a plane of the other particle is kept for A and dropped
   for B, so coplanar faces are counted once; particles whose face planes
   separate them up to that tolerance (touching faces) have V = 0 exactly.
------------------------------------------------------------------------- */

#ifndef POLYHEDRON_OVERLAP_H
#define POLYHEDRON_OVERLAP_H

#include "polyhedron_rotation.h"
#include "polyhedron_shape.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <utility>
#include <vector>

namespace PolyGeom {

using Mat3 = Eigen::Matrix3d;

// Signed distances this close to a plane, relative to the sum of circumradii, count as zero.
constexpr double SNAP_TOLERANCE = 1.0e-14;
// A face takes part in the contact topology when its share of the normal-projected contact
// area exceeds this fraction.
constexpr double TOPOLOGY_AREA_FRACTION = 1.0e-2;

struct Pose {
  Vec3 x = Vec3::Zero();                 // centroid, space frame
  Quat q = Quat::Identity();             // unit quaternion, body to space
};

enum class Topology { NONE = 0, VERTEX_FACE, EDGE_EDGE, EDGE_FACE, FACE_FACE, OTHER };
constexpr int NUM_TOPOLOGIES = 6;
const char *topology_name(Topology t);

// What the caller needs beyond the volume; the rest is not computed.
enum Want : unsigned {
  WANT_VOLUME = 0,
  WANT_GRADIENT = 1u << 0,    // grad_xA
  WANT_TORQUE = 1u << 1,      // grad_rotA, grad_rotB
  WANT_CONTACT = 1u << 2,     // centroid, area, depth, normal, topology
  WANT_ALL = WANT_GRADIENT | WANT_TORQUE | WANT_CONTACT
};

struct Overlap {
  double volume = 0.0;
  Vec3 grad_xA = Vec3::Zero();      // dV/dx_A; dV/dx_B = -grad_xA
  Vec3 grad_rotA = Vec3::Zero();    // dV/dθ_A, small rotation of A about its centroid (space frame)
  Vec3 grad_rotB = Vec3::Zero();    // dV/dθ_B
  Vec3 centroid = Vec3::Zero();     // of A∩B, space frame
  double area = 0.0;                // normal-projected contact area |grad_xA|
  double depth = 0.0;               // V / area
  Vec3 normal = Vec3::Zero();       // unit, pointing from A into B
  Topology topology = Topology::NONE;
};

// Holds scratch buffers so that repeated calls allocate nothing; one per thread.
class OverlapCalculator {
 public:
  // Returns true and fills `out` when A and B overlap with V > 0; otherwise out is zeroed.
  bool compute(const ConvexShape &a, const Pose &pa, const ConvexShape &b, const Pose &pb,
               Overlap &out, unsigned want = WANT_ALL);

  // Volume only; the cheapest call.
  double volume(const ConvexShape &a, const Pose &pa, const ConvexShape &b, const Pose &pb);

 private:
  struct ClippedFace {
    int face;          // face index in its own shape
    bool of_a;         // face of A (else of B)
    double area;
    Vec3 centroid;     // A frame
    Vec3 normal;       // A frame
    double offset;     // plane offset, A frame
  };

  bool select_planes(const Vec3 &t);
  bool separated_by_face_planes(const Vec3 &t);
  std::pair<double, double> tabulate(const Vec3 &n, double d, const std::vector<Vec3> &vertices, double *row,
                                     std::uint64_t *out, int words) const;
  void clip_faces(const ConvexShape &own, const std::vector<Vec3> &own_vertices, const std::vector<int> &faces,
                  const std::vector<Vec3> &own_normals, const std::vector<double> &own_offsets,
                  const std::vector<int> &planes, const std::vector<Vec3> &other_normals,
                  const std::vector<double> &other_offsets, const std::vector<double> &dist,
                  const std::vector<std::uint64_t> &masks, bool of_a);
  void clip_polygon(std::vector<Vec3> &poly, const Vec3 &n, double d, bool have_distances);
  Topology classify(const ConvexShape &a, const ConvexShape &b, const Vec3 &normal, double area) const;

  double snap_ = 0.0;
  Mat3 rab_;                        // B body frame -> A body frame
  std::vector<int> planes_a_, planes_b_;    // planes that cut the other's bounding sphere
  std::vector<int> faces_a_, faces_b_;      // faces that can bound the intersection
  std::vector<int> cutting_;                // planes that cut the face being clipped
  std::vector<Vec3> vb_;            // B's vertices, A frame
  std::vector<Vec3> nb_;            // B's normals, A frame
  std::vector<double> db_;          // B's offsets, A frame
  std::vector<double> dist_b_in_a_, dist_a_in_b_;    // [plane * nvert + vert], snapped, candidate rows only
  // per candidate plane two vertex bit sets: distance > 0, then distance >= 0
  std::vector<std::uint64_t> masks_b_in_a_, masks_a_in_b_;
  std::vector<double> reach_a_, reach_b_;    // largest distance of the other's vertices, per candidate plane
  std::vector<Vec3> poly_, scratch_;
  std::vector<double> pdist_;
  std::vector<ClippedFace> clipped_;
  const ConvexShape *a_ = nullptr, *b_ = nullptr;
};

}    // namespace PolyGeom

#endif
