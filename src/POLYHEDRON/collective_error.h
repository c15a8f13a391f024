/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#ifndef LMP_COLLECTIVE_ERROR_H
#define LMP_COLLECTIVE_ERROR_H

#include "error.h"

#include <mpi.h>

#include <string>

namespace LAMMPS_NS {

// Collective: where any rank's `mine` is non-empty, every rank raises the message of the lowest
// such rank with error->all, so that it reaches log.lammps (error->one on another rank than 0
// reaches only that rank's output). `file` and `line` are the caller's FLERR.
inline void raise_first_error(Error *error, MPI_Comm world, const std::string &mine, const std::string &file, int line)
{
  int me, nprocs, first = 0;
  MPI_Comm_rank(world, &me);
  MPI_Comm_size(world, &nprocs);
  int holder = mine.empty() ? nprocs : me;
  MPI_Allreduce(&holder, &first, 1, MPI_INT, MPI_MIN, world);
  if (first == nprocs) return;
  int length = (me == first) ? (int) mine.size() : 0;
  MPI_Bcast(&length, 1, MPI_INT, first, world);
  std::string message = (me == first) ? mine : std::string(length, ' ');
  MPI_Bcast(&message[0], length, MPI_CHAR, first, world);
  error->all(file, line, message);
}

}    // namespace LAMMPS_NS

#endif
