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
#include "polyhedron_overlap.h"
#include "random_park.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   orient_polyhedra group-ID random seed
   orient_polyhedra group-ID perturb angle seed
   orient_polyhedra group-ID quat w i j k
------------------------------------------------------------------------- */

void OrientPolyhedra::command(int narg, char **arg)
{
  auto avec = AtomVecPolyhedron::require(lmp, "orient_polyhedra");
  if (domain->box_exist == 0) error->all(FLERR, "orient_polyhedra command before simulation box is defined");
  if (narg < 2) error->all(FLERR, "Illegal orient_polyhedra command: expected group-ID and random or quat");
  const int igroup = group->find(arg[0]);
  if (igroup < 0) error->all(FLERR, "orient_polyhedra: could not find group ID {}", arg[0]);
  const int groupbit = group->bitmask[igroup];

  double q[4] = {1.0, 0.0, 0.0, 0.0};
  int seed = 0;
  double max_angle = 0.0;
  if (strcmp(arg[1], "random") == 0) {
    if (narg != 3) error->all(FLERR, "Illegal orient_polyhedra command: expected random seed");
    seed = utils::inumeric(FLERR, arg[2], false, lmp);
  } else if (strcmp(arg[1], "perturb") == 0) {
    if (narg != 4) error->all(FLERR, "Illegal orient_polyhedra command: expected perturb angle seed");
    max_angle = utils::numeric(FLERR, arg[2], false, lmp);
    if (!(max_angle > 0.0)) error->all(FLERR, "orient_polyhedra: perturb angle must be > 0");
    seed = utils::inumeric(FLERR, arg[3], false, lmp);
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
  if (strcmp(arg[1], "quat") != 0 && seed <= 0)
    error->all(FLERR, "orient_polyhedra: random seed must be a positive integer");

  // seeding from each particle's coordinates makes the orientations independent of the
  // number of MPI ranks; four Gaussians normalized give a uniformly random rotation
  RanPark random(lmp, seed > 0 ? seed : 1);
  bigint count = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    double *qi = atom->quat[i];
    if (seed > 0) {
      random.reset(seed, atom->x[i]);
      PolyGeom::Quat g;
      do {
        // one statement per draw: C++ leaves the order of evaluating function arguments open
        const double z = random.gaussian();
        const double y = random.gaussian();
        const double x = random.gaussian();
        const double w = random.gaussian();
        g = PolyGeom::Quat(w, x, y, z);
      } while (g.squaredNorm() < 1.0e-12);
      g.normalize();
      if (max_angle > 0.0) {
        // rotation by a uniform angle in [0, max_angle] about a random axis, applied in space
        const PolyGeom::Vec3 axis = g.vec().normalized();
        g = PolyGeom::rotation_exp(max_angle * random.uniform() * axis) * PolyGeom::Quat(qi[0], qi[1], qi[2], qi[3]);
        g.normalize();
      }
      qi[0] = g.w();
      qi[1] = g.x();
      qi[2] = g.y();
      qi[3] = g.z();
    } else {
      for (int k = 0; k < 4; k++) qi[k] = q[k];
    }
    count++;
  }
  bigint total = 0;
  MPI_Allreduce(&count, &total, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (comm->me == 0) utils::logmesg(lmp, "Oriented {} polyhedra\n", total);
}
