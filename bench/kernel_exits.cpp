// Where the overlap kernel's calls on a real packing end, and what each kind of call costs: every
// pair of a write_data file (periodic images included) within the sum of the circumradii plus a
// skin, sorted by the first of the kernel's rejection tests that separates it (the same tests, in
// the same order, restated here so that the kernel itself stays untouched), then each group timed
// through the kernel (V, grad V, torques; the fastest of 7 rounds of at least 50 ms).
// Run: build/bench/kernel_exits potentials/platonic.poly tetrahedron examples/jam/data.jam_tetra [skin]
// With `random` for the data file: 20000 random separated poses drawn as bench_overlap's separated
// regime draws them (B's centre in a uniformly random direction at a uniformly random distance below
// the summed circumradii, random orientations, V = 0).
#include "packing_pairs.h"
#include "polyhedron_overlap.h"
#include "../tests/kernel/shape_corpus.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <vector>

using namespace PolyGeom;

namespace {

enum Exit { BEYOND_SPHERES, A_PLANE_B_SPHERE, B_PLANE_A_SPHERE, A_FACING_PLANE, B_FACING_PLANE, CLIPPED_EMPTY, OVERLAP, EXITS };
const char *EXIT_NAMES[] = {"beyond the circumspheres", "a plane of A, B's sphere outside", "a plane of B, A's sphere outside",
                            "A's facing plane, B's vertices", "B's facing plane, A's vertices", "clipped to nothing",
                            "overlapping"};

// true when the sphere of radius r about t lies outside a face plane; else the farthest plane
bool sphere_outside(const ConvexShape &s, const Vec3 &t, double r, int &facing, double &out)
{
  out = -HUGE_VAL;
  for (std::size_t f = 0; f < s.normals.size(); ++f) {
    const double d = s.normals[f].dot(t) - s.offsets[f];
    if (d >= r) return true;
    if (d > out) out = d, facing = (int) f;
  }
  return false;
}

// true when every vertex of `other` (pose r, t in own's frame) lies outside own's plane f
bool plane_separates(const ConvexShape &own, int f, const Mat3 &r, const Vec3 &t, const ConvexShape &other)
{
  for (const Vec3 &v : other.vertices)
    if (own.normals[f].dot(r * v + t) - own.offsets[f] <= 0.0) return false;
  return true;
}

Exit exit_of(const ConvexShape &s, const Pose &a, const Pose &b, OverlapCalculator &calc)
{
  const Vec3 d = b.x - a.x;
  if (d.norm() >= 2.0 * s.circumradius) return BEYOND_SPHERES;
  const Mat3 ra = a.q.toRotationMatrix(), rb = b.q.toRotationMatrix();
  const Vec3 ta = ra.transpose() * d, tb = -(rb.transpose() * d);
  int fa = 0, fb = 0;
  double oa, ob;
  if (sphere_outside(s, ta, s.circumradius, fa, oa)) return A_PLANE_B_SPHERE;
  if (sphere_outside(s, tb, s.circumradius, fb, ob)) return B_PLANE_A_SPHERE;
  const Mat3 rab = ra.transpose() * rb;
  if (oa > 0.0 && plane_separates(s, fa, rab, ta, s)) return A_FACING_PLANE;
  if (ob > 0.0 && plane_separates(s, fb, rab.transpose(), tb, s)) return B_FACING_PLANE;
  return calc.volume(s, a, s, b) > 0.0 ? OVERLAP : CLIPPED_EMPTY;
}

double nanoseconds_per_call(const ConvexShape &s, const std::vector<std::pair<Pose, Pose>> &list, OverlapCalculator &calc)
{
  Overlap out;
  double best = HUGE_VAL;
  for (int round = 0; round < 7; ++round) {
    const auto start = std::chrono::steady_clock::now();
    std::size_t calls = 0;
    double elapsed = 0.0;
    do {
      for (const auto &p : list) calc.compute(s, p.first, s, p.second, out, WANT_GRADIENT | WANT_TORQUE);
      calls += list.size();
      elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    } while (elapsed < 0.05);
    best = std::min(best, elapsed / calls);
  }
  return 1e9 * best;
}

// separated pairs of the shape, B's centre at a random distance below the summed circumradii
std::vector<std::pair<Pose, Pose>> random_separated_poses(const ConvexShape &s, int count, OverlapCalculator &calc)
{
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  std::vector<std::pair<Pose, Pose>> list;
  while ((int) list.size() < count) {
    const Vec3 dir(uni(rng), uni(rng), uni(rng));
    if (dir.norm() > 1.0 || dir.norm() < 1e-3) continue;
    const double distance = s.circumradius * (uni(rng) + 1.0);
    const Pose a{Vec3::Zero(), PolyTest::random_rotation(rng)}, b{distance * dir.normalized(), PolyTest::random_rotation(rng)};
    if (calc.volume(s, a, s, b) == 0.0) list.push_back({a, b});
  }
  return list;
}

}    // namespace

int main(int argc, char **argv)
{
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s SHAPE_LIBRARY SHAPE DATA_FILE [skin]\n", argv[0]);
    return 1;
  }
  std::ifstream library(argv[1]);
  const std::vector<ConvexShape> shapes = read_shape_library(library, argv[1]);
  const auto shape = std::find_if(shapes.begin(), shapes.end(), [&](const ConvexShape &s) { return s.name == argv[2]; });
  if (shape == shapes.end()) {
    std::fprintf(stderr, "no shape %s in %s\n", argv[2], argv[1]);
    return 1;
  }
  const ConvexShape &s = *shape;
  const double skin = argc > 4 ? std::atof(argv[4]) : 0.3;
  std::vector<std::pair<Pose, Pose>> groups[EXITS];
  OverlapCalculator calc;
  std::vector<std::pair<Pose, Pose>> pairs_in;
  if (std::string(argv[3]) == "random")
    pairs_in = random_separated_poses(s, 20000, calc);
  else
    for (const auto &p : PackingBench::packing_pairs(argv[3], 2.0 * s.circumradius + skin))
      pairs_in.push_back({{p.xa, p.qa}, {p.xb, p.qb}});
  for (const auto &p : pairs_in) groups[exit_of(s, p.first, p.second, calc)].push_back(p);
  std::size_t pairs = 0;
  double ns[EXITS], total = 0.0;
  for (int e = 0; e < EXITS; ++e) {
    pairs += groups[e].size();
    ns[e] = groups[e].empty() ? 0.0 : nanoseconds_per_call(s, groups[e], calc);
    total += ns[e] * groups[e].size();
  }
  std::printf("%s, %s: %zu pairs within 2 circumradii + %g\n\n", argv[2], argv[3], pairs, skin);
  std::printf("| where the call ends | pairs | share | ns per call | share of the time |\n|---|---:|---:|---:|---:|\n");
  for (int e = 0; e < EXITS; ++e)
    std::printf("| %s | %zu | %.1f%% | %.0f | %.1f%% |\n", EXIT_NAMES[e], groups[e].size(), 100.0 * groups[e].size() / pairs,
                ns[e], 100.0 * ns[e] * groups[e].size() / total);
  return 0;
}
