// broadcast_asleep (polyhedron/newton's broadcasts after rank 0's factorizations): the data and
// order of MPI_Bcast, and a rank waiting for rank 0's long serial work sleeps instead of polling.
// Run on 2 or more ranks; exits non-zero on failure.
#include "broadcast_asleep.h"

#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <vector>

namespace {

double thread_cpu_seconds()
{
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return (double) t.tv_sec + 1e-9 * (double) t.tv_nsec;
}

// rank 0's stand-in for a factorization: a busy loop of this many seconds
double busy_for(double seconds)
{
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  double x = 1.0;
  while (std::chrono::steady_clock::now() < until)
    for (int k = 0; k < 1000; k++) x = x * 1.0000001 + 1e-9;
  return x;
}

}    // namespace

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  int me, ranks;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  int failures = 0;
  auto check = [&](bool ok, const char *what) {
    if (!ok) {
      std::printf("rank %d: FAIL: %s\n", me, what);
      failures++;
    }
  };
  check(ranks >= 2, "needs at least 2 ranks");

  // the same data as MPI_Bcast, doubles and ints, one after the other
  std::vector<double> asleep(1000, -1.0), plain(1000, -2.0);
  int flag = -1, plain_flag = -2;
  if (me == 0)
    for (int k = 0; k < 1000; k++) asleep[k] = plain[k] = 0.1 * k - 3.0;
  if (me == 0) flag = plain_flag = 7;
  LAMMPS_NS::broadcast_asleep(asleep.data(), 1000, MPI_DOUBLE, MPI_COMM_WORLD);
  LAMMPS_NS::broadcast_asleep(&flag, 1, MPI_INT, MPI_COMM_WORLD);
  MPI_Bcast(plain.data(), 1000, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  MPI_Bcast(&plain_flag, 1, MPI_INT, 0, MPI_COMM_WORLD);
  check(asleep == plain, "doubles differ from MPI_Bcast's");
  check(flag == plain_flag && flag == 7, "int differs from MPI_Bcast's");

  // rank 0 works for 0.4 s before it broadcasts: the others spend their wait asleep
  double value = 0.0;
  const double cpu_before = thread_cpu_seconds();
  const double wall_before = MPI_Wtime();
  if (me == 0) value = busy_for(0.4) > 0.0 ? 42.0 : 0.0;
  LAMMPS_NS::broadcast_asleep(&value, 1, MPI_DOUBLE, MPI_COMM_WORLD);
  const double cpu = thread_cpu_seconds() - cpu_before, wall = MPI_Wtime() - wall_before;
  check(value == 42.0, "value after the long wait");
  if (me != 0) {
    check(wall >= 0.35, "the wait ended before rank 0's work");
    // polling would take all of it; the first millisecond polls, the sleeps cost a little
    check(cpu < 0.2 * wall, "the waiting rank used its core");
    std::printf("rank %d waited %.3f s using %.3f s of CPU\n", me, wall, cpu);
  }
  int total = 0;
  MPI_Allreduce(&failures, &total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  if (me == 0) std::printf("%s\n", total ? "FAILED" : "passed");
  MPI_Finalize();
  return total ? 1 : 0;
}
