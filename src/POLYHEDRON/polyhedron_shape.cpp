/* ----------------------------------------------------------------------
   POLYHEDRON package for LAMMPS: soft frictionless rigid convex polyhedra.
   Geometry kernel: shape validation, derived properties and shape readers.
------------------------------------------------------------------------- */

#include "polyhedron_shape.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <map>
#include <numeric>
#include <sstream>

namespace PolyGeom {

namespace {

  [[noreturn]] void fail(const std::string &where, const std::string &what)
  {
    throw ShapeError(where + ": " + what);
  }

  std::string num(double x)
  {
    std::ostringstream out;
    out.precision(3);
    out << x;
    return out.str();
  }

  void check_indices(const std::vector<Vec3> &vertices, const std::vector<std::vector<int>> &faces,
                     const std::string &where)
  {
    if (vertices.size() < 4) fail(where, "a polyhedron needs at least 4 vertices");
    if (faces.size() < 4) fail(where, "a polyhedron needs at least 4 faces");
    for (const Vec3 &v : vertices)
      if (!v.allFinite()) fail(where, "vertex coordinates must be finite numbers");
    for (std::size_t f = 0; f < faces.size(); ++f) {
      const auto &loop = faces[f];
      if (loop.size() < 3) fail(where, "face " + std::to_string(f) + " has fewer than 3 vertices");
      for (std::size_t k = 0; k < loop.size(); ++k) {
        if (loop[k] < 0 || loop[k] >= (int) vertices.size())
          fail(where, "face " + std::to_string(f) + " refers to vertex " + std::to_string(loop[k]) +
                   ", but vertices are numbered 0 to " + std::to_string(vertices.size() - 1));
        if (std::count(loop.begin(), loop.end(), loop[k]) > 1)
          fail(where, "face " + std::to_string(f) + " lists vertex " + std::to_string(loop[k]) +
                   " twice");
      }
    }
  }

  void check_distinct_vertices(const std::vector<Vec3> &vertices, double tol, const std::string &where)
  {
    for (std::size_t i = 0; i < vertices.size(); ++i)
      for (std::size_t j = i + 1; j < vertices.size(); ++j)
        if ((vertices[i] - vertices[j]).norm() <= tol)
          fail(where, "vertices " + std::to_string(i) + " and " + std::to_string(j) + " coincide");
  }

  // Directed edge (a,b) -> face. A closed, consistently oriented surface uses every edge
  // once in each direction.
  std::map<std::pair<int, int>, int> check_closed_and_oriented(
      const std::vector<std::vector<int>> &faces, const std::string &where)
  {
    std::map<std::pair<int, int>, int> directed;
    for (std::size_t f = 0; f < faces.size(); ++f) {
      const auto &loop = faces[f];
      for (std::size_t k = 0; k < loop.size(); ++k) {
        std::pair<int, int> e(loop[k], loop[(k + 1) % loop.size()]);
        auto found = directed.find(e);
        if (found != directed.end())
          fail(where, "faces " + std::to_string(found->second) + " and " + std::to_string(f) +
                   " are inconsistently oriented (both run along edge " + std::to_string(e.first) +
                   "-" + std::to_string(e.second) + " in the same direction)");
        directed[e] = (int) f;
      }
    }
    for (const auto &entry : directed)
      if (!directed.count({entry.first.second, entry.first.first}))
        fail(where, "the surface is not closed: edge " + std::to_string(entry.first.first) + "-" +
                 std::to_string(entry.first.second) + " of face " + std::to_string(entry.second) +
                 " has no neighbouring face");
    return directed;
  }

  void check_all_vertices_used(std::size_t nvertices, const std::vector<std::vector<int>> &faces,
                               const std::string &where)
  {
    std::vector<bool> used(nvertices, false);
    for (const auto &loop : faces)
      for (int v : loop) used[v] = true;
    for (std::size_t v = 0; v < nvertices; ++v)
      if (!used[v]) fail(where, "vertex " + std::to_string(v) + " is not used by any face");
  }

