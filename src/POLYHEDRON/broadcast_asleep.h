/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#ifndef LMP_BROADCAST_ASLEEP_H
#define LMP_BROADCAST_ASLEEP_H

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <thread>

namespace LAMMPS_NS {

// MPI_Bcast from rank 0 after rank 0's long serial work (polyhedron/newton's factorizations: a
// second at N = 2000): the other ranks wait asleep instead of in MPI's polling, which keeps their
// cores busy (92% of rank 1's time at N = 2000), so those cores serve rank 0's BLAS threads or
// other jobs. They poll as MPI_Bcast would for the first SPIN, then sleep a 32nd of the wait so
// far (at most 1 ms; Linux adds about 50 us): waits up to SPIN are as before and longer ones end
// within a few percent of their length. The data and their order are those of MPI_Bcast. Collective.
inline void broadcast_asleep(void *buffer, int count, MPI_Datatype type, MPI_Comm world)
{
#ifdef MPI_STUBS
  // LAMMPS's serial MPI stubs have no non-blocking collectives, and one rank has no one waiting
  MPI_Bcast(buffer, count, type, 0, world);
#else
  using namespace std::chrono;
  constexpr microseconds SPIN(1000), LONGEST_SLEEP(1000);
  int me;
  MPI_Comm_rank(world, &me);
  MPI_Request request;
  MPI_Ibcast(buffer, count, type, 0, world, &request);
  if (me == 0) {
    MPI_Wait(&request, MPI_STATUS_IGNORE);
    return;
  }
  const steady_clock::time_point start = steady_clock::now();
  int done = 0;
  MPI_Test(&request, &done, MPI_STATUS_IGNORE);
  while (!done) {
    const microseconds waited = duration_cast<microseconds>(steady_clock::now() - start);
    if (waited > SPIN) std::this_thread::sleep_for(std::min(waited / 32, LONGEST_SLEEP));
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
  }
#endif
}

}    // namespace LAMMPS_NS

#endif
