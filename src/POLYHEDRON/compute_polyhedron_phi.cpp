/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#include "compute_polyhedron_phi.h"

#include "atom.h"
#include "atom_vec_polyhedron.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "pair_polyhedron_overlap.h"
#include "rank_sums.h"
#include "update.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputePolyhedronPhi::ComputePolyhedronPhi(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), avec(nullptr)
{
  if (narg != 3) error->all(FLERR, "Illegal compute polyhedron/phi command: expected no arguments");
  scalar_flag = 1;
  extscalar = 0;
}

/* ---------------------------------------------------------------------- */

void ComputePolyhedronPhi::init()
{
  avec = AtomVecPolyhedron::require(lmp, "Compute polyhedron/phi");
}

/* ----------------------------------------------------------------------
   volume fraction of the group's particles in the simulation box
------------------------------------------------------------------------- */

double ComputePolyhedronPhi::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  const auto *pair = dynamic_cast<PairPolyhedronOverlap *>(force->pair);
  RankSums volumes(1, pair && pair->reproducible());
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) volumes.add(0, avec->shape(atom->type[i]).volume);
  double total = 0.0;
  volumes.reduce(world, &total);
  const double box = domain->dimension == 3 ? domain->xprd * domain->yprd * domain->zprd : 0.0;
  if (box <= 0.0) error->all(FLERR, "Compute polyhedron/phi needs a 3d simulation box");
  scalar = total / box;
  return scalar;
}
