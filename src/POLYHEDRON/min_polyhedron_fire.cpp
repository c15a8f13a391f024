/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   FIRE 2.0 (Bitzek et al. 2006; Guenole et al. 2020, semi-implicit Euler
   with half step back) over 6 dofs per particle: the centroid and
   u = D theta, theta a space-frame rotation vector applied as
   q <- exp(theta) q at the current orientation (no chart singularity),
   D the bounding-sphere diameter. Its generalized force is torque / D, so
   both kinds of dof carry force units and share unit masses: the metric of
   the paper's scaled CG.
------------------------------------------------------------------------- */

#include "min_polyhedron_fire.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_minimize.h"
#include "pair_polyhedron_overlap.h"
#include "timer.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

MinPolyhedronFire::MinPolyhedronFire(LAMMPS *lmp) :
    MinPolyhedron(lmp), dt(0.0), dtmax(0.0), dtmin(0.0), alpha(0.0), last_negative(0), ntimestep_start(0),
    uphill_steps(0), fresh(true), v(nullptr), w(nullptr), sums{0.0, 0.0, 0.0, 0.0, 0.0}
{
}

/* ---------------------------------------------------------------------- */

void MinPolyhedronFire::init()
{
  MinPolyhedron::init();
  if (integrator != EULERIMPLICIT)
    error->all(FLERR, "min_style polyhedron/fire integrates with min_modify integrator eulerimplicit only");
  if (abcflag) error->all(FLERR, "min_style polyhedron/fire does not implement min_modify abcfire");
  dt = update->dt;
  dtmax = tmax * dt;
  dtmin = tmin * dt;
  alpha = alpha0;
  last_negative = ntimestep_start = update->ntimestep;
  uphill_steps = 0;
}

/* ---------------------------------------------------------------------- */

void MinPolyhedronFire::setup_style()
{
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "  Parameters for polyhedron/fire: dt {} dmax {} delaystep {} dtgrow {} dtshrink {} alpha0 {} "
                   "alphashrink {} tmax {} tmin {} halfstepback {} rotations {}\n",
                   dt, dmax, delaystep, dtgrow, dtshrink, alpha0, alphashrink, tmax, tmin,
                   halfstepback_flag ? "yes" : "no", pair->rotates() ? "yes" : "no");
  fix_minimize->add_vector(3);
  fix_minimize->add_vector(3);
  fresh = true;
}

/* ----------------------------------------------------------------------
   called after atoms have migrated
------------------------------------------------------------------------- */

void MinPolyhedronFire::reset_vectors()
{
  nvec = 3 * atom->nlocal;
  xvec = nvec ? atom->x[0] : nullptr;
  fvec = nvec ? atom->f[0] : nullptr;
  v = fix_minimize->request_vector(0);
  w = fix_minimize->request_vector(1);
}

/* ----------------------------------------------------------------------
   F.v, v.v, F.F over both kinds of dof, and the contact force sums, of the
   state just evaluated, in one reduction
------------------------------------------------------------------------- */

void MinPolyhedronFire::reduce_state()
{
  RankSums local(5, pair->reproducible());
  double **f = atom->f, **torque = atom->torque;
  for (int i = 0; i < atom->nlocal; i++) {
    const double d = pair->diameter(i);
    for (int k = 0; k < 3; k++) {
      const double vk = v[3 * i + k], wk = w[3 * i + k], g = torque[i][k] / d;
      local.add(0, f[i][k] * vk + g * wk);
      local.add(1, vk * vk + wk * wk);
    }
    local.add(2, pair->gradient_sqr(i));
  }
  pair->add_contact_sums(local, 3);
  local.reduce(world, sums);
}

/* ---------------------------------------------------------------------- */

double MinPolyhedronFire::residual() const
{
  return PairPolyhedronOverlap::relative_residual(sums[2], (double) atom->natoms, sums[3], sums[4]);
}

/* ----------------------------------------------------------------------
   FIRE's inertia correction after an uphill step: x(t) -> x(t - dt/2)
------------------------------------------------------------------------- */

