/* ----------------------------------------------------------------------
   POLYHEDRON package for LAMMPS: soft frictionless rigid convex polyhedra.
   Geometry kernel: intersection of two convex polyhedra (see the header).
------------------------------------------------------------------------- */

#include "polyhedron_overlap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace PolyGeom {

const char *topology_name(Topology t)
{
  switch (t) {
    case Topology::NONE: return "none";
    case Topology::VERTEX_FACE: return "vertex-face";
    case Topology::EDGE_EDGE: return "edge-edge";
    case Topology::EDGE_FACE: return "edge-face";
    case Topology::FACE_FACE: return "face-face";
    case Topology::OTHER: return "other";
  }
  return "other";
}

namespace {

  inline double snapped(double s, double tol) { return std::abs(s) <= tol ? 0.0 : s; }

  // the one label of `faces` that `other` does not hold (two vertices of a tetrahedron share two)
  int label_missing_from(const std::array<int, 3> &faces, const std::array<int, 3> &other)
  {
    for (const int label : faces)
      if (std::find(other.begin(), other.end(), label) == other.end()) return label;
    return faces[2];
  }

  enum class Feature { FACE, EDGE, VERTEX, COMPLEX };

  // Which feature of a shape a set of its faces surrounds.
  Feature feature_of(const ConvexShape &shape, const std::vector<int> &faces)
  {
    if (faces.size() == 1) return Feature::FACE;
    int common = 0;    // vertices shared by all the faces
    for (int v : shape.faces[faces[0]]) {
      bool in_all = true;
      for (std::size_t i = 1; i < faces.size() && in_all; ++i) {
        const auto &loop = shape.faces[faces[i]];
        in_all = std::find(loop.begin(), loop.end(), v) != loop.end();
      }
      common += in_all;
    }
    if (faces.size() == 2 && common == 2) return Feature::EDGE;
    if (faces.size() >= 3 && common == 1) return Feature::VERTEX;
    return Feature::COMPLEX;
  }

  Topology combine(Feature fa, Feature fb)
  {
    if (fa > fb) std::swap(fa, fb);
    if (fa == Feature::FACE && fb == Feature::FACE) return Topology::FACE_FACE;
    if (fa == Feature::FACE && fb == Feature::EDGE) return Topology::EDGE_FACE;
    if (fa == Feature::FACE && fb == Feature::VERTEX) return Topology::VERTEX_FACE;
    if (fa == Feature::EDGE && fb == Feature::EDGE) return Topology::EDGE_EDGE;
    return Topology::OTHER;
  }

}    // namespace

/* ---------------------------------------------------------------------- */

bool OverlapCalculator::compute(const ConvexShape &a, const Pose &pa, const ConvexShape &b,
                                const Pose &pb, Overlap &out, unsigned want)
{
  // Finely faceted shapes (>= 1000 vertices) can meet a cut whose rounding leaves a face crossing
  // it more than twice; coarser snapping of the distances (still 1e-8 of the circumradii at most)
  // resolves that. Every other pose keeps the first, exact answer bit for bit.
  for (const double coarser : {1.0, 1.0e3, 1.0e6}) {
    try {
      return compute_snapped(a, pa, b, pb, out, want, coarser * SNAP_TOLERANCE);
    } catch (const std::logic_error &) {
      if (coarser == 1.0e6) throw;
    }
  }
  return false;
}