  // Signed volume and centroid by a fan of tetrahedra from `ref`.
  void volume_and_centroid(const std::vector<Vec3> &vertices, const std::vector<std::vector<int>> &faces,
                           const Vec3 &ref, double &volume, Vec3 &centroid)
  {
    volume = 0.0;
    Vec3 moment = Vec3::Zero();
    for (const auto &loop : faces) {
      const Vec3 a = vertices[loop[0]] - ref;
      for (std::size_t k = 1; k + 1 < loop.size(); ++k) {
        const Vec3 b = vertices[loop[k]] - ref, c = vertices[loop[k + 1]] - ref;
        const double v6 = a.dot(b.cross(c));
        volume += v6;
        moment += v6 * (a + b + c);
      }
    }
    centroid = volume != 0.0 ? Vec3(ref + moment / (4.0 * volume)) : ref;
    volume /= 6.0;
  }

  // Newell's normal: twice the vector area of a planar loop.
  Vec3 vector_area2(const std::vector<Vec3> &vertices, const std::vector<int> &loop)
  {
    Vec3 n = Vec3::Zero();
    for (std::size_t k = 0; k < loop.size(); ++k)
      n += vertices[loop[k]].cross(vertices[loop[(k + 1) % loop.size()]]);
    return n;
  }

  // Groups of neighbouring faces that lie in one plane (union-find over shared edges).
  std::vector<int> coplanar_groups(const std::vector<std::vector<int>> &faces,
                                   const std::vector<Vec3> &normals, const std::vector<double> &offsets,
                                   const std::map<std::pair<int, int>, int> &directed, double tol)
  {
    std::vector<int> parent(faces.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto root = [&](int f) {
      while (parent[f] != f) f = parent[f] = parent[parent[f]];
      return f;
    };
    for (const auto &entry : directed) {
      const int f = entry.second, g = directed.at({entry.first.second, entry.first.first});
      if ((normals[f] - normals[g]).norm() <= SHAPE_TOLERANCE && std::abs(offsets[f] - offsets[g]) <= tol)
        parent[root(f)] = root(g);
    }
    for (std::size_t f = 0; f < faces.size(); ++f) parent[f] = root((int) f);
    return parent;
  }

  // Counter-clockwise convex hull (seen along `normal`) of coplanar vertices; drops interior
  // and collinear points.
  std::vector<int> planar_hull(const std::vector<Vec3> &vertices, std::vector<int> ids, const Vec3 &normal)
  {
    const Vec3 u = normal.unitOrthogonal(), w = normal.cross(u);
    auto key = [&](int i) { return std::make_pair(vertices[i].dot(u), vertices[i].dot(w)); };
    std::sort(ids.begin(), ids.end(), [&](int a, int b) { return key(a) < key(b); });
    auto turn = [&](int o, int a, int b) {
      const auto po = key(o), pa = key(a), pb = key(b);
      return (pa.first - po.first) * (pb.second - po.second) - (pa.second - po.second) * (pb.first - po.first);
    };
    std::vector<int> hull(2 * ids.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < ids.size(); ++i) {
      while (k >= 2 && turn(hull[k - 2], hull[k - 1], ids[i]) <= 0) --k;
      hull[k++] = ids[i];
    }
    for (std::size_t i = ids.size() - 1, lower = k + 1; i-- > 0;) {
      while (k >= lower && turn(hull[k - 2], hull[k - 1], ids[i]) <= 0) --k;
      hull[k++] = ids[i];
    }
    hull.resize(k - 1);
    return hull;
  }

  // Replaces each group of coplanar faces by one polygon and drops vertices no face uses.
  bool merge_coplanar_faces(std::vector<Vec3> &vertices, std::vector<std::vector<int>> &faces,
                            const std::vector<Vec3> &normals, const std::vector<int> &group)
  {
    std::map<int, std::vector<int>> members;
    for (std::size_t f = 0; f < faces.size(); ++f) members[group[f]].push_back((int) f);
    if (members.size() == faces.size()) return false;

    std::vector<std::vector<int>> merged;
    for (const auto &entry : members) {
      std::vector<int> ids;
      for (int f : entry.second) ids.insert(ids.end(), faces[f].begin(), faces[f].end());
      std::sort(ids.begin(), ids.end());
      ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
      merged.push_back(entry.second.size() == 1 ? faces[entry.second[0]]
                                                : planar_hull(vertices, ids, normals[entry.first]));
    }
    std::vector<int> renumber(vertices.size(), -1);
    std::vector<Vec3> kept;
    for (auto &loop : merged)
      for (int &v : loop) {
        if (renumber[v] < 0) {
          renumber[v] = (int) kept.size();
          kept.push_back(vertices[v]);
        }
        v = renumber[v];
      }
    vertices = kept;
    faces = merged;
    return true;
  }

  double parse_number(const std::string &token, const std::string &where)
  {
    char *end = nullptr;
    const double x = std::strtod(token.c_str(), &end);
    if (token.empty() || *end != '\0' || !std::isfinite(x))
      fail(where, "expected a finite number, found '" + token + "'");
    return x;
  }

  int parse_count(const std::string &token, const std::string &where)
  {
    char *end = nullptr;
    const long n = std::strtol(token.c_str(), &end, 10);
    if (token.empty() || *end != '\0' || n < 0 || n > 1000000)
      fail(where, "expected a non-negative integer, found '" + token + "'");
    return (int) n;
  }

  // Line reader that strips '#' comments and skips blank lines, tracking line numbers.
  class LineReader {
   public:
    LineReader(std::istream &in, std::string filename) : in_(in), filename_(std::move(filename)) {}

    bool next(std::vector<std::string> &words)
    {
      std::string line;
      while (std::getline(in_, line)) {
        ++lineno_;
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        std::istringstream split(line);
        words.assign(std::istream_iterator<std::string>(split), std::istream_iterator<std::string>());
        if (!words.empty()) return true;
      }
      return false;
    }

    void expect(std::vector<std::string> &words, const std::string &what)
    {
      if (!next(words)) fail(here(), "file ends where " + what + " was expected");
    }

    std::string here() const { return "file '" + filename_ + "' line " + std::to_string(lineno_); }

   private:
    std::istream &in_;
    std::string filename_;
    int lineno_ = 0;
  };

  Vec3 parse_vertex(const std::vector<std::string> &words, const std::string &where)
  {
    if (words.size() < 3) fail(where, "a vertex line needs x y z");
    return {parse_number(words[0], where), parse_number(words[1], where), parse_number(words[2], where)};
  }

  // "k i1 ... ik", extra words (OFF colours) ignored.
  std::vector<int> parse_face(const std::vector<std::string> &words, const std::string &where)
  {
    const int k = parse_count(words[0], where);
    if ((int) words.size() < k + 1)
      fail(where, "face line announces " + std::to_string(k) + " vertices but lists fewer");
    std::vector<int> loop(k);
    for (int i = 0; i < k; ++i) loop[i] = parse_count(words[i + 1], where);
    return loop;
  }

  /* A vertex v where k faces meet, with neighbours a_0..a_{k-1} counter-clockwise seen from
     outside and face F_i between a_i and a_{i+1}, becomes the chain w_1..w_{k-2}:
       w_j.nbr  = {j == 1 ? a_0 : w_{j-1},  a_j,  j == k-2 ? a_{k-1} : w_{j+1}}
       w_j.face = {F_{j-1}, F_j, F_{k-1}}
     so F_{k-1} runs along the zero-length edges and every face keeps its loop. */
  std::vector<GraphVertex> degree_three_graph(const std::vector<Vec3> &vertices,
                                              const std::vector<std::vector<int>> &faces, std::vector<int> &origin)
  {
    // around[v][next] = {face, previous}: in a face's loop prev -> v -> next
    std::vector<std::map<int, std::pair<int, int>>> around(vertices.size());
    for (std::size_t f = 0; f < faces.size(); ++f) {
      const auto &loop = faces[f];
      const std::size_t m = loop.size();
      for (std::size_t k = 0; k < m; ++k) around[loop[k]][loop[(k + 1) % m]] = {(int) f, loop[(k + m - 1) % m]};
    }
    std::vector<GraphVertex> graph;
    std::map<std::pair<int, int>, int> holder;    // (vertex, neighbour) -> graph vertex with that edge
    std::vector<std::array<int, 3>> target;       // the original vertex behind each nbr entry, or -1
    origin.clear();                               // the original vertex of each graph vertex
    for (std::size_t v = 0; v < vertices.size(); ++v) {
      std::vector<int> a, face;
      for (int next = around[v].begin()->first; a.size() < around[v].size();) {
        a.push_back(next);
        face.push_back(around[v].at(next).first);
        next = around[v].at(next).second;
      }
      const int k = (int) a.size(), base = (int) graph.size();
      for (int j = 1; j <= k - 2; ++j) {
        const int w = base + j - 1;
        GraphVertex g{vertices[v], {j == 1 ? -1 : w - 1, -1, j == k - 2 ? -1 : w + 1},
                      {face[j - 1], face[j], face[k - 1]}};
        std::array<int, 3> to{j == 1 ? a[0] : -1, a[j], j == k - 2 ? a[k - 1] : -1};
        for (int s = 0; s < 3; ++s)
          if (to[s] >= 0) holder[{(int) v, to[s]}] = w;
        graph.push_back(g);
        target.push_back(to);
        origin.push_back((int) v);
      }
    }
    for (std::size_t w = 0; w < graph.size(); ++w)
      for (int s = 0; s < 3; ++s)
        if (target[w][s] >= 0) graph[w].nbr[s] = holder.at({target[w][s], origin[w]});
    return graph;
  }

}    // namespace

ConvexShape make_shape(const std::string &name, std::vector<Vec3> vertices,
                       const std::vector<std::vector<int>> &faces_in, const std::string &where)
{
  std::vector<std::vector<int>> faces = faces_in;
  check_indices(vertices, faces, where);

  Vec3 mean = Vec3::Zero();
  for (const Vec3 &v : vertices) mean += v;
  mean /= (double) vertices.size();
  double scale = 0.0;
  for (const Vec3 &v : vertices) scale = std::max(scale, (v - mean).norm());
  const double tol = SHAPE_TOLERANCE * scale;

  check_distinct_vertices(vertices, tol, where);
  check_all_vertices_used(vertices.size(), faces, where);
  auto directed = check_closed_and_oriented(faces, where);

  double volume;
  Vec3 centroid;
  volume_and_centroid(vertices, faces, mean, volume, centroid);
  if (std::abs(volume) <= tol * scale * scale) fail(where, "the polyhedron has zero volume");
  if (volume < 0.0)
    fail(where, "faces are oriented inward; list each face's vertices counter-clockwise seen from outside");
  for (Vec3 &v : vertices) v -= centroid;

  ConvexShape shape;
  shape.name = name;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto &loop = faces[f];
    const Vec3 n2 = vector_area2(vertices, loop);
    if (n2.norm() <= tol * scale) fail(where, "face " + std::to_string(f) + " has zero area");
    const Vec3 n = n2.normalized();
    Vec3 centre = Vec3::Zero();
    for (int v : loop) centre += vertices[v];
    centre /= (double) loop.size();
    for (int v : loop)
      if (std::abs(n.dot(vertices[v] - centre)) > tol)
        fail(where, "face " + std::to_string(f) + " is not planar: vertex " + std::to_string(v) +
                 " lies " + num(std::abs(n.dot(vertices[v] - centre))) + " off the face's plane");
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const Vec3 &a = vertices[loop[k]], &b = vertices[loop[(k + 1) % loop.size()]],
                 &c = vertices[loop[(k + 2) % loop.size()]];
      if (n.dot((b - a).cross(c - b)) < -tol * scale)
        fail(where, "face " + std::to_string(f) + " is not convex at vertex " +
                 std::to_string(loop[(k + 1) % loop.size()]));
    }
    shape.normals.push_back(n);
    shape.offsets.push_back(n.dot(centre));
    shape.face_areas.push_back(0.5 * n2.norm());
  }
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (std::size_t v = 0; v < vertices.size(); ++v) {
      const double out = shape.normals[f].dot(vertices[v]) - shape.offsets[f];
      if (out > tol)
        fail(where, "the polyhedron is not convex: vertex " + std::to_string(v) + " lies " + num(out) +
                 " outside the plane of face " + std::to_string(f));
    }

