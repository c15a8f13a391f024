#include "shape_corpus.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace PolyTest {

namespace {

  // Runs qhull on 3-d points; returns false when qhull finds the input degenerate.
  template <typename Visit> bool with_hull(const std::vector<double> &xyz, const char *options, Visit visit)
  {
    qhT qh_storage;
    qhT *qh = &qh_storage;
    static FILE *quiet = std::fopen("/dev/null", "w");    // degenerate inputs are expected
    qh_zero(qh, quiet);
    std::vector<double> points = xyz;
    char flags[128];
    std::snprintf(flags, sizeof(flags), "qhull %s", options);
    const int exitcode = qh_new_qhull(qh, 3, (int) (points.size() / 3), points.data(), False, flags,
                                      nullptr, quiet);
    if (exitcode == 0) visit(qh);
    qh_freeqhull(qh, !qh_ALL);
    int curlong, totlong;
    qh_memfreeshort(qh, &curlong, &totlong);
    return exitcode == 0;
  }

  bool inside(const ConvexShape &s, const Pose &p, const Vec3 &x, double tol)
  {
    const Vec3 local = p.q.conjugate() * (x - p.x);
    for (std::size_t f = 0; f < s.faces.size(); ++f)
      if (s.normals[f].dot(local) - s.offsets[f] > tol) return false;
    return true;
  }

  Vec3 world(const Pose &p, const Vec3 &v) { return p.x + p.q * v; }

  void collect_vertices(const ConvexShape &s, const Pose &ps, const ConvexShape &o, const Pose &po,
                        double tol, std::vector<double> &xyz)
  {
    auto add = [&](const Vec3 &x) { xyz.insert(xyz.end(), {x.x(), x.y(), x.z()}); };
    for (const Vec3 &v : s.vertices)
      if (inside(o, po, world(ps, v), tol)) add(world(ps, v));
    for (const auto &e : s.edges) {
      const Vec3 p0 = world(ps, s.vertices[e.vertex[0]]), p1 = world(ps, s.vertices[e.vertex[1]]);
      for (std::size_t g = 0; g < o.faces.size(); ++g) {
        const Vec3 n = po.q * o.normals[g];
        const double d = o.offsets[g] + n.dot(po.x);
        const double s0 = n.dot(p0) - d, s1 = n.dot(p1) - d;
        if ((s0 < 0) == (s1 < 0) || s0 == s1) continue;
        const Vec3 x = p0 + (s0 / (s0 - s1)) * (p1 - p0);
        if (inside(o, po, x, tol) && inside(s, ps, x, tol)) add(x);
      }
    }
  }

}    // namespace

const std::vector<ConvexShape> &platonic_solids()
{
  static const std::vector<ConvexShape> shapes = [] {
    const std::string path = std::string(POLYHEDRON_POTENTIALS_DIR) + "/platonic.poly";
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path);
    return PolyGeom::read_shape_library(in, path);
  }();
  return shapes;
}

const ConvexShape &platonic(const std::string &name)
{
  for (const auto &s : platonic_solids())
    if (s.name == name) return s;
  throw std::runtime_error("no Platonic solid named " + name);
}

ConvexShape hull_of(const std::vector<Vec3> &points, const std::string &name)
{
  const int npoints = (int) points.size();
  std::vector<double> xyz;
  for (const Vec3 &p : points) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
  std::vector<Vec3> vertices;
  std::vector<std::vector<int>> faces;
  with_hull(xyz, "Qt", [&](qhT *qh) {
    vertexT *vertex;
    std::vector<int> index(npoints, -1);
    FORALLvertices {
      const int id = qh_pointid(qh, vertex->point);
      index[id] = (int) vertices.size();
      vertices.emplace_back(vertex->point[0], vertex->point[1], vertex->point[2]);
    }
    facetT *facet;
    FORALLfacets {
      std::vector<int> tri;
      vertexT **vertexp;
      FOREACHvertex_(facet->vertices) tri.push_back(index[qh_pointid(qh, vertex->point)]);
      const Vec3 n(facet->normal[0], facet->normal[1], facet->normal[2]);
      const Vec3 &a = vertices[tri[0]], &b = vertices[tri[1]], &c = vertices[tri[2]];
      if ((b - a).cross(c - a).dot(n) < 0) std::swap(tri[1], tri[2]);
      faces.push_back(tri);
    }
  });
  return PolyGeom::make_shape(name, vertices, faces, "hull " + name);
}

ConvexShape random_hull(std::mt19937_64 &rng, int npoints, const std::string &name)
{
  return hull_of(points_on_ellipsoid(rng, npoints), name);
}

std::vector<Vec3> points_on_ellipsoid(std::mt19937_64 &rng, int npoints)
{
  std::normal_distribution<double> gauss;
  std::vector<Vec3> points;
  for (int i = 0; i < npoints; ++i) {
    const Vec3 u = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    points.emplace_back(u.x(), 0.7 * u.y(), 0.5 * u.z());
  }
  return points;
}

std::vector<Vec3> points_near_cube(std::mt19937_64 &rng, int npoints, double jitter)
{
  std::uniform_real_distribution<double> uni(-0.5, 0.5), shake(-jitter, jitter);
  std::vector<Vec3> points;
  for (int c = 0; c < 8; ++c) points.emplace_back(c & 1 ? 0.5 : -0.5, c & 2 ? 0.5 : -0.5, c & 4 ? 0.5 : -0.5);
  for (int i = 0; i < npoints; ++i) {
    Vec3 p(uni(rng), uni(rng), uni(rng));
    p[i % 3] = i % 2 ? 0.5 : -0.5;    // on a face, then shaken off it
    points.push_back(p + Vec3(shake(rng), shake(rng), shake(rng)));
  }
  for (Vec3 &p : points) p += Vec3(shake(rng), shake(rng), shake(rng));
  return points;
}

std::vector<Vec3> points_near_plane(std::mt19937_64 &rng, int npoints, double thickness)
{
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> across(-0.5 * thickness, 0.5 * thickness);
  std::vector<Vec3> points;
  for (int i = 0; i < npoints; ++i) {
    const double r = std::sqrt(std::uniform_real_distribution<double>(0.0, 1.0)(rng)), t = 2 * M_PI * (i * 0.618034);
    points.emplace_back(r * std::cos(t), r * std::sin(t), across(rng));
  }
  points.emplace_back(0.0, 0.0, 0.3);    // one apex keeps the body three-dimensional
  return points;
}

PolyGeom::Quat random_rotation(std::mt19937_64 &rng)
{
  std::normal_distribution<double> gauss;
  PolyGeom::Quat q(gauss(rng), gauss(rng), gauss(rng), gauss(rng));
  q.normalize();
  return q;
}

double oracle_volume(const ConvexShape &a, const Pose &pa, const ConvexShape &b, const Pose &pb)
{
  const double tol = 1e-12 * (a.circumradius + b.circumradius);
  std::vector<double> xyz;
  collect_vertices(a, pa, b, pb, tol, xyz);
  collect_vertices(b, pb, a, pa, tol, xyz);
  if (xyz.size() < 12) return 0.0;
  double volume = 0.0;
  with_hull(xyz, "Qt", [&](qhT *qh) {
    qh_getarea(qh, qh->facet_list);
    volume = qh->totvol;
  });
  return volume;
}

}    // namespace PolyTest