bool OverlapCalculator::compute_snapped(const ConvexShape &a, const Pose &pa, const ConvexShape &b, const Pose &pb,
                                        Overlap &out, unsigned want, double snap_tolerance)
{
  out = Overlap();
  const double rsum = a.circumradius + b.circumradius;
  const Vec3 dx = pb.x - pa.x;
  if (dx.squaredNorm() >= rsum * rsum) return false;
  reserve_for(a, b);

  // Each quantity is computed the same way whichever shape is called A (the transpose of
  // ra^T rb is rb^T ra bit for bit), so swapping A and B gives bitwise the same answer.
  // A plane with the other's bounding sphere outside, or the plane the other's centre lies
  // farthest outside of with all the other's vertices on or outside it, separates the pair; each
  // part of the relative pose is formed only once the cheaper tests have not separated it.
  snap_ = snap_tolerance * rsum;
  int facing_a, facing_b;
  const Mat3 ra = pa.q.toRotationMatrix(), rb = pb.q.toRotationMatrix();
  const Vec3 ta = ra.transpose() * dx;         // B's centre, A frame
  const Vec3 tb = -(rb.transpose() * dx);      // A's centre, B frame
  if (sphere_outside_a_plane(a, ta, b.circumradius, centre_out_a_.data(), facing_a)) return false;
  if (sphere_outside_a_plane(b, tb, a.circumradius, centre_out_b_.data(), facing_b)) return false;
  const Mat3 rab = ra.transpose() * rb;        // B body frame -> A body frame
  const Mat3 rba = rab.transpose();            // evaluated once: both reaches and the cuts use it
  const double reach_b = reach_past_plane(a, facing_a, centre_out_a_.data(), rba, b, past_facing_b_.data());
  if (reach_b <= snap_) return false;
  const double reach_a = reach_past_plane(b, facing_b, centre_out_b_.data(), rab, a, past_facing_a_.data());
  if (reach_a <= snap_) return false;

  // clip the shape that reaches less far past the other's facing plane: the first cut then leaves
  // a small piece, and a vertex poking into a face is cut along its own, short edges
  const bool clip_b = reach_b < reach_a || (reach_b == reach_a && std::lexicographical_compare(
                                                                      pb.x.data(), pb.x.data() + 3, pa.x.data(), pa.x.data() + 3));
  const ConvexShape &x = clip_b ? b : a, &y = clip_b ? a : b;
  const Vec3 t = clip_b ? tb : ta;
  // x's distances to y's facing plane, when the reach measured them, are the first cut's
  const double *first_cut = (clip_b ? reach_b : reach_a) == HUGE_VAL ? nullptr
                            : clip_b                                 ? past_facing_b_.data()
                                                                     : past_facing_a_.data();
  if (!clip_by_planes(x, y, clip_b ? rba : rab, clip_b ? centre_out_a_.data() : centre_out_b_.data(),
                      clip_b ? facing_a : facing_b, first_cut))
    return false;
  Integrals sums;
  // the torque and contact sums only where asked for
  if (npoly_ == 4)
    integrate_tetrahedron(sums, want & (WANT_TORQUE | WANT_CONTACT), want & WANT_CONTACT);
  else if (want & WANT_CONTACT)
    integrate<true, true>(sums);
  else if (want & WANT_TORQUE)
    integrate<false, true>(sums);
  else
    integrate<false, false>(sums);
  if (!(sums.volume > 0.0)) return false;
  out.volume = sums.volume;

  // The whole surface of x ∩ y has zero total area vector and zero total moment of its area
  // vectors, so y's faces give minus x's: dV/dθ_y about y's centre t is -rot_x + t × grad.
  const Vec3 &grad = sums.grad, &rot_x = sums.rot_x;
  const Mat3 &rx = clip_b ? rb : ra;
  if (want & WANT_TORQUE) {
    const Vec3 rot_y = t.cross(grad) - rot_x;
    out.grad_rotA = rx * (clip_b ? rot_y : rot_x);
    out.grad_rotB = rx * (clip_b ? rot_x : rot_y);
  }
  const Vec3 grad_xa = rx * (clip_b ? -grad : grad);
  if (want & WANT_GRADIENT) out.grad_xA = grad_xa;
  if (want & WANT_CONTACT) {
    out.centroid = (clip_b ? pb.x : pa.x) + rx * (sums.ref + sums.moment / sums.volume);
    out.area = grad.norm();
    if (out.area > 0.0) {
      out.depth = sums.volume / out.area;
      out.normal = grad_xa / out.area;
      out.topology = classify(x, y, grad / out.area, out.area);
    } else {
      out.topology = Topology::OTHER;
    }
  }
  return true;
}

/* ----------------------------------------------------------------------
   grow the scratch buffers to what a pair of these shapes can need: each
   cut leaves a polytope with a degree-3 surface graph and at most one face
   per label (the faces of x and the planes of y), so by Euler's formula at
   most 2 F - 4 vertices for F labels. Buffers only grow, so a run of calls
   on the same shapes allocates nothing, and the per-label arrays keep their
   reset state between calls.
------------------------------------------------------------------------- */