  const auto group = coplanar_groups(faces, shape.normals, shape.offsets, directed, tol);
  if (merge_coplanar_faces(vertices, faces, shape.normals, group))
    return make_shape(name, vertices, faces, where);

  shape.vertices = vertices;
  shape.faces = faces;
  shape.graph = degree_three_graph(vertices, faces, shape.graph_vertex);
  for (const auto &entry : directed)
    if (entry.first.first < entry.first.second)
      shape.edges.push_back({{entry.first.first, entry.first.second},
                             {entry.second, directed.at({entry.first.second, entry.first.first})}});
  shape.volume = volume;
  shape.area = std::accumulate(shape.face_areas.begin(), shape.face_areas.end(), 0.0);
  for (const Vec3 &v : vertices) shape.circumradius = std::max(shape.circumradius, v.norm());
  shape.inradius = *std::min_element(shape.offsets.begin(), shape.offsets.end());
  shape.sphericity = std::cbrt(M_PI) * std::pow(6.0 * volume, 2.0 / 3.0) / shape.area;
  return shape;
}

std::vector<ConvexShape> read_shape_library(std::istream &in, const std::string &filename)
{
  LineReader reader(in, filename);
  std::vector<ConvexShape> shapes;
  std::vector<std::string> words;
  while (reader.next(words)) {
    if (words[0] != "shape" || words.size() != 2)
      fail(reader.here(), "expected 'shape NAME', found '" + words[0] + "'");
    const std::string name = words[1];
    for (const auto &known : shapes)
      if (known.name == name) fail(reader.here(), "shape '" + name + "' is defined twice");

    reader.expect(words, "'vertices N'");
    if (words[0] != "vertices" || words.size() != 2)
      fail(reader.here(), "expected 'vertices N' for shape '" + name + "'");
    std::vector<Vec3> vertices(parse_count(words[1], reader.here()));
    for (Vec3 &v : vertices) {
      reader.expect(words, "a vertex line");
      v = parse_vertex(words, reader.here());
    }

    reader.expect(words, "'faces N'");
    if (words[0] != "faces" || words.size() != 2)
      fail(reader.here(), "expected 'faces N' for shape '" + name + "'");
    std::vector<std::vector<int>> faces(parse_count(words[1], reader.here()));
    for (auto &loop : faces) {
      reader.expect(words, "a face line");
      loop = parse_face(words, reader.here());
    }
    shapes.push_back(make_shape(name, vertices, faces, "file '" + filename + "' shape '" + name + "'"));
  }
  if (shapes.empty()) fail("file '" + filename + "'", "no shape found");
  return shapes;
}

