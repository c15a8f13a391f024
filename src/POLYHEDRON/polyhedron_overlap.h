/* -*- c++ -*- ----------------------------------------------------------
   POLYHEDRON package for LAMMPS: soft frictionless rigid convex polyhedra.
   Geometry kernel (plain C++17 + Eigen, no LAMMPS types).

   Exact intersection of two convex polyhedra in arbitrary poses: volume V,
   its translational and rotational gradients, centroid, contact depth,
   normal and contact topology.

   Rejection first, cheapest first: bounding spheres; a face plane of A with
   B's bounding sphere outside (before B's rotation is even formed), then of B
   with A's; each shape's facing plane (the one the other's centre lies
   farthest outside of) against the other's vertices.

   Method: A∩B is one shape, x, clipped by the half-spaces of the other, y,
   one plane at a time, on a vertex graph of degree 3 (as in r3d, Powell &
   Abel 2015), with every face labelled by the face of x or the plane of y it
   lies in. x is the shape that reaches less far past the other's facing
   plane, so a vertex poking into a face is cut along its own short edges;
   y's planes go in order of how far x's centroid lies outside them, so the
   first cut (y's facing plane, whose distances the rejection test already
   measured) of a shallow contact leaves a small piece and later planes only
   test its few vertices (or, for y with many planes, miss its bounding
   sphere). Scratch buffers are sized once per shape pair, never per call.
   Each face f of x∩y
   contributes its area A_f and centroid c_f; with a point r inside
       V         = 1/3 Σ_f A_f (d_f - n_f·r)       (d_f, n_f: exact face plane)
       dV/dx_x   = Σ_{f in x} A_f n_f              (outward normals)
       dV/dθ_x   = Σ_{f in x} A_f (c_f - x_x) × n_f,  and for y with y's faces,
   which is t × dV/dx_x - dV/dθ_x since over the closed surface of x∩y the
   area vectors and their moments sum to zero. All are summed in one pass
   over the polytope's vertex slots, no face stored (integrate()), or, when
   x∩y is a tetrahedron (most shallow contacts of tetrahedra and cubes), over
   its four faces (integrate_tetrahedron()). Work
   happens in x's body frame, where its vertices are exact.

   Degeneracies: signed distances within SNAP_TOLERANCE of a plane count as
   zero and such vertices are kept. A plane that has no vertex strictly inside
   empties the intersection, so touching faces give V = 0 exactly; a face of x
   lying in a plane of y is kept as x's (that plane cuts nothing), so flush
   faces are counted once. Swapping A and B changes no bit of the answer.
------------------------------------------------------------------------- */

#ifndef POLYHEDRON_OVERLAP_H
#define POLYHEDRON_OVERLAP_H

#include "polyhedron_rotation.h"
#include "polyhedron_shape.h"

#include <Eigen/Geometry>

#include <utility>
#include <vector>

namespace PolyGeom {

using Mat3 = Eigen::Matrix3d;

// Above this many of the other's planes to clip by, a sphere about the first cut's piece culls
// the planes that cannot cut it.
constexpr int CULL_MIN_PLANES = 8;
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
  // Sums over the clipped polytope's surface, x frame.
  struct Integrals {
    double volume = 0.0;
    Vec3 grad = Vec3::Zero();     // dV/dx_x
    Vec3 rot_x = Vec3::Zero();    // dV/dθ_x about x's centre
    Vec3 ref = Vec3::Zero();      // a point inside: the vertex mean
    Vec3 moment = Vec3::Zero();   // first moment of the volume about ref (contact geometry only)
  };
  enum class Cut { NONE, CLIPPED, EMPTY };

  bool sphere_outside_a_plane(const ConvexShape &own, const Vec3 &t, double other_radius, double *centre_out,
                              int &facing) const;
  double reach_past_plane(const ConvexShape &own, int facing, const double *centre_out, const Mat3 &r,
                          const ConvexShape &other, double *dist) const;
  void reserve_for(const ConvexShape &a, const ConvexShape &b);
  bool clip_by_planes(const ConvexShape &x, const ConvexShape &y, const Mat3 &r, const double *x_out, int facing,
                      const double *facing_dist);
  static void bounding_sphere(const GraphVertex *poly, int size, Vec3 &centre, double &radius);
  template <class Distance> Cut clip(const GraphVertex *src, int &size, GraphVertex *dst, int label, Distance distance);
  void link_caps(GraphVertex *poly, int first_new, int n);
  template <bool CONTACT, bool TORQUE> void integrate(Integrals &sums);
  void integrate_tetrahedron(Integrals &sums, bool torque, bool contact);
  void collect_faces();
  Topology classify(const ConvexShape &x, const ConvexShape &y, const Vec3 &normal, double area);

  double snap_ = 0.0;
  bool compute_snapped(const ConvexShape &a, const Pose &pa, const ConvexShape &b, const Pose &pb, Overlap &out,
                       unsigned want, double snap_tolerance);
  // Scratch sized for the largest pair met so far (reserve_for): labels_ face labels, capacity_ vertices.
  std::size_t labels_ = 0;
  int capacity_ = 0;
  std::vector<double> centre_out_a_, centre_out_b_;    // the other's centre outside each face plane
  std::vector<double> past_facing_a_, past_facing_b_;  // each vertex outside the other's facing plane
  const ConvexShape *x_ = nullptr;  // the shape being clipped
  int nfy_ = 0;                     // y's face count
  std::vector<Vec3> ny_;            // y's normals, x frame
  std::vector<double> dy_;          // y's offsets, x frame
  std::vector<std::pair<double, int>> order_;    // (x's centre outside the plane, plane of y), clipping order
  std::vector<GraphVertex> work_[2];             // the clipped polytope, alternating buffers
  std::vector<double> dist_;
  std::vector<int> remap_;
  std::vector<int> leaving_;                     // [face label]: new vertex where that face leaves the cut, or -1
  const GraphVertex *poly_ = nullptr;            // x ∩ y, npoly_ vertices
  int npoly_ = 0;
  std::vector<Vec3> rel_;                        // its vertices relative to their mean
  std::vector<double> face_area2_;               // [face label]: twice the area of that face (contact only)
  std::vector<std::pair<int, double>> faces_;    // the first nfaces_: (label, area) of x ∩ y's faces
  int nfaces_ = 0;
  std::vector<int> faces_x_, faces_y_;           // faces carrying the contact, for its topology
};

}    // namespace PolyGeom

#endif