void OverlapCalculator::reserve_for(const ConvexShape &a, const ConvexShape &b)
{
  const std::size_t labels = a.faces.size() + b.faces.size();
  if (labels <= labels_) return;
  labels_ = labels;
  capacity_ = (int) (2 * labels);
  for (auto &w : work_) w.resize(capacity_);
  dist_.resize(capacity_);
  remap_.resize(capacity_);
  centre_out_a_.resize(labels);
  centre_out_b_.resize(labels);
  past_facing_a_.resize(capacity_);    // a shape of F faces has at most 2 F - 4 vertices
  past_facing_b_.resize(capacity_);
  ny_.resize(labels);
  dy_.resize(labels);
  order_.resize(labels);
  rel_.resize(capacity_);
  leaving_.resize(labels, -1);
  face_area2_.resize(labels, 0.0);
  faces_.resize(labels);
}

/* ---------------------------------------------------------------------- */

double OverlapCalculator::volume(const ConvexShape &a, const Pose &pa, const ConvexShape &b,
                                 const Pose &pb)
{
  Overlap out;
  compute(a, pa, b, pb, out, WANT_VOLUME);
  return out.volume;
}

/* ----------------------------------------------------------------------
   signed distance of the other's centre t (own frame) outside each face
   plane of `own` into centre_out; true when the other's bounding sphere lies
   wholly outside one. facing: the plane with t farthest outside.
------------------------------------------------------------------------- */

bool OverlapCalculator::sphere_outside_a_plane(const ConvexShape &own, const Vec3 &t, double other_radius,
                                               double *centre_out, int &facing) const
{
  const int nf = (int) own.faces.size();
  const Vec3 *normals = own.normals.data();
  const double *offsets = own.offsets.data();
  facing = 0;
  double farthest = -HUGE_VAL;    // in a register, not read back from centre_out
  for (int f = 0; f < nf; ++f) {
    const double out = normals[f].dot(t) - offsets[f];
    centre_out[f] = out;
    if (out >= other_radius) return true;
    if (out > farthest) {
      farthest = out;
      facing = f;
    }
  }
  return false;
}

/* ----------------------------------------------------------------------
   how far the other's vertices reach into own's half-space `facing`
   (r: own's frame -> the other's); their signed distances outside the
   plane go to dist. Unbounded, and dist left alone, when the other's centre
   is inside, since no plane of own can then separate.
------------------------------------------------------------------------- */

double OverlapCalculator::reach_past_plane(const ConvexShape &own, int facing, const double *centre_out,
                                           const Mat3 &r, const ConvexShape &other, double *dist) const
{
  if (centre_out[facing] <= 0.0) return HUGE_VAL;
  const Vec3 n = r * own.normals[facing];    // in the other's frame
  const double d = -centre_out[facing];
  const int nv = (int) other.vertices.size();
  const Vec3 *v = other.vertices.data();
  double reach = -HUGE_VAL;
  for (int i = 0; i < nv; ++i) {
    dist[i] = n.dot(v[i]) - d;
    reach = std::max(reach, -dist[i]);
  }
  return reach;
}

/* ----------------------------------------------------------------------
   x ∩ y as x clipped by y's planes (r: y's frame -> x's frame, x_out: x's
   centre outside each plane of y, which is also the plane's offset in x's
   frame, negated, since x's frame is centred on its centroid), taking
   the planes that x's centre lies farthest outside first; the result is
   left in poly_ for integrate(). False when the intersection is empty.
------------------------------------------------------------------------- */