ConvexShape read_off(std::istream &in, const std::string &filename, const std::string &name)
{
  LineReader reader(in, filename);
  std::vector<std::string> words;
  reader.expect(words, "the OFF header");
  if (words[0] != "OFF") fail(reader.here(), "an OFF file starts with 'OFF'");
  words.erase(words.begin());
  if (words.empty()) reader.expect(words, "the vertex and face counts");
  if (words.size() < 2) fail(reader.here(), "expected 'nvertices nfaces nedges'");
  std::vector<Vec3> vertices(parse_count(words[0], reader.here()));
  std::vector<std::vector<int>> faces(parse_count(words[1], reader.here()));
  for (Vec3 &v : vertices) {
    reader.expect(words, "a vertex line");
    v = parse_vertex(words, reader.here());
  }
  for (auto &loop : faces) {
    reader.expect(words, "a face line");
    loop = parse_face(words, reader.here());
  }
  return make_shape(name, vertices, faces, "file '" + filename + "' shape '" + name + "'");
}

ConvexShape scaled(const ConvexShape &shape, double factor)
{
  std::vector<Vec3> vertices = shape.vertices;
  for (Vec3 &v : vertices) v *= factor;
  return make_shape(shape.name, vertices, shape.faces, "shape '" + shape.name + "'");
}

std::string to_obj(const ConvexShape &shape)
{
  std::ostringstream out;
  out.precision(17);
  out << "# POLYHEDRON shape '" << shape.name << "', body frame, centroid at the origin\n";
  out << "o " << shape.name << "\n";
  for (const Vec3 &v : shape.vertices) out << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto &loop : shape.faces) {
    out << "f";
    for (int v : loop) out << " " << v + 1;
    out << "\n";
  }
  return out.str();
}

}    // namespace PolyGeom
