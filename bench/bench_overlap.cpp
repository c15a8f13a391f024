// Cost per pair of the overlap kernel in three regimes of random poses (separated inside the
// cutoff, touching overlaps typical of jamming, deep overlaps) and in "packing", the pairs of an
// example's final packing in their natural mix (packing_pairs.h), of the qhull oracle, and of two
// work floors on the same poses in the same run: F1, the pose transform and one plane test of B's centre per face of
// A; F2, all of B's vertices moved into A's frame and each tested against every plane of A.
// Run: build/bench/bench_overlap --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "polyhedron_overlap.h"
#include "../tests/kernel/shape_corpus.h"
#include "packing_pairs.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>

using namespace PolyGeom;

namespace {

enum Regime { SEPARATED, TOUCHING, DEEP, PACKING };
const char *REGIME_NAMES[] = {"separated", "touching", "deep", "packing"};
const char *SOLIDS[] = {"tetrahedron", "cube", "octahedron", "dodecahedron", "icosahedron"};

struct PosePair {
  Pose a, b;
};

bool in_regime(double v, Regime r)
{
  switch (r) {
    case SEPARATED: return v == 0.0;
    case TOUCHING: return v >= 1e-6 && v <= 1e-3;
    case DEEP: return v >= 0.1;
  }
  return false;
}

// the pairs of the solid's example packing
std::vector<PosePair> packing_poses(const std::string &name)
{
  const int solid = (int) (std::find(std::begin(SOLIDS), std::end(SOLIDS), name) - std::begin(SOLIDS));
  std::vector<PosePair> list;
  const std::string file = PackingBench::data_file(POLYHEDRON_EXAMPLES_DIR, solid);
  for (const auto &p : PackingBench::packing_pairs(file, 2.0 * PolyTest::platonic(name).circumradius))
    list.push_back({{p.xa, p.qa}, {p.xb, p.qb}});
  return list;
}

// 256 random poses of the pair in the regime, B's centre within the bounding-sphere cutoff, or
// the pairs of its packing.
const std::vector<PosePair> &poses(const std::string &na, const std::string &nb, Regime r)
{
  static std::map<std::string, std::vector<PosePair>> cache;
  auto &list = cache[na + nb + REGIME_NAMES[r]];
  if (!list.empty()) return list;
  if (r == PACKING) return list = packing_poses(na);
  const ConvexShape &a = PolyTest::platonic(na), &b = PolyTest::platonic(nb);
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  OverlapCalculator calc;
  const double reach = a.circumradius + b.circumradius;
  const double near = r == DEEP ? 0.5 : 1.0, far = r == TOUCHING ? 0.4 : 0.0;
  while (list.size() < 256) {
    Vec3 dir(uni(rng), uni(rng), uni(rng));
    if (dir.norm() > 1.0 || dir.norm() < 1e-3) continue;
    const double dist = reach * (far + (near - far) * (0.5 * (uni(rng) + 1.0)));
    PosePair p{{Vec3::Zero(), PolyTest::random_rotation(rng)}, {dist * dir.normalized(), PolyTest::random_rotation(rng)}};
    if (in_regime(calc.volume(a, p.a, b, p.b), r)) list.push_back(p);
  }
  return list;
}

// the benchmark loop: `work` on the regime's poses in turn
template <class Work> void over_poses(benchmark::State &state, const std::vector<PosePair> &list, Work work)
{
  std::size_t i = 0;
  for (auto _ : state) {
    work(list[i]);
    if (++i == list.size()) i = 0;
  }
}

void BM_Kernel(benchmark::State &state, std::string na, std::string nb, Regime r, unsigned want)
{
  const ConvexShape &a = PolyTest::platonic(na), &b = PolyTest::platonic(nb);
  OverlapCalculator calc;
  Overlap out;
  over_poses(state, poses(na, nb, r), [&](const PosePair &p) {
    calc.compute(a, p.a, b, p.b, out, want);
    benchmark::DoNotOptimize(out);
  });
}

void BM_QhullOracle(benchmark::State &state, std::string na, std::string nb, Regime r)
{
  const ConvexShape &a = PolyTest::platonic(na), &b = PolyTest::platonic(nb);
  over_poses(state, poses(na, nb, r),
             [&](const PosePair &p) { benchmark::DoNotOptimize(PolyTest::oracle_volume(a, p.a, b, p.b)); });
}

// the relative pose as the kernel forms it: B's body frame -> A's, B's centre in A's frame
void relative_pose(const PosePair &p, Mat3 &rab, Vec3 &ta)
{
  const Mat3 ra = p.a.q.toRotationMatrix(), rb = p.b.q.toRotationMatrix();
  rab = ra.transpose() * rb;
  ta = ra.transpose() * (p.b.x - p.a.x);
}

// how far point w (A's frame) lies outside A's farthest face plane
double farthest_outside(const ConvexShape &a, const Vec3 &w)
{
  double farthest = -HUGE_VAL;
  for (std::size_t f = 0; f < a.normals.size(); ++f) farthest = std::max(farthest, a.normals[f].dot(w) - a.offsets[f]);
  return farthest;
}

void BM_FloorF1(benchmark::State &state, std::string na, std::string nb, Regime r)
{
  const ConvexShape &a = PolyTest::platonic(na);
  over_poses(state, poses(na, nb, r), [&](const PosePair &p) {
    Mat3 rab;
    Vec3 ta;
    relative_pose(p, rab, ta);
    benchmark::DoNotOptimize(farthest_outside(a, ta));
    benchmark::DoNotOptimize(rab);
  });
}

void BM_FloorF2(benchmark::State &state, std::string na, std::string nb, Regime r)
{
  const ConvexShape &a = PolyTest::platonic(na), &b = PolyTest::platonic(nb);
  over_poses(state, poses(na, nb, r), [&](const PosePair &p) {
    Mat3 rab;
    Vec3 ta;
    relative_pose(p, rab, ta);
    int inside = 0;
    for (const Vec3 &v : b.vertices) inside += farthest_outside(a, rab * v + ta) < 0.0;
    benchmark::DoNotOptimize(inside);
  });
}

const int REGISTERED = [] {
  for (const char *name : SOLIDS)
    for (Regime r : {SEPARATED, TOUCHING, DEEP, PACKING}) {
      const std::string tag = std::string(name) + "/" + REGIME_NAMES[r];
      benchmark::RegisterBenchmark(("kernel/" + tag).c_str(), BM_Kernel, name, name, r, WANT_GRADIENT | WANT_TORQUE);
      benchmark::RegisterBenchmark(("volume_only/" + tag).c_str(), BM_Kernel, name, name, r, WANT_VOLUME);
      benchmark::RegisterBenchmark(("with_contact/" + tag).c_str(), BM_Kernel, name, name, r, WANT_ALL);
      if (r == TOUCHING || r == DEEP) benchmark::RegisterBenchmark(("qhull_oracle/" + tag).c_str(), BM_QhullOracle, name, name, r);
      benchmark::RegisterBenchmark(("floor_f1/" + tag).c_str(), BM_FloorF1, name, name, r);
      benchmark::RegisterBenchmark(("floor_f2/" + tag).c_str(), BM_FloorF2, name, name, r);
    }
  return 0;
}();

}    // namespace

BENCHMARK_MAIN();
