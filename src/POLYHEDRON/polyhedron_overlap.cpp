/* ----------------------------------------------------------------------
   POLYHEDRON package for LAMMPS: soft frictionless rigid convex polyhedra.
   Geometry kernel: intersection of two convex polyhedra (see the header).
------------------------------------------------------------------------- */

#include "polyhedron_overlap.h"

#include <algorithm>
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

  // Each quantity is computed the same way whichever shape is called A (the transpose of
  // ra^T rb is rb^T ra bit for bit), so swapping A and B gives bitwise the same answer.
  const Mat3 ra = pa.q.toRotationMatrix(), rb = pb.q.toRotationMatrix();
  const Mat3 rab = ra.transpose() * rb;        // B body frame -> A body frame
  const Vec3 ta = ra.transpose() * dx;         // B's centre, A frame
  const Vec3 tb = -(rb.transpose() * dx);      // A's centre, B frame
  snap_ = snap_tolerance * rsum;

  // A plane with the other's bounding sphere outside, or the plane the other's centre lies
  // farthest outside of with all the other's vertices on or outside it, separates the pair.
  int facing_a, facing_b;
  if (sphere_outside_a_plane(a, ta, b.circumradius, centre_out_a_, facing_a) ||
      sphere_outside_a_plane(b, tb, a.circumradius, centre_out_b_, facing_b))
    return false;
  const double reach_b = reach_past_plane(a, facing_a, centre_out_a_, rab, ta, b);
  if (reach_b <= snap_) return false;
  const double reach_a = reach_past_plane(b, facing_b, centre_out_b_, rab.transpose(), tb, a);
  if (reach_a <= snap_) return false;

  // clip the shape that reaches less far past the other's facing plane: the first cut then leaves
  // a small piece, and a vertex poking into a face is cut along its own, short edges
  const bool clip_b = reach_b < reach_a || (reach_b == reach_a && std::lexicographical_compare(
                                                                      pb.x.data(), pb.x.data() + 3, pa.x.data(), pa.x.data() + 3));
  const ConvexShape &x = clip_b ? b : a, &y = clip_b ? a : b;
  const Vec3 t = clip_b ? tb : ta;
  if (!clip_by_planes(x, y, clip_b ? rab.transpose() : rab, clip_b ? centre_out_a_ : centre_out_b_)) return false;

  // A reference point inside the intersection keeps the pyramid heights small and accurate.
  double total_area = 0.0;
  Vec3 ref = Vec3::Zero();
  for (const auto &c : clipped_) {
    total_area += c.area;
    ref += c.area * c.centroid;
  }
  ref /= total_area;

  double volume = 0.0;
  Vec3 moment = Vec3::Zero();
  for (const auto &c : clipped_) {
    const double pyramid = c.area * (c.offset - c.normal.dot(ref)) / 3.0;
    volume += pyramid;
    moment += pyramid * (0.75 * (c.centroid - ref));
  }
  if (!(volume > 0.0)) return false;
  out.volume = volume;

  // sums in x's frame: dV/dx_x, rotational gradients about x's and y's centres
  const Mat3 &rx = clip_b ? rb : ra;
  Vec3 grad = Vec3::Zero(), rot_x = Vec3::Zero(), rot_y = Vec3::Zero();
  if (want & (WANT_GRADIENT | WANT_CONTACT | WANT_TORQUE))
    for (const auto &c : clipped_)
      if (c.own) grad += c.area * c.normal;
  if (want & WANT_TORQUE) {
    for (const auto &c : clipped_) {
      if (c.own)
        rot_x += c.area * c.centroid.cross(c.normal);
      else
        rot_y += c.area * (c.centroid - t).cross(c.normal);
    }
    out.grad_rotA = rx * (clip_b ? rot_y : rot_x);
    out.grad_rotB = rx * (clip_b ? rot_x : rot_y);
  }
  const Vec3 grad_xa = rx * (clip_b ? -grad : grad);
  if (want & WANT_GRADIENT) out.grad_xA = grad_xa;
  if (want & WANT_CONTACT) {
    out.centroid = (clip_b ? pb.x : pa.x) + rx * (ref + moment / volume);
    out.area = grad.norm();
    if (out.area > 0.0) {
      out.depth = volume / out.area;
      out.normal = grad_xa / out.area;
      out.topology = classify(x, y, grad / out.area, out.area);
    } else {
      out.topology = Topology::OTHER;
    }
  }
  return true;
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
                                               std::vector<double> &centre_out, int &facing) const
{
  const std::size_t nf = own.faces.size();
  centre_out.resize(nf);
  facing = 0;
  for (std::size_t f = 0; f < nf; ++f) {
    centre_out[f] = own.normals[f].dot(t) - own.offsets[f];
    if (centre_out[f] >= other_radius) return true;
    if (centre_out[f] > centre_out[facing]) facing = (int) f;
  }
  return false;
}

