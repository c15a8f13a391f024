/* ----------------------------------------------------------------------
   POLYHEDRON package for LAMMPS: soft frictionless rigid convex polyhedra.
   Geometry kernel: intersection of two convex polyhedra (see the header).
------------------------------------------------------------------------- */

#include "polyhedron_overlap.h"

#include <algorithm>
#include <cmath>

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
    std::vector<int> common = shape.faces[faces[0]];
    std::sort(common.begin(), common.end());
    for (std::size_t i = 1; i < faces.size(); ++i) {
      std::vector<int> loop = shape.faces[faces[i]], kept;
      std::sort(loop.begin(), loop.end());
      std::set_intersection(common.begin(), common.end(), loop.begin(), loop.end(),
                            std::back_inserter(kept));
      common.swap(kept);
    }
    if (faces.size() == 2 && common.size() == 2) return Feature::EDGE;
    if (faces.size() >= 3 && common.size() == 1) return Feature::VERTEX;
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
  out = Overlap();
  a_ = &a;
  b_ = &b;
  const double rsum = a.circumradius + b.circumradius;
  const Vec3 dx = pb.x - pa.x;
  if (dx.squaredNorm() >= rsum * rsum) return false;

  const Mat3 ra = pa.q.toRotationMatrix();
  rab_ = ra.transpose() * pb.q.toRotationMatrix();    // B body frame -> A body frame
  const Vec3 t = ra.transpose() * dx;                  // B's centroid in A's frame
  snap_ = SNAP_TOLERANCE * rsum;

  // B's planes first: a bounding sphere outside one of them settles the pair before B's vertices move
  const std::size_t nvb = b.vertices.size(), nfb = b.faces.size();
  nb_.resize(nfb);
  db_.resize(nfb);
  for (std::size_t g = 0; g < nfb; ++g) {
    nb_[g] = rab_ * b.normals[g];
    db_[g] = b.offsets[g] + nb_[g].dot(t);
  }
  if (select_planes(t)) return false;
  vb_.resize(nvb);
  for (std::size_t v = 0; v < nvb; ++v) vb_[v] = rab_ * b.vertices[v] + t;
  if (separated_by_face_planes(t)) return false;

  clipped_.clear();
  clip_faces(a, a.vertices, faces_a_, a.normals, a.offsets, planes_b_, nb_, db_, dist_a_in_b_, masks_a_in_b_, true);
  clip_faces(b, vb_, faces_b_, nb_, db_, planes_a_, a.normals, a.offsets, dist_b_in_a_, masks_b_in_a_, false);
  if (clipped_.empty()) return false;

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

  Vec3 grad = Vec3::Zero(), rot_a = Vec3::Zero(), rot_b = Vec3::Zero();
  if (want & (WANT_GRADIENT | WANT_CONTACT | WANT_TORQUE))
    for (const auto &c : clipped_)
      if (c.of_a) grad += c.area * c.normal;
  if (want & WANT_TORQUE) {
    for (const auto &c : clipped_) {
      if (c.of_a)
        rot_a += c.area * c.centroid.cross(c.normal);
      else
        rot_b += c.area * (c.centroid - t).cross(c.normal);
    }
    out.grad_rotA = ra * rot_a;
    out.grad_rotB = ra * rot_b;
  }
  if (want & WANT_GRADIENT) out.grad_xA = ra * grad;
  if (want & WANT_CONTACT) {
    out.centroid = pa.x + ra * (ref + moment / volume);
    out.area = grad.norm();
    if (out.area > 0.0) {
      out.depth = volume / out.area;
      out.normal = ra * (grad / out.area);
      out.topology = classify(a, b, grad / out.area, out.area);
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
   only planes that cut the other particle's bounding sphere can separate
   or clip it (t: B's centre in A's frame); true when a plane has the other's
   whole bounding sphere outside, which separates the pair at once
------------------------------------------------------------------------- */

bool OverlapCalculator::select_planes(const Vec3 &t)
{
  const ConvexShape &a = *a_, &b = *b_;
  planes_a_.clear();
  planes_b_.clear();
  for (std::size_t f = 0; f < a.faces.size(); ++f) {
    const double centre = a.normals[f].dot(t) - a.offsets[f];
    if (centre >= b.circumradius) return true;
    if (centre > -b.circumradius) planes_a_.push_back((int) f);
  }
  for (std::size_t g = 0; g < b.faces.size(); ++g) {
    if (-db_[g] >= a.circumradius) return true;
    if (db_[g] < a.circumradius) planes_b_.push_back((int) g);
  }
  return false;
}

/* ----------------------------------------------------------------------
   snapped signed distances of `vertices` to the plane n·x = d into `row`,
   with two vertex bit sets (distance > 0, distance >= 0); {lowest, highest}
------------------------------------------------------------------------- */

std::pair<double, double> OverlapCalculator::tabulate(const Vec3 &n, double d, const std::vector<Vec3> &vertices,
                                                      double *row, std::uint64_t *out, int words) const
{
  std::uint64_t *nonneg = out + words;
  std::fill(out, out + 2 * words, 0);
  double lowest = HUGE_VAL, highest = -HUGE_VAL;
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    row[v] = snapped(n.dot(vertices[v]) - d, snap_);
    lowest = std::min(lowest, row[v]);
    highest = std::max(highest, row[v]);
    out[v / 64] |= std::uint64_t(row[v] > 0.0) << (v % 64);
    nonneg[v / 64] |= std::uint64_t(row[v] >= 0.0) << (v % 64);
  }
  return {lowest, highest};
}

/* ----------------------------------------------------------------------
   distances of each shape's vertices to the other's candidate planes; true
   when one plane has the whole other shape on or outside it.
   A face can bound the intersection only if the other shape reaches its
   plane (on it counts for A, so that flush faces are kept once) and its
   bounding sphere meets the other's: those faces are listed for clipping.
------------------------------------------------------------------------- */

bool OverlapCalculator::separated_by_face_planes(const Vec3 &t)
{
  const ConvexShape &a = *a_, &b = *b_;
  const std::size_t nva = a.vertices.size(), nvb = vb_.size();
  dist_b_in_a_.resize(a.faces.size() * nvb);
  dist_a_in_b_.resize(b.faces.size() * nva);
  masks_b_in_a_.resize(2 * a.faces.size() * b.mask_words);
  masks_a_in_b_.resize(2 * b.faces.size() * a.mask_words);
  reach_a_.resize(a.faces.size());
  reach_b_.resize(b.faces.size());

  for (int f : planes_a_) {
    const auto range = tabulate(a.normals[f], a.offsets[f], vb_, &dist_b_in_a_[f * nvb],
                                &masks_b_in_a_[2 * f * b.mask_words], b.mask_words);
    if (range.first >= 0.0) return true;
    reach_a_[f] = range.second;
  }
  for (int g : planes_b_) {
    const auto range =
        tabulate(nb_[g], db_[g], a.vertices, &dist_a_in_b_[g * nva], &masks_a_in_b_[2 * g * a.mask_words], a.mask_words);
    if (range.first >= 0.0) return true;
    reach_b_[g] = range.second;
  }

  faces_a_.clear();
  faces_b_.clear();
  for (int f : planes_a_)
    if (reach_a_[f] >= 0.0 && (a.face_centres[f] - t).squaredNorm() <= std::pow(b.circumradius + a.face_radii[f], 2))
      faces_a_.push_back(f);
  for (int g : planes_b_)
    if (reach_b_[g] > 0.0 && (rab_ * b.face_centres[g] + t).squaredNorm() <= std::pow(a.circumradius + b.face_radii[g], 2))
      faces_b_.push_back(g);
  return false;
}

/* ----------------------------------------------------------------------
   clip every face of one shape to the other shape's half-spaces;
   dist[g * nvert + v]: snapped distance of own vertex v to the other's plane g.
   A face lying in one of the other's planes is kept for A (of_a) and dropped
   for B, so that a face shared by both boundaries is counted once.
------------------------------------------------------------------------- */

void OverlapCalculator::clip_faces(const ConvexShape &own, const std::vector<Vec3> &own_vertices,
                                   const std::vector<int> &faces, const std::vector<Vec3> &own_normals,
                                   const std::vector<double> &own_offsets, const std::vector<int> &planes,
                                   const std::vector<Vec3> &other_normals,
                                   const std::vector<double> &other_offsets,
                                   const std::vector<double> &dist, const std::vector<std::uint64_t> &masks,
                                   bool of_a)
{
  const std::size_t nvert = own_vertices.size();
  const int words = own.mask_words;
  for (int f : faces) {
    const auto &loop = own.faces[f];
    const std::uint64_t *face = &own.face_masks[f * words];
    bool dropped = false;
    cutting_.clear();
    for (std::size_t p = 0; p < planes.size() && !dropped; ++p) {
      const std::uint64_t *out = &masks[2 * planes[p] * words], *nonneg = out + words;
      bool any_out = false, all_nonneg = true;
      for (int w = 0; w < words; ++w) {
        any_out = any_out || (out[w] & face[w]) != 0;
        all_nonneg = all_nonneg && (nonneg[w] & face[w]) == face[w];
      }
      dropped = all_nonneg && (any_out || !of_a);
      if (any_out) cutting_.push_back(planes[p]);
    }
    if (dropped) continue;

    poly_.clear();
    for (int v : loop) poly_.push_back(own_vertices[v]);
    // the first cut of the original face reuses the tabulated distances
    pdist_.clear();
    if (!cutting_.empty())
      for (int v : loop) pdist_.push_back(dist[cutting_[0] * nvert + v]);
    for (std::size_t p = 0; p < cutting_.size() && poly_.size() >= 3; ++p)
      clip_polygon(poly_, other_normals[cutting_[p]], other_offsets[cutting_[p]], p == 0);
    if (poly_.size() < 3) continue;

    const Vec3 &n = own_normals[f];
    double area2 = 0.0;
    Vec3 centroid6 = Vec3::Zero();
    const Vec3 &p0 = poly_[0];
    for (std::size_t k = 1; k + 1 < poly_.size(); ++k) {
      const double tri2 = n.dot((poly_[k] - p0).cross(poly_[k + 1] - p0));
      area2 += tri2;
      centroid6 += tri2 * (p0 + poly_[k] + poly_[k + 1]);
    }
    if (!(area2 > 0.0)) continue;
    clipped_.push_back({f, of_a, 0.5 * area2, centroid6 / (3.0 * area2), n, own_offsets[f]});
  }
}

/* ----------------------------------------------------------------------
   Sutherland-Hodgman step: keep the part of a convex polygon with n·p <= d;
   with have_distances, pdist_ already holds the vertices' snapped distances
------------------------------------------------------------------------- */

void OverlapCalculator::clip_polygon(std::vector<Vec3> &poly, const Vec3 &n, double d, bool have_distances)
{
  const std::size_t k = poly.size();
  if (!have_distances) {
    pdist_.resize(k);
    for (std::size_t i = 0; i < k; ++i) pdist_[i] = snapped(n.dot(poly[i]) - d, snap_);
  }
  scratch_.clear();
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t j = (i + 1) % k;
    const double si = pdist_[i], sj = pdist_[j];
    if (si <= 0.0) scratch_.push_back(poly[i]);
    if ((si < 0.0 && sj > 0.0) || (si > 0.0 && sj < 0.0))
      scratch_.push_back(poly[i] + (si / (si - sj)) * (poly[j] - poly[i]));
  }
  poly.swap(scratch_);
}

/* ----------------------------------------------------------------------
   contact topology from the faces that carry the normal-projected area
------------------------------------------------------------------------- */

Topology OverlapCalculator::classify(const ConvexShape &a, const ConvexShape &b, const Vec3 &normal,
                                     double area) const
{
  std::vector<int> faces_a, faces_b;
  for (const auto &c : clipped_)
    if (c.area * std::abs(c.normal.dot(normal)) > TOPOLOGY_AREA_FRACTION * area)
      (c.of_a ? faces_a : faces_b).push_back(c.face);
  if (faces_a.empty() || faces_b.empty()) return Topology::OTHER;
  return combine(feature_of(a, faces_a), feature_of(b, faces_b));
}

}    // namespace PolyGeom
