// Cost of one force evaluation of pair_style polyhedron/overlap, and of what each option adds:
// torques (rotate yes/no), energy and virial tallies, per-contact geometry (the contact
// computes). The scene: examples/jam/data.jam_tetra (25 tetrahedra near jamming, the
// reference run's final state) replicated 2x2x2, so 200 particles with jamming-sized overlaps.
// Run: build/bench/bench_pair --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "atom.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "pair_polyhedron_overlap.h"

#include <benchmark/benchmark.h>
#include <mpi.h>

#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace {

LAMMPS *scene(bool rotate)
{
  const char *args[] = {"bench_pair", "-log", "none", "-echo", "none", "-screen", "none", nullptr};
  auto *lmp = new LAMMPS(7, (char **) args, MPI_COMM_WORLD);
  const std::string root = POLYHEDRON_SOURCE_DIR;
  lmp->input->one("units lj");
  lmp->input->one("atom_style polyhedron " + root + "/potentials/platonic.poly tetrahedron");
  lmp->input->one(std::string("pair_style polyhedron/overlap 2.0 rotate ") + (rotate ? "yes" : "no"));
  lmp->input->one("read_data " + root + "/examples/jam/data.jam_tetra");
  lmp->input->one("replicate 2 2 2");
  lmp->input->one("run 0 post no");
  return lmp;
}

void force_evaluation(benchmark::State &state, bool rotate, int eflag, int vflag, bool contacts)
{
  LAMMPS *lmp = scene(rotate);
  auto *pair = dynamic_cast<PairPolyhedronOverlap *>(lmp->force->pair);
  std::vector<PolyhedronContact> list;
  for (auto _ : state) {
    pair->compute(eflag, vflag);
    if (contacts) pair->collect_contacts(list);
    benchmark::DoNotOptimize(lmp->atom->f[0][0]);
  }
  state.counters["particles"] = lmp->atom->natoms;
  delete lmp;
}

}    // namespace

BENCHMARK_CAPTURE(force_evaluation, full : torque energy virial, true, 1, 1, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(force_evaluation, forces and torques only, true, 0, 0, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(force_evaluation, translations only : rotate no, false, 0, 0, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(force_evaluation, full + per - contact geometry, true, 1, 1, true)->Unit(benchmark::kMicrosecond);

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  MPI_Finalize();
  return 0;
}
