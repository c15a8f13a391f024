/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(POLYHEDRON_CG_HISTORY,FixPolyhedronCGHistory);
// clang-format on
#else

#ifndef LMP_FIX_POLYHEDRON_CG_HISTORY_H
#define LMP_FIX_POLYHEDRON_CG_HISTORY_H

#include "fix.h"

namespace LAMMPS_NS {

// Internal to min_style polyhedron/cg, which creates it: the search of a minimization in progress
// (direction, last force, force . direction, last energy drop) goes into restart files written
// inside it, and a minimization started from such a file goes on with that search instead of a
// steepest-descent step, as it would have without the restart. The search is global restart data,
// by atom ID, and only while a minimization runs: per-atom restart data would make LAMMPS refuse
// change_box, displace_atoms and create_atoms after read_restart, which fix jam's resume needs.
class FixPolyhedronCGHistory : public Fix {
 public:
  static constexpr const char *ID = "POLYHEDRON_CG_HISTORY";
  static constexpr int VALUES = 12;    // per atom: the direction (x, u), the last force (x, u)

  FixPolyhedronCGHistory(class LAMMPS *, int, char **);
  ~FixPolyhedronCGHistory() override;
  int setmask() override { return 0; }

  // restart files written while `search` is set hold it (nullptr: nothing)
  void track(class MinPolyhedronCG *search);
  // the search a restart file held for the state at this timestep into `search`; false if none
  bool resume(class MinPolyhedronCG &search);

  void write_restart(FILE *) override;
  void restart(char *) override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  double memory_usage() override;

 private:
  class MinPolyhedronCG *tracked;
  double **stored;    // per atom, as read from a restart file
  bool restored;      // a restart file held a search for every atom, at timestep restored_step
  bigint restored_step;
  double restored_along, restored_drop;
};

}    // namespace LAMMPS_NS

#endif
#endif
