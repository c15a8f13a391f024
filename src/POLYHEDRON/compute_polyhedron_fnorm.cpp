/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#include "compute_polyhedron_fnorm.h"

#include "atom.h"
#include "atom_vec_polyhedron.h"
#include "error.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputePolyhedronFnorm::ComputePolyhedronFnorm(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), avec(nullptr)
{
  if (narg != 3) error->all(FLERR, "Illegal compute polyhedron/fnorm command: expected no arguments");
  scalar_flag = 1;
  extscalar = 0;
}

/* ---------------------------------------------------------------------- */

void ComputePolyhedronFnorm::init()
{
  avec = AtomVecPolyhedron::require(lmp, "Compute polyhedron/fnorm");
}

/* ----------------------------------------------------------------------
   sqrt(sum |F_i|^2 + |torque_i / D_i|^2): the length of the energy gradient
   the minimizer sees (D_i: bounding-sphere diameter), unlike thermo fnorm,
   which ignores torques
------------------------------------------------------------------------- */

double ComputePolyhedronFnorm::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  double **f = atom->f, **torque = atom->torque;
  double local = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double d = 2.0 * avec->shape(atom->type[i]).circumradius;
    for (int k = 0; k < 3; k++) local += f[i][k] * f[i][k] + torque[i][k] * torque[i][k] / (d * d);
  }
  double total = 0.0;
  MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, MPI_SUM, world);
  scalar = std::sqrt(total);
  return scalar;
}
