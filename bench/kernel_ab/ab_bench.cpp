// The working tree's overlap kernel against another version's on the same poses in one process,
// benchmarks interleaved at random (bench/kernel_ab.sh builds and runs it): per solid and regime
// (separated inside the cutoff, touching V/V_p 1e-6..1e-3, deep V/V_p >= 0.1, 256 poses each, and
// the pairs of the solid's example packing, as in bench_overlap), V, grad V and both torques.
#include "adapter.h"
#include "poses.h"
#include "../packing_pairs.h"

#include <benchmark/benchmark.h>

#include <map>
#include <random>
#include <vector>

namespace {

enum Regime { SEPARATED, TOUCHING, DEEP, PACKING };
const char *REGIMES[] = {"separated", "touching", "deep", "packing"};

bool in_regime(double v, Regime r)
{
  return r == SEPARATED ? v == 0.0 : r == TOUCHING ? v >= 1e-6 && v <= 1e-3 : v >= 0.1;
}

const std::vector<std::pair<Frame, Frame>> &poses(int solid, Regime r)
{
  static std::map<int, std::vector<std::pair<Frame, Frame>>> cache;
  auto &list = cache[4 * solid + r];    // one list per solid and regime
  if (!list.empty()) return list;
  if (r == PACKING) {
    const std::string file = PackingBench::data_file(EXAMPLES_DIR, solid);
    for (const auto &p : PackingBench::packing_pairs(file, 2.0 * current::circumradius(solid)))
      list.push_back({Frame{p.xa, p.qa}, Frame{p.xb, p.qb}});
    return list;
  }
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  const double reach = 2.0 * current::circumradius(solid);
  const double near = r == DEEP ? 0.5 : 1.0, far = r == TOUCHING ? 0.4 : 0.0;
  while (list.size() < 256) {
    const Eigen::Vector3d dir(uni(rng), uni(rng), uni(rng));
    if (dir.norm() > 1.0 || dir.norm() < 1e-3) continue;
    const double dist = reach * (far + (near - far) * (0.5 * (uni(rng) + 1.0)));
    const Frame a{Eigen::Vector3d::Zero(), random_rotation(rng)}, b{dist * dir.normalized(), random_rotation(rng)};
    if (in_regime(current::overlap(solid, a, b, false), r)) list.push_back({a, b});
  }
  return list;
}

template <class Kernel> void run(benchmark::State &state, int solid, Regime r, Kernel kernel)
{
  const auto &list = poses(solid, r);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto &p = list[i];
    benchmark::DoNotOptimize(kernel(solid, p.first, p.second, true));
    if (++i == list.size()) i = 0;
  }
}

}    // namespace

int main(int argc, char **argv)
{
  current::load(SHAPE_LIBRARY);
  baseline::load(SHAPE_LIBRARY);
  for (int s = 0; s < 5; s++)
    for (Regime r : {SEPARATED, TOUCHING, DEEP, PACKING}) {
      const std::string tag = std::string(SOLIDS[s]) + "/" + REGIMES[r];
      benchmark::RegisterBenchmark(("current/" + tag).c_str(),
                                   [s, r](benchmark::State &st) { run(st, s, r, current::overlap); });
      benchmark::RegisterBenchmark(("baseline/" + tag).c_str(),
                                   [s, r](benchmark::State &st) { run(st, s, r, baseline::overlap); });
    }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
}
