/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(polyhedron/contacts,ComputePolyhedronContacts);
// clang-format on
#else

#ifndef LMP_COMPUTE_POLYHEDRON_CONTACTS_H
#define LMP_COMPUTE_POLYHEDRON_CONTACTS_H

#include "compute.h"

#include <vector>

namespace LAMMPS_NS {

class ComputePolyhedronContacts : public Compute {
 public:
  ComputePolyhedronContacts(class LAMMPS *, int, char **);
  ~ComputePolyhedronContacts() override;
  void init() override;
  void compute_vector() override;

 private:
  class PairPolyhedronOverlap *pair;
  void backbone_contacts(const std::vector<struct PolyhedronContact> &, double &z, double &rattlers);
};

}    // namespace LAMMPS_NS

#endif
#endif