/* ----------------------------------------------------------------------
   how far the other's vertices reach into own's half-space `facing`
   (r: other's frame -> own frame, t: other's centre in own's frame);
   unbounded when the other's centre is inside, since no plane of own can
   then separate
------------------------------------------------------------------------- */

double OverlapCalculator::reach_past_plane(const ConvexShape &own, int facing, const std::vector<double> &centre_out,
                                           const Mat3 &r, const Vec3 &t, const ConvexShape &other) const
{
  if (centre_out[facing] <= 0.0) return HUGE_VAL;
  const Vec3 n = r.transpose() * own.normals[facing];    // in the other's frame
  const double d = own.offsets[facing] - own.normals[facing].dot(t);
  double reach = -HUGE_VAL;
  for (const Vec3 &v : other.vertices) reach = std::max(reach, d - n.dot(v));
  return reach;
}

/* ----------------------------------------------------------------------
   x ∩ y as x clipped by y's planes (r: y's frame -> x's frame, x_out: x's
   centre outside each plane of y, which is also the plane's offset in x's
   frame, negated, since x's frame is centred on its centroid), taking
   the planes that x's centre lies farthest outside first; the faces of the
   result go to clipped_. False when the intersection is empty or flat.
------------------------------------------------------------------------- */

bool OverlapCalculator::clip_by_planes(const ConvexShape &x, const ConvexShape &y, const Mat3 &r,
                                       const std::vector<double> &x_out)
{
  x_ = &x;
  const std::size_t nfy = y.faces.size();
  ny_.resize(nfy);
  dy_.resize(nfy);
  order_.clear();
  for (std::size_t g = 0; g < nfy; ++g) {
    ny_[g] = r * y.normals[g];
    dy_[g] = -x_out[g];    // from y's exact plane: fewer roundings than ny_·t
    if (x_out[g] > -x.circumradius) order_.emplace_back(x_out[g], (int) g);    // cuts x's bounding sphere
  }
  std::sort(order_.begin(), order_.end(), [](const auto &p, const auto &q) { return p.first > q.first; });

  const int nfx = (int) x.faces.size();
  leaving_.assign(nfx + nfy, -1);
  const std::vector<GraphVertex> *poly = &x.graph;
  int spare = 0;
  // a sphere about the piece left by the first cut: later planes that it lies inside cannot cut
  Vec3 centre = Vec3::Zero();
  double radius = HUGE_VAL;
  for (const auto &plane : order_) {
    const Vec3 &n = ny_[plane.second];
    const double d = dy_[plane.second];
    if (n.dot(centre) - d + radius <= 0.0) continue;
    const Cut cut = clip(*poly, work_[spare], n, d, nfx + plane.second);
    if (cut == Cut::EMPTY) return false;
    if (cut == Cut::NONE) continue;
    poly = &work_[spare];
    spare ^= 1;
    if (radius == HUGE_VAL) bounding_sphere(*poly, centre, radius);
  }
  integrate_faces(*poly);
  return !clipped_.empty();
}

/* ---------------------------------------------------------------------- */

void OverlapCalculator::bounding_sphere(const std::vector<GraphVertex> &poly, Vec3 &centre, double &radius)
{
  centre = Vec3::Zero();
  for (const auto &v : poly) centre += v.pos;
  centre /= (double) poly.size();
  double r2 = 0.0;
  for (const auto &v : poly) r2 = std::max(r2, (v.pos - centre).squaredNorm());
  radius = std::sqrt(r2);
}

/* ----------------------------------------------------------------------
   keep the part of polytope src with n·x <= d in dst; the cut surface is a
   new face labelled `label`. Vertices on the plane (snapped) are kept.
------------------------------------------------------------------------- */

