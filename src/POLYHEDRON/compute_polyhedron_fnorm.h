/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(polyhedron/fnorm,ComputePolyhedronFnorm);
// clang-format on
#else

#ifndef LMP_COMPUTE_POLYHEDRON_FNORM_H
#define LMP_COMPUTE_POLYHEDRON_FNORM_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputePolyhedronFnorm : public Compute {
 public:
  ComputePolyhedronFnorm(class LAMMPS *, int, char **);
  void init() override;
  double compute_scalar() override;

 private:
  class PairPolyhedronOverlap *pair;
  bool relative;    // divided by sqrt(group count) and the mean contact force
};

}    // namespace LAMMPS_NS

#endif
#endif
