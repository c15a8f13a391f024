/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#ifndef LMP_GATHER_ON_RANK0_H
#define LMP_GATHER_ON_RANK0_H

#include <mpi.h>

#include <vector>

namespace LAMMPS_NS {

// where each rank's block starts in the concatenation of blocks of these sizes
inline std::vector<int> block_offsets(const std::vector<int> &counts)
{
  std::vector<int> offsets(counts.size(), 0);
  for (std::size_t p = 1; p < counts.size(); p++) offsets[p] = offsets[p - 1] + counts[p - 1];
  return offsets;
}

// Every rank's `mine`, concatenated in rank order on rank 0 (empty elsewhere); collective.
template <class T> std::vector<T> gather_on_rank0(const std::vector<T> &mine, MPI_Datatype type, MPI_Comm world)
{
  int me, nprocs;
  MPI_Comm_rank(world, &me);
  MPI_Comm_size(world, &nprocs);
  const int count = (int) mine.size();
  std::vector<int> counts(nprocs), offsets(nprocs, 0);
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  std::vector<T> all;
  if (me == 0) {
    offsets = block_offsets(counts);
    all.resize((size_t) offsets.back() + counts.back());
  }
  MPI_Gatherv(mine.data(), count, type, all.data(), counts.data(), offsets.data(), type, 0, world);
  return all;
}

// The same concatenation on every rank; collective.
template <class T> std::vector<T> gather_on_all_ranks(const std::vector<T> &mine, MPI_Datatype type, MPI_Comm world)
{
  int nprocs;
  MPI_Comm_size(world, &nprocs);
  const int count = (int) mine.size();
  std::vector<int> counts(nprocs);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  const std::vector<int> offsets = block_offsets(counts);
  std::vector<T> all((size_t) offsets.back() + counts.back());
  MPI_Allgatherv(mine.data(), count, type, all.data(), counts.data(), offsets.data(), type, world);
  return all;
}

}    // namespace LAMMPS_NS

#endif