bool OverlapCalculator::clip_by_planes(const ConvexShape &x, const ConvexShape &y, const Mat3 &r,
                                       const double *x_out, int facing, const double *facing_dist)
{
  x_ = &x;
  const int nfy = (int) y.faces.size();
  nfy_ = nfy;
  int nplanes = 0;
  for (int g = 0; g < nfy; ++g) {
    ny_[g] = r * y.normals[g];
    dy_[g] = -x_out[g];    // from y's exact plane: fewer roundings than ny_·t
    if (x_out[g] > -x.circumradius) order_[nplanes++] = {x_out[g], g};    // cuts x's bounding sphere
  }
  std::sort(order_.begin(), order_.begin() + nplanes, [](const auto &p, const auto &q) { return p.first > q.first; });

  const int nfx = (int) x.faces.size();
  const GraphVertex *poly = x.graph.data();
  int size = (int) x.graph.size(), spare = 0;
  Vec3 centre = Vec3::Zero();
  double radius = HUGE_VAL;
  // y's many planes pay for a sphere about the piece left by the first cut, since later planes
  // that it lies inside cannot cut; a handful of planes do not (measured, bench/README.md)
  const bool cull = nplanes > CULL_MIN_PLANES;
  for (int p = 0; p < nplanes; ++p) {
    const int g = order_[p].second;
    const Vec3 &n = ny_[g];
    const double d = dy_[g];
    if (radius != HUGE_VAL && n.dot(centre) - d + radius <= 0.0) continue;
    GraphVertex *dst = work_[spare].data();
    const Cut cut = p == 0 && g == facing && facing_dist
                        ? clip(poly, size, dst, nfx + g, [&](int i) { return facing_dist[x.graph_vertex[i]]; })
                        : clip(poly, size, dst, nfx + g, [&](int i) { return n.dot(poly[i].pos) - d; });
    if (cut == Cut::EMPTY) return false;
    if (cut == Cut::NONE) continue;
    poly = dst;
    spare ^= 1;
    if (cull && radius == HUGE_VAL) bounding_sphere(poly, size, centre, radius);
  }
  poly_ = poly;
  npoly_ = size;
  return true;
}

/* ---------------------------------------------------------------------- */

void OverlapCalculator::bounding_sphere(const GraphVertex *poly, int size, Vec3 &centre, double &radius)
{
  centre = Vec3::Zero();
  for (int i = 0; i < size; ++i) centre += poly[i].pos;
  centre /= (double) size;
  double r2 = 0.0;
  for (int i = 0; i < size; ++i) r2 = std::max(r2, (poly[i].pos - centre).squaredNorm());
  radius = std::sqrt(r2);
}

/* ----------------------------------------------------------------------
   keep the part of polytope src with signed distance distance(i) <= 0 from
   a plane in dst; the cut surface is a new face labelled `label`. Vertices
   on the plane (snapped) are kept.
------------------------------------------------------------------------- */

template <class Distance>
OverlapCalculator::Cut OverlapCalculator::clip(const GraphVertex *src, int &size, GraphVertex *dst, int label,
                                               Distance distance)
{
  const int nsrc = size;
  double *dist = dist_.data();
  int *remap = remap_.data();
  int kept = 0, inside = 0;
  for (int i = 0; i < nsrc; ++i) {
    const double s = snapped(distance(i), snap_);
    dist[i] = s;
    inside += s < 0.0;
    remap[i] = s <= 0.0 ? kept : -1;
    kept += s <= 0.0;
  }
  if (inside == 0) return Cut::EMPTY;
  if (kept == nsrc) return Cut::NONE;
  // kept vertices first, in their order, then a new vertex wherever an edge u-w leaves the
  // half-space; the new vertices' neighbours on the cut are linked below
  int next = kept;
  for (int i = 0; i < nsrc; ++i) {
    if (remap[i] < 0) continue;
    const GraphVertex &u = src[i];
    GraphVertex &v = dst[remap[i]];
    v = u;
    for (int k = 0; k < 3; ++k) {
      const int w = u.nbr[k];
      if (remap[w] >= 0) {
        v.nbr[k] = remap[w];
        continue;
      }
      if (next == capacity_) throw std::logic_error("POLYHEDRON overlap kernel: a cut made more vertices than a convex polytope has");
      v.nbr[k] = next;
      dst[next++] = {u.pos + (dist[i] / (dist[i] - dist[w])) * (src[w].pos - u.pos),
                     {remap[i], -1, -1},
                     {u.face[(k + 2) % 3], label, u.face[k]}};
    }
  }
  link_caps(dst, kept, next);
  size = next;
  return Cut::CLIPPED;
}

