/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#include "orient_polyhedra.h"

#include "atom.h"
#include "atom_vec_polyhedron.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "random_park.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   orient_polyhedra group-ID random seed
   orient_polyhedra group-ID quat w i j k
------------------------------------------------------------------------- */

void OrientPolyhedra::command(int narg, char **arg)
{
  auto avec = dynamic_cast<AtomVecPolyhedron *>(atom->style_match("polyhedron"));
  if (!avec) error->all(FLERR, "orient_polyhedra requires atom_style polyhedron");
  if (domain->box_exist == 0) error->all(FLERR, "orient_polyhedra command before simulation box is defined");
  if (narg < 2) error->all(FLERR, "Illegal orient_polyhedra command: expected group-ID and random or quat");
  const int igroup = group->find(arg[0]);
  if (igroup < 0) error->all(FLERR, "orient_polyhedra: could not find group ID {}", arg[0]);
  const int groupbit = group->bitmask[igroup];

  double q[4] = {1.0, 0.0, 0.0, 0.0};
  int seed = 0;
  if (strcmp(arg[1], "random") == 0) {
    if (narg != 3) error->all(FLERR, "Illegal orient_polyhedra command: expected random seed");
    seed = utils::inumeric(FLERR, arg[2], false, lmp);
    if (seed <= 0) error->all(FLERR, "orient_polyhedra: random seed must be a positive integer");
  } else if (strcmp(arg[1], "quat") == 0) {
    if (narg != 6) error->all(FLERR, "Illegal orient_polyhedra command: expected quat w i j k");
    double norm = 0.0;
    for (int k = 0; k < 4; k++) {
      q[k] = utils::numeric(FLERR, arg[2 + k], false, lmp);
      norm += q[k] * q[k];
    }
    norm = std::sqrt(norm);
    if (!std::isfinite(norm) || norm == 0.0) error->all(FLERR, "orient_polyhedra: quaternion must be non-zero");
    for (double &c : q) c /= norm;
  } else {
    error->all(FLERR, "Illegal orient_polyhedra command: unknown keyword {}", arg[1]);
  }

  // seeding from each particle's coordinates makes the orientations independent of the
  // number of MPI ranks; four Gaussians normalized give a uniformly random rotation
  RanPark random(lmp, seed > 0 ? seed : 1);
  bigint count = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    double *qi = avec->quat[i];
    if (seed > 0) {
      double norm;
      random.reset(seed, atom->x[i]);
      do {
        norm = 0.0;
        for (int k = 0; k < 4; k++) {
          qi[k] = random.gaussian();
          norm += qi[k] * qi[k];
        }
      } while (norm < 1.0e-12);
      for (int k = 0; k < 4; k++) qi[k] /= std::sqrt(norm);
    } else {
      for (int k = 0; k < 4; k++) qi[k] = q[k];
    }
    count++;
  }
  bigint total = 0;
  MPI_Allreduce(&count, &total, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (comm->me == 0) utils::logmesg(lmp, "Oriented {} polyhedra\n", total);
}
