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
#include "pair_polyhedron_overlap.h"
#include "error.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   compute ID group polyhedron/fnorm [relative]
------------------------------------------------------------------------- */

ComputePolyhedronFnorm::ComputePolyhedronFnorm(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr), relative(false)
{
  if (narg > 4 || (narg == 4 && strcmp(arg[3], "relative") != 0))
    error->all(FLERR, "Illegal compute polyhedron/fnorm command: expected no argument or 'relative'");
  relative = narg == 4;
  scalar_flag = 1;
  extscalar = 0;
}

/* ---------------------------------------------------------------------- */

void ComputePolyhedronFnorm::init()
{
  AtomVecPolyhedron::require(lmp, "Compute polyhedron/fnorm");
  pair = PairPolyhedronOverlap::require(lmp, "Compute polyhedron/fnorm");
}

/* ----------------------------------------------------------------------
   sqrt(sum |F_i|^2 + |torque_i / D_i|^2): the length of the energy gradient
   the minimizer sees (D_i: bounding-sphere diameter), unlike thermo fnorm,
   which ignores torques; relative: the root mean square of that per
   particle over the mean contact force |F_ij| of the last force evaluation
------------------------------------------------------------------------- */

double ComputePolyhedronFnorm::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  RankSums local(4, pair->reproducible());
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    local.add(0, pair->gradient_sqr(i));
    local.add(1, 1.0);
  }
  pair->add_contact_sums(local, 2);
  double total[4];
  local.reduce(world, total);
  scalar = relative ? PairPolyhedronOverlap::relative_residual(total[0], total[1], total[2], total[3])
                    : std::sqrt(total[0]);
  return scalar;
}
