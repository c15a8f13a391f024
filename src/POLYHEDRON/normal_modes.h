/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(normal_modes,NormalModes);
// clang-format on
#else

#ifndef LMP_NORMAL_MODES_H
#define LMP_NORMAL_MODES_H

#include "command.h"

#include <Eigen/Core>

#include <vector>

namespace LAMMPS_NS {

class NormalModes : public Command {
 public:
  NormalModes(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;

 private:
  int per_particle = 6;    // coordinates per particle: 6, or 3 with pair_style ... rotate no
  Eigen::MatrixXd dense_on_rank0(const std::vector<double> &triplets, const std::vector<bool> &keep) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