void MinPolyhedronFire::step_back_half()
{
  double **x = atom->x;
  const bool rotates = pair->rotates();
  for (int i = 0; i < atom->nlocal; i++) {
    for (int k = 0; k < 3; k++) x[i][k] -= 0.5 * dt * v[3 * i + k];
    if (rotates) rotate_by(i, &w[3 * i], -0.5 * dt);
  }
}

/* ---------------------------------------------------------------------- */

void MinPolyhedronFire::zero_velocities()
{
  for (int n = 0; n < 3 * atom->nlocal; n++) v[n] = w[n] = 0.0;
}

/* ---------------------------------------------------------------------- */

double MinPolyhedronFire::largest_speed() const
{
  double local = 0.0, global = 0.0;
  for (int n = 0; n < 3 * atom->nlocal; n++) local = MAX(local, MAX(fabs(v[n]), fabs(w[n])));
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, world);
  return global;
}

/* ----------------------------------------------------------------------
   semi-implicit Euler with unit masses: v += step F, FIRE's mixing
   v = scale_v v + scale_f F when going downhill, then x += dtv v
------------------------------------------------------------------------- */

void MinPolyhedronFire::advance(double step, double dtv, bool mix, double scale_v, double scale_f)
{
  double **x = atom->x, **f = atom->f, **torque = atom->torque;
  const bool rotates = pair->rotates();
  for (int i = 0; i < atom->nlocal; i++) {
    const double d = pair->diameter(i);
    for (int k = 0; k < 3; k++) {
      double &vk = v[3 * i + k], &wk = w[3 * i + k];
      const double g = torque[i][k] / d;
      vk += step * f[i][k];
      wk += step * g;
      if (mix) {
        vk = scale_v * vk + scale_f * f[i][k];
        wk = scale_v * wk + scale_f * g;
      }
    }
  }
  // no dof moves further than dmax in one step
  const double vmax = largest_speed();
  if (dtv * vmax > dmax) dtv = dmax / vmax;
  for (int i = 0; i < atom->nlocal; i++) {
    for (int k = 0; k < 3; k++) x[i][k] += dtv * v[3 * i + k];
    if (rotates) rotate_by(i, &w[3 * i], dtv);
  }
}

/* ---------------------------------------------------------------------- */

int MinPolyhedronFire::iterate(int maxiter)
{
  alpha_final = 0.0;
  if (fresh) {
    zero_velocities();
    reduce_state();
    fresh = false;
  }

  for (int iter = 0; iter < maxiter; iter++) {
    if (timer->check_timeout(niter)) return TIMEOUT;
    const bigint ntimestep = ++update->ntimestep;
    niter++;

    const bool downhill = sums[0] > 0.0;
    double scale_v = 1.0, scale_f = 0.0;
    if (downhill) {
      uphill_steps = 0;
      scale_v = 1.0 - alpha;
      scale_f = sums[2] > 0.0 ? alpha * std::sqrt(sums[1] / sums[2]) : 0.0;
      if (ntimestep - last_negative > delaystep) {
        dt = MIN(dt * dtgrow, dtmax);
        alpha *= alphashrink;
      }
    } else {
      last_negative = ntimestep;
      const bool initial_delay = delaystep_start_flag && ntimestep - ntimestep_start < delaystep;
      if (!initial_delay) {
        alpha = alpha0;
        if (dt * dtshrink >= dtmin) dt *= dtshrink;
      }
      if (max_vdotf_negatif > 0 && ++uphill_steps > max_vdotf_negatif) return MAXVDOTF;
      if (halfstepback_flag) {
        step_back_half();
        ecurrent = energy_force(0);
        neval++;
      }
      zero_velocities();
    }
    update->dt = dt;

    advance(dt, dt, downhill, scale_v, scale_f);
    eprevious = ecurrent;
    ecurrent = energy_force(0);
    neval++;
    reduce_state();

    if (sums[2] == 0.0) return ZEROFORCE;
    // an energy change means something only once the dynamics run freely after a reset
    const bool settled = update->etol <= 0.0 || ntimestep - last_negative > delaystep;
    if (settled && converged(eprevious, ecurrent, residual())) return converged_code();
    const int stop = finish_step(ntimestep);
    if (stop != KEEP_GOING) return stop;
  }
  return MAXITER;
}
