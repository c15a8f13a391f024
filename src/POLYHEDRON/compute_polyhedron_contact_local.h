/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(polyhedron/contact/local,ComputePolyhedronContactLocal);
// clang-format on
#else

#ifndef LMP_COMPUTE_POLYHEDRON_CONTACT_LOCAL_H
#define LMP_COMPUTE_POLYHEDRON_CONTACT_LOCAL_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputePolyhedronContactLocal : public Compute {
 public:
  ComputePolyhedronContactLocal(class LAMMPS *, int, char **);
  ~ComputePolyhedronContactLocal() override;
  void init() override;
  void compute_local() override;
  double memory_usage() override;

 private:
  class PairPolyhedronOverlap *pair;
  int nmax;
};

}    // namespace LAMMPS_NS

#endif
#endif
