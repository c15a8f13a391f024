/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#include "write_shapes.h"

#include "atom.h"
#include "atom_vec_polyhedron.h"
#include "comm.h"
#include "error.h"

#include <fstream>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   write_shapes prefix: one Wavefront OBJ mesh per atom type,
   prefix.<type>.<shape>.obj, body frame with the centroid at the origin
------------------------------------------------------------------------- */

void WriteShapes::command(int narg, char **arg)
{
  auto avec = AtomVecPolyhedron::require(lmp, "write_shapes");
  if (narg != 1) error->all(FLERR, "Illegal write_shapes command: expected a file prefix");
  if (comm->me != 0) return;
  for (int t = 1; t <= avec->nshapes(); t++) {
    const std::string file = fmt::format("{}.{}.{}.obj", arg[0], t, avec->shape(t).name);
    std::ofstream out(file);
    if (!out) error->one(FLERR, "write_shapes: cannot open file {}", file);
    out << PolyGeom::to_obj(avec->shape(t));
    utils::logmesg(lmp, "Wrote shape of type {} to {}\n", t, file);
  }
}