/* ----------------------------------------------------------------------
   link each new vertex p (nbr[0]: its kept neighbour) to the next new vertex
   q around the cut: face p.face[0] runs from p through kept vertices to q,
   where it leaves the half-space (so q.face[2] is the same face), and
   closes with the cut edge q -> p. A convex face crosses the plane once
   each way (distances are snapped far above rounding), so q is found by label.
------------------------------------------------------------------------- */

void OverlapCalculator::link_caps(GraphVertex *poly, int first_new, int n)
{
  bool consistent = true;
  for (int p = first_new; p < n; ++p) {
    int &leaving = leaving_[poly[p].face[2]];
    consistent = consistent && leaving < 0;
    leaving = p;
  }
  for (int p = first_new; p < n; ++p) {
    const int q = leaving_[poly[p].face[0]];
    consistent = consistent && q >= 0 && q != p;
    if (!consistent) break;
    poly[p].nbr[1] = q;
    poly[q].nbr[2] = p;
  }
  for (int p = first_new; p < n; ++p) leaving_[poly[p].face[2]] = -1;
  if (!consistent) throw std::logic_error("POLYHEDRON overlap kernel: a face crosses a cutting plane more than twice");
}

/* ----------------------------------------------------------------------
   volume, dV/dx_x and dV/dθ_x of the clipped polytope in one pass over its
   vertex slots. Slot s of vertex v is the edge v -> nbr[s] of face face[s],
   counter-clockwise seen from outside, so with every position taken
   relative to ref (the vertex mean, inside) the edge and the projection of
   ref onto the face's exact plane span a triangle of twice the area
   n·(p1 × p2), signed; a face's triangles sum to its area whatever the
   face's shape, and no face needs to be walked or stored. Summed per slot
   (x frame, A_f, c_f, h_f: area, centroid, height of ref below the face):
       V      = 1/3 Σ A_f h_f
       grad   = Σ_{f of x} A_f n_f
       rot_x  = Σ_{f of x} A_f c_f × n_f = ref × grad + 1/6 Σ tri2 (p1 + p2) × n
   (c_f - ref - h_f n_f lies in the face, so its cross with n_f is the fan's).
   With the contact geometry also the first moment about ref and each
   face's area (faces_) for the topology.
------------------------------------------------------------------------- */

template <bool CONTACT, bool TORQUE> void OverlapCalculator::integrate(Integrals &sums)
{
  const ConvexShape &x = *x_;
  const GraphVertex *poly = poly_;
  const int size = npoly_, nfx = (int) x.faces.size();
  Vec3 ref = Vec3::Zero();
  for (int v = 0; v < size; ++v) ref += poly[v].pos;
  ref /= (double) size;
  Vec3 *rel = rel_.data();
  for (int v = 0; v < size; ++v) rel[v] = poly[v].pos - ref;

  const Vec3 *nx = x.normals.data(), *ny = ny_.data();
  const double *dx = x.offsets.data(), *dy = dy_.data();
  double *area2 = face_area2_.data();
  double volume6 = 0.0;
  Vec3 grad2 = Vec3::Zero(), rot6 = Vec3::Zero(), moment24 = Vec3::Zero();
  for (int v = 0; v < size; ++v) {
    const Vec3 &p1 = rel[v];
    for (int s = 0; s < 3; ++s) {
      const int label = poly[v].face[s];
      const bool own = label < nfx;
      const Vec3 &n = own ? nx[label] : ny[label - nfx];
      const double height = (own ? dx[label] : dy[label - nfx]) - n.dot(ref);
      const Vec3 &p2 = rel[poly[v].nbr[s]];
      const double tri2 = n.dot(p1.cross(p2));
      volume6 += tri2 * height;
      if (own) {
        grad2 += tri2 * n;
        if (TORQUE) rot6 += tri2 * (p1 + p2).cross(n);
      }
      if (CONTACT) {
        moment24 += (tri2 * height) * (height * n + p1 + p2);
        area2[label] += tri2;
      }
    }
  }
  sums.volume = volume6 / 6.0;
  sums.grad = 0.5 * grad2;
  if (TORQUE) sums.rot_x = ref.cross(sums.grad) + rot6 / 6.0;
  sums.ref = ref;
  if (!CONTACT) return;
  sums.moment = moment24 / 24.0;
  collect_faces();
}

