/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#ifdef ATOM_CLASS
// clang-format off
AtomStyle(polyhedron,AtomVecPolyhedron);
// clang-format on
#else

#ifndef LMP_ATOM_VEC_POLYHEDRON_H
#define LMP_ATOM_VEC_POLYHEDRON_H

#include "atom_vec.h"
#include "polyhedron_shape.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class AtomVecPolyhedron : public AtomVec {
 public:
  AtomVecPolyhedron(class LAMMPS *);
  ~AtomVecPolyhedron() override;
  void process_args(int, char **) override;
  void init() override;
  void grow(int) override;

  void create_atom_post(int) override;
  void data_atom_post(int) override;
  void unpack_restart_init(int) override;

  // the atom style, or an error saying that `who` needs it
  static AtomVecPolyhedron *require(class LAMMPS *, const std::string &who);

  // rigid shape of atom type t (1-based), body frame, centroid at the origin
  const PolyGeom::ConvexShape &shape(int t) const { return shapes[t - 1]; }
  int nshapes() const { return (int) shapes.size(); }

 private:
  std::vector<PolyGeom::ConvexShape> shapes;
  std::string invalid_source;    // where this rank read its first invalid quaternion, for init()'s error

  void load_shapes(const std::string &library, const std::vector<std::string> &names);
  std::string read_on_rank0(const std::string &name, const char *what, std::string *units = nullptr);
  void check_quaternion(int, const char *);
  void report_invalid_quaternions();
  void check_shape_count();
};

}    // namespace LAMMPS_NS

#endif
#endif
