/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(write_shapes,WriteShapes);
// clang-format on
#else

#ifndef LMP_WRITE_SHAPES_H
#define LMP_WRITE_SHAPES_H

#include "command.h"

namespace LAMMPS_NS {

class WriteShapes : public Command {
 public:
  WriteShapes(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