OverlapCalculator::Cut OverlapCalculator::clip(const std::vector<GraphVertex> &src, std::vector<GraphVertex> &dst,
                                               const Vec3 &n, double d, int label)
{
  const int nsrc = (int) src.size();
  dist_.resize(nsrc);
  remap_.resize(nsrc);
  double *dist = dist_.data();    // raw pointers, not reloaded after every store into dst
  int *remap = remap_.data();
  int kept = 0, inside = 0;
  for (int i = 0; i < nsrc; ++i) {
    const double s = snapped(n.dot(src[i].pos) - d, snap_);
    dist[i] = s;
    inside += s < 0.0;
    remap[i] = s <= 0.0 ? kept : -1;
    kept += s <= 0.0;
  }
  if (inside == 0) return Cut::EMPTY;
  if (kept == nsrc) return Cut::NONE;
  dst.resize(kept);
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
      // a new vertex where the edge u-w leaves the half-space; its neighbours on the cut are linked below
      const Vec3 pos = u.pos + (dist[i] / (dist[i] - dist[w])) * (src[w].pos - u.pos);
      v.nbr[k] = kept + (int) fresh_.size();
      fresh_.push_back({pos, {remap[i], -1, -1}, {u.face[(k + 2) % 3], label, u.face[k]}});
    }
  }
  dst.insert(dst.end(), fresh_.begin(), fresh_.end());
  fresh_.clear();
  link_caps(dst, kept);
  return Cut::CLIPPED;
}

/* ----------------------------------------------------------------------
   link each new vertex p (nbr[0]: its kept neighbour) to the next new vertex
   q around the cut: face p.face[0] runs from p through kept vertices to q,
   where it leaves the half-space (so q.face[2] is the same face), and
   closes with the cut edge q -> p. A convex face crosses the plane once
   each way (distances are snapped far above rounding), so q is found by label.
------------------------------------------------------------------------- */

void OverlapCalculator::link_caps(std::vector<GraphVertex> &poly, int first_new)
{
  const int n = (int) poly.size();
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
   area and centroid of every face of the clipped polytope into clipped_.
   Slot s of vertex v is the edge v -> nbr[s] of face face[s], counter-
   clockwise seen from outside, so each face is the fan of its edges about
   the first of its vertices met (any point of a convex face will do), with
   areas along the exact plane normal; no face needs to be walked.
------------------------------------------------------------------------- */

void OverlapCalculator::integrate_faces(const std::vector<GraphVertex> &poly)
{
  const ConvexShape &x = *x_;
  const int nfx = (int) x.faces.size(), nlabels = nfx + (int) ny_.size();
  face_area2_.assign(nlabels, 0.0);
  face_centroid6_.assign(nlabels, Vec3::Zero());
  apex_.assign(nlabels, -1);
  for (int v = 0; v < (int) poly.size(); ++v)
    for (int s = 0; s < 3; ++s) {
      const int label = poly[v].face[s];
      if (apex_[label] < 0) {
        apex_[label] = v;    // the edges from the apex add nothing
        continue;
      }
      const Vec3 &normal = label < nfx ? x.normals[label] : ny_[label - nfx];
      const Vec3 &p0 = poly[apex_[label]].pos, &p1 = poly[v].pos, &p2 = poly[poly[v].nbr[s]].pos;
      const double tri2 = normal.dot((p1 - p0).cross(p2 - p0));
      face_area2_[label] += tri2;
      face_centroid6_[label] += tri2 * (p0 + p1 + p2);
    }
  clipped_.clear();
  for (int label = 0; label < nlabels; ++label) {
    const double area2 = face_area2_[label];
    if (!(area2 > 0.0)) continue;
    const bool own = label < nfx;
    clipped_.push_back({own ? label : label - nfx, own, 0.5 * area2, face_centroid6_[label] / (3.0 * area2),
                        own ? x.normals[label] : ny_[label - nfx], own ? x.offsets[label] : dy_[label - nfx]});
  }
}

/* ----------------------------------------------------------------------
   contact topology from the faces that carry the normal-projected area
------------------------------------------------------------------------- */

Topology OverlapCalculator::classify(const ConvexShape &x, const ConvexShape &y, const Vec3 &normal,
                                     double area)
{
  faces_x_.clear();
  faces_y_.clear();
  for (const auto &c : clipped_)
    if (c.area * std::abs(c.normal.dot(normal)) > TOPOLOGY_AREA_FRACTION * area)
      (c.own ? faces_x_ : faces_y_).push_back(c.face);
  if (faces_x_.empty() || faces_y_.empty()) return Topology::OTHER;
  return combine(feature_of(x, faces_x_), feature_of(y, faces_y_));
}

}    // namespace PolyGeom
