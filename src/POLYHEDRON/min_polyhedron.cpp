/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#include "min_polyhedron.h"

#include "atom.h"
#include "error.h"
#include "output.h"
#include "pair_polyhedron_overlap.h"
#include "polyhedron_rotation.h"
#include "timer.h"
#include "update.h"

#include <cfloat>
#include <cmath>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

MinPolyhedron::MinPolyhedron(LAMMPS *lmp) : Min(lmp), pair(nullptr), floor_estimate(0.0)
{
  searchflag = 0;
}

/* ---------------------------------------------------------------------- */

void MinPolyhedron::init()
{
  Min::init();
  floor_estimate = 0.0;
  pair = PairPolyhedronOverlap::require(lmp, fmt::format("min_style {}", update->minimize_style));
  if (normstyle != TWO && update->ftol > 0.0)
    error->all(FLERR, "min_style {}: ftol is a relative residual of the 2-norm; use min_modify norm two",
               update->minimize_style);
}

/* ----------------------------------------------------------------------
   q_i <- exp(step * rate / D_i) q_i
------------------------------------------------------------------------- */

void MinPolyhedron::rotate_by(int i, const double *rate, double step)
{
  const double s = step / pair->diameter(i);
  double *qi = atom->quat[i];
  const PolyGeom::Quat turned = (PolyGeom::rotation_exp(PolyGeom::Vec3(s * rate[0], s * rate[1], s * rate[2])) *
                                 PolyGeom::Quat(qi[0], qi[1], qi[2], qi[3]))
                                    .normalized();
  qi[0] = turned.w();
  qi[1] = turned.x();
  qi[2] = turned.y();
  qi[3] = turned.z();
}

/* ---------------------------------------------------------------------- */

double MinPolyhedron::relative_residual()
{
  RankSums sums(3, pair->reproducible());
  for (int i = 0; i < atom->nlocal; i++) sums.add(0, pair->gradient_sqr(i));
  pair->add_contact_sums(sums, 1);
  double global[3];
  sums.reduce(world, global);
  return PairPolyhedronOverlap::relative_residual(global[0], (double) atom->natoms, global[1], global[2]);
}

/* ---------------------------------------------------------------------- */

bool MinPolyhedron::converged(double before, double after, double residual, double floor,
                              double energy_resolution) const
{
  if (update->etol <= 0.0 && update->ftol <= 0.0) return false;
  const bool energy_ok =
      update->etol <= 0.0 || fabs(after - before) <= MAX(update->etol, energy_resolution) * fabs(before);
  const bool force_ok = update->ftol <= 0.0 || residual < MAX(update->ftol, floor);
  return energy_ok && force_ok;
}

/* ----------------------------------------------------------------------
   an unjammed packing relaxes towards E = 0 without end (no relative
   criterion holds along the way); it is there once every overlap volume
   is below the rounding of the particles' own volumes
------------------------------------------------------------------------- */

bool MinPolyhedron::overlaps_below_precision()
{
  double local = pair->largest_overlap(), global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, world);
  return global < DBL_EPSILON;
}

/* ---------------------------------------------------------------------- */

int MinPolyhedron::finish_step(bigint ntimestep)
{
  if (overlaps_below_precision()) return ZEROFORCE;
  if (neval >= update->max_eval) return MAXEVAL;
  if (output->next == ntimestep) {
    timer->stamp();
    output->write(ntimestep);
    timer->stamp(Timer::OUTPUT);
  }
  return KEEP_GOING;
}

/* ---------------------------------------------------------------------- */

int MinPolyhedron::converged_code() const
{
  return update->ftol > 0.0 ? FTOL : ETOL;
}

/* ----------------------------------------------------------------------
   force norms over centroids and orientations (Min's count forces only)
------------------------------------------------------------------------- */

double MinPolyhedron::fnorm_sqr()
{
  RankSums sums(1, pair->reproducible());
  for (int i = 0; i < atom->nlocal; i++) sums.add(0, pair->gradient_sqr(i));
  double global;
  sums.reduce(world, &global);
  return global;
}

/* ---------------------------------------------------------------------- */

double MinPolyhedron::fnorm_inf()
{
  double local = 0.0, global = 0.0;
  double **f = atom->f, **torque = atom->torque;
  for (int i = 0; i < atom->nlocal; i++) {
    const double d = pair->diameter(i);
    for (int k = 0; k < 3; k++) local = MAX(local, MAX(f[i][k] * f[i][k], torque[i][k] * torque[i][k] / (d * d)));
  }
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, world);
  return global;
}

/* ---------------------------------------------------------------------- */

double MinPolyhedron::fnorm_max()
{
  double local = 0.0, global = 0.0;
  for (int i = 0; i < atom->nlocal; i++) local = MAX(local, pair->gradient_sqr(i));
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, world);
  return global;
}