/* ----------------------------------------------------------------------
   the same sums when x ∩ y is a tetrahedron (4 vertices: the graph is K4,
   4 triangular faces, one per label), which most shallow contacts of
   tetrahedra are (a vertex past a face, or two edges crossing): per face
   instead of per slot. The face of label face[s] of vertex 0 does not hold
   nbr[s + 2], so it is the face opposite that vertex; the fourth is opposite
   vertex 0. With ref the vertex mean, the tetrahedron's centroid, the first
   moment about ref is zero and each face's centroid is (4 ref - p_k) / 3.
------------------------------------------------------------------------- */

void OverlapCalculator::integrate_tetrahedron(Integrals &sums, bool torque, bool contact)
{
  const ConvexShape &x = *x_;
  const GraphVertex *poly = poly_;
  const int nfx = (int) x.faces.size();
  int label[4];    // label[k]: the face opposite vertex k
  for (int s = 0; s < 3; ++s) label[poly[0].nbr[(s + 2) % 3]] = poly[0].face[s];
  label[0] = label_missing_from(poly[poly[0].nbr[0]].face, poly[0].face);
  const Vec3 ref = 0.25 * (poly[0].pos + poly[1].pos + poly[2].pos + poly[3].pos);
  Vec3 rel[4];
  for (int k = 0; k < 4; ++k) rel[k] = poly[k].pos - ref;
  double volume3 = 0.0;
  Vec3 grad = Vec3::Zero(), rot3 = Vec3::Zero();
  for (int k = 0; k < 4; ++k) {
    const int l = label[k];
    const bool own = l < nfx;
    const Vec3 &n = own ? x.normals[l] : ny_[l - nfx];
    const double height = (own ? x.offsets[l] : dy_[l - nfx]) - n.dot(ref);
    const Vec3 &a = rel[(k + 1) & 3], &b = rel[(k + 2) & 3], &c = rel[(k + 3) & 3];
    const double area = 0.5 * std::abs(n.dot((b - a).cross(c - a)));
    volume3 += area * height;
    if (own) {
      grad += area * n;
      if (torque) rot3 += area * (-rel[k]).cross(n);    // (face centroid - ref) = -rel[k] / 3
    }
    if (contact) face_area2_[l] = 2.0 * area;
  }
  sums.volume = volume3 / 3.0;
  sums.grad = grad;
  if (torque) sums.rot_x = ref.cross(grad) + rot3 / 3.0;
  sums.ref = ref;
  sums.moment = Vec3::Zero();
  if (contact) collect_faces();
}

/* ----------------------------------------------------------------------
   the faces of x ∩ y with their areas (face_area2_, twice each label's
   area) in label order, putting each label back to its reset state
------------------------------------------------------------------------- */

void OverlapCalculator::collect_faces()
{
  nfaces_ = 0;
  for (int label = 0; label < (int) x_->faces.size() + nfy_; ++label) {
    if (face_area2_[label] > 0.0) faces_[nfaces_++] = {label, 0.5 * face_area2_[label]};
    face_area2_[label] = 0.0;
  }
}

/* ----------------------------------------------------------------------
   contact topology from the faces that carry the normal-projected area
------------------------------------------------------------------------- */

Topology OverlapCalculator::classify(const ConvexShape &x, const ConvexShape &y, const Vec3 &normal,
                                     double area)
{
  const int nfx = (int) x.faces.size();
  faces_x_.clear();
  faces_y_.clear();
  for (int i = 0; i < nfaces_; ++i) {
    const auto [label, face_area] = faces_[i];
    const bool own = label < nfx;
    const Vec3 &n = own ? x.normals[label] : ny_[label - nfx];
    if (face_area * std::abs(n.dot(normal)) > TOPOLOGY_AREA_FRACTION * area)
      (own ? faces_x_ : faces_y_).push_back(own ? label : label - nfx);
  }
  if (faces_x_.empty() || faces_y_.empty()) return Topology::OTHER;
  return combine(feature_of(x, faces_x_), feature_of(y, faces_y_));
}

}    // namespace PolyGeom
