/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Polak-Ribiere conjugate gradients in the metric of Smith, Alam and
   Fisher (2010, Eqs. 3-9): per particle the centroid and u = D theta
   (theta a space-frame rotation vector applied as q <- exp(theta) q at the
   current orientation, D the bounding-sphere diameter), whose force is
   torque / D. The line search of their Appendix B: the first bracket
   0 < alpha <= 2 E_(k-1) D_E^(k-1) / |f'(0)| (where a quadratic has its
   minimum if it drops as much as the last iteration did), cut by tens
   until f(alpha) <= f(0) (their rho = 0), widened by twos until
   f'(alpha) > 0, then sectioned until |f'(alpha)| <= sigma |f'(0)|,
   sigma = 0.033. D_E is relative with no absolute floor, where LAMMPS's
   min_style cg adds 1e-8 to the energy in its etol test.
------------------------------------------------------------------------- */

#include "min_polyhedron_cg.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_minimize.h"
#include "fix_polyhedron_cg_history.h"
#include "modify.h"
#include "pair_polyhedron_overlap.h"
#include "rank_sums.h"
#include "timer.h"
#include "update.h"

#include <cfloat>
#include <cmath>

using namespace LAMMPS_NS;

// the paper's two-sided slope test |f'(alpha)| <= SIGMA |f'(0)| (App. B)
static constexpr double SIGMA = 0.033;
// widenings by two and sections of a bracket before a line search takes the best point it has
static constexpr int MAX_WIDENINGS = 60;
static constexpr int MAX_SECTIONS = 60;
// a section at the zero of the secant of f' closer than this fraction of the bracket to one of
// its ends is replaced by the golden-section point, which shrinks the bracket for certain
static constexpr double SAFEGUARD = 0.05;
static constexpr double GOLDEN = 0.3819660112501051;    // (3 - sqrt 5) / 2

/* ---------------------------------------------------------------------- */

MinPolyhedronCG::MinPolyhedronCG(LAMMPS *lmp) :
    MinPolyhedron(lmp), hx(nullptr), hu(nullptr), fx(nullptr), fu(nullptr), last_drop(0.0), along(0.0)
{
}

MinPolyhedronCG::~MinPolyhedronCG()
{
  if (modify->get_fix_by_id(FixPolyhedronCGHistory::ID)) modify->delete_fix(FixPolyhedronCGHistory::ID);
}

/* ----------------------------------------------------------------------
   the history fix is made here, before LAMMPS's init discards what a
   restart file held for fixes not defined by then
------------------------------------------------------------------------- */

void MinPolyhedronCG::init()
{
  MinPolyhedron::init();
  if (!modify->get_fix_by_id(FixPolyhedronCGHistory::ID))
    modify->add_fix(fmt::format("{0} all {0}", FixPolyhedronCGHistory::ID));
}

FixPolyhedronCGHistory *MinPolyhedronCG::history() const
{
  return dynamic_cast<FixPolyhedronCGHistory *>(modify->get_fix_by_id(FixPolyhedronCGHistory::ID));
}

/* ----------------------------------------------------------------------
   min_modify line does not apply: the line search is the paper's
------------------------------------------------------------------------- */

void MinPolyhedronCG::setup_style()
{
  if (comm->me == 0)
    utils::logmesg(lmp, "  Parameters for polyhedron/cg: dmax {} sigma {} rotations {}\n", dmax, SIGMA,
                   pair->rotates() ? "yes" : "no");
  for (int k = 0; k < 4; k++) fix_minimize->add_vector(3);
}

/* ----------------------------------------------------------------------
   called after atoms have migrated
------------------------------------------------------------------------- */

void MinPolyhedronCG::reset_vectors()
{
  nvec = 3 * atom->nlocal;
  xvec = nvec ? atom->x[0] : nullptr;
  fvec = nvec ? atom->f[0] : nullptr;
  hx = fix_minimize->request_vector(0);
  hu = fix_minimize->request_vector(1);
  fx = fix_minimize->request_vector(2);
  fu = fix_minimize->request_vector(3);
}

/* ----------------------------------------------------------------------
   x += delta h_x, q <- exp(delta h_u / D) q for the local particles
------------------------------------------------------------------------- */

void MinPolyhedronCG::move_along(double delta)
{
  double **x = atom->x;
  const bool rotates = pair->rotates();
  for (int i = 0; i < atom->nlocal; i++) {
    for (int k = 0; k < 3; k++) x[i][k] += delta * hx[3 * i + k];
    if (rotates) rotate_by(i, &hu[3 * i], delta);
  }
}

/* ----------------------------------------------------------------------
   f'(alpha) of the state just evaluated: -(force . direction)
------------------------------------------------------------------------- */

double MinPolyhedronCG::slope_here() const
{
  RankSums sums(1, pair->reproducible());
  double **f = atom->f, **torque = atom->torque;
  for (int i = 0; i < atom->nlocal; i++) {
    const double d = pair->diameter(i);
    for (int k = 0; k < 3; k++) sums.add(0, f[i][k] * hx[3 * i + k] + torque[i][k] / d * hu[3 * i + k]);
  }
  double along_here;
  sums.reduce(world, &along_here);
  return -along_here;
}

/* ---------------------------------------------------------------------- */

double MinPolyhedronCG::largest_direction_component() const
{
  double local = 0.0, global = 0.0;
  for (int n = 0; n < 3 * atom->nlocal; n++) local = MAX(local, MAX(fabs(hx[n]), fabs(hu[n])));
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, world);
  return global;
}

/* ----------------------------------------------------------------------
   the state moved from alpha = at to alpha and evaluated there
------------------------------------------------------------------------- */

MinPolyhedronCG::Probe MinPolyhedronCG::probe(double alpha, double &at)
{
  move_along(alpha - at);
  at = alpha;
  ecurrent = energy_force(0);
  neval++;
  return {alpha, ecurrent, slope_here()};
}

/* ----------------------------------------------------------------------
   the paper's line search from alpha = 0 (the current state, energy
   ecurrent, slope -along < 0) along the direction; the state is left where
   it ends. FAILED: no alpha the coordinates resolve lowers the energy, and
   the state is back at 0.
------------------------------------------------------------------------- */

MinPolyhedronCG::Search MinPolyhedronCG::line_search(double &at)
{
  // energies within the energy's rounding of f(0) count as not above it (the paper's rho = 0):
  // at the rounding floor the slope alone decides
  const double f0 = ecurrent, slope0 = -along, rounding = ENERGY_RESOLUTION * fabs(ecurrent);
  const double hmax = largest_direction_component();
  // no dof moves further than dmax, and none by less than the coordinates' rounding
  const double cap = dmax / hmax;
  const double smallest = DBL_EPSILON * MAX(MAX(domain->xprd, domain->yprd), domain->zprd) / hmax;
  const auto slope_test = [&](const Probe &p) { return p.energy <= f0 + rounding && fabs(p.slope) <= SIGMA * fabs(slope0); };
  const auto out_of_evaluations = [&] { return neval >= update->max_eval; };
  at = 0.0;
  Probe lo{0.0, f0, slope0};
  Probe hi = probe(last_drop > 0.0 ? MIN(2.0 * last_drop / along, cap) : cap, at);
  while (hi.energy > f0 + rounding) {    // the first Goldstein condition with rho = 0
    if (hi.alpha < smallest || out_of_evaluations()) {
      probe(0.0, at);
      return hi.alpha < smallest ? Search::FAILED : Search::OUT_OF_EVALUATIONS;
    }
    hi = probe(0.1 * hi.alpha, at);
  }
  if (slope_test(hi)) return Search::FOUND;
  for (int n = 0; n < MAX_WIDENINGS && hi.slope < 0.0 && hi.alpha < cap; n++) {
    if (out_of_evaluations()) return Search::OUT_OF_EVALUATIONS;
    lo = hi;
    hi = probe(MIN(2.0 * hi.alpha, cap), at);
    if (hi.energy > lo.energy + rounding) break;    // bracketed by the rise
    if (slope_test(hi)) return Search::FOUND;
  }
  if (hi.slope < 0.0 && hi.energy <= lo.energy + rounding) return Search::FOUND;    // still downhill where dmax ends it
  // lo: f' < 0 and the lowest energy so far; hi: beyond the minimum (f' > 0 or a higher energy)
  for (int n = 0; n < MAX_SECTIONS; n++) {
    if (out_of_evaluations()) break;
    const double width = hi.alpha - lo.alpha;
    double alpha = lo.alpha + GOLDEN * width;
    if (hi.slope > 0.0) {
      const double secant = lo.alpha + width * lo.slope / (lo.slope - hi.slope);
      if (secant > lo.alpha + SAFEGUARD * width && secant < hi.alpha - SAFEGUARD * width) alpha = secant;
    }
    if (!(alpha > lo.alpha && alpha < hi.alpha)) break;    // the bracket is down to rounding
    const Probe p = probe(alpha, at);
    if (slope_test(p)) return Search::FOUND;
    if (p.energy > lo.energy + rounding || p.slope > 0.0) hi = p;
    else lo = p;
  }
  // no point passed the slope test: the lowest one found, if it is below f(0)
  if (at != lo.alpha) probe(lo.alpha, at);
  if (lo.alpha > 0.0) return out_of_evaluations() ? Search::OUT_OF_EVALUATIONS : Search::FOUND;
  return Search::FAILED;
}

/* ----------------------------------------------------------------------
   direction = force, and the force kept for the next Polak-Ribiere update
------------------------------------------------------------------------- */

void MinPolyhedronCG::steepest_descent()
{
  double **f = atom->f, **torque = atom->torque;
  RankSums sums(1, pair->reproducible());
  for (int i = 0; i < atom->nlocal; i++) {
    const double d = pair->diameter(i);
    for (int k = 0; k < 3; k++) {
      hx[3 * i + k] = fx[3 * i + k] = f[i][k];
      hu[3 * i + k] = fu[3 * i + k] = torque[i][k] / d;
    }
    sums.add(0, pair->gradient_sqr(i));
  }
  sums.reduce(world, &along);
}

/* ----------------------------------------------------------------------
   h <- F + beta h, beta = (F - F_old) . F / (F_old . F_old) (Polak and
   Ribiere; the paper's Eq. 9), or h <- F where that is not downhill.
   False when the force is zero.
------------------------------------------------------------------------- */

bool MinPolyhedronCG::next_direction()
{
  double **f = atom->f, **torque = atom->torque;
  RankSums sums(4, pair->reproducible());
  for (int i = 0; i < atom->nlocal; i++) {
    const double d = pair->diameter(i);
    for (int k = 0; k < 3; k++) {
      const int n = 3 * i + k;
      const double gx = f[i][k], gu = torque[i][k] / d;
      sums.add(0, gx * gx + gu * gu);
      sums.add(1, gx * fx[n] + gu * fu[n]);
      sums.add(2, fx[n] * fx[n] + fu[n] * fu[n]);
      sums.add(3, gx * hx[n] + gu * hu[n]);
    }
  }
  double total[4];
  sums.reduce(world, total);
  const double ff = total[0], ff_old = total[1], old_old = total[2], fh = total[3];
  if (ff == 0.0) return false;
  double beta = old_old > 0.0 ? (ff - ff_old) / old_old : 0.0;
  along = ff + beta * fh;
  if (!(along > 0.0)) {    // not downhill: restart along the force
    beta = 0.0;
    along = ff;
  }
  for (int i = 0; i < atom->nlocal; i++) {
    const double d = pair->diameter(i);
    for (int k = 0; k < 3; k++) {
      const int n = 3 * i + k;
      fx[n] = f[i][k];
      fu[n] = torque[i][k] / d;
      hx[n] = fx[n] + beta * hx[n];
      hu[n] = fu[n] + beta * hu[n];
    }
  }
  return true;
}

/* ---------------------------------------------------------------------- */

int MinPolyhedronCG::iterate(int maxiter)
{
  FixPolyhedronCGHistory *kept = history();
  kept->track(this);
  const int stop = search(maxiter, *kept);
  kept->track(nullptr);
  return stop;
}

/* ----------------------------------------------------------------------
   a search read from a restart file belongs to this state only if the
   force it was formed from is the force here (to 1e-6 of its norm): not
   after the particles, the box or the potential changed since the file
------------------------------------------------------------------------- */

bool MinPolyhedronCG::kept_force_is_the_force() const
{
  // the pair style's sums, so that with reproducible yes the decision is the same on any rank count
  double **f = atom->f, **torque = atom->torque;
  RankSums sums(2, pair->reproducible());
  for (int i = 0; i < atom->nlocal; i++) {
    const double d = pair->diameter(i);
    for (int k = 0; k < 3; k++) {
      const int n = 3 * i + k;
      const double gx = f[i][k], gu = torque[i][k] / d;
      sums.add(0, (gx - fx[n]) * (gx - fx[n]) + (gu - fu[n]) * (gu - fu[n]));
      sums.add(1, gx * gx + gu * gu);
    }
  }
  double total[2];
  sums.reduce(world, total);
  return total[0] <= 1.0e-12 * total[1];
}

/* ----------------------------------------------------------------------
   from a restart file written inside a polyhedron/cg minimization, its
   search goes on where it was; otherwise the first step is steepest descent
------------------------------------------------------------------------- */

int MinPolyhedronCG::search(int maxiter, FixPolyhedronCGHistory &kept)
{
  alpha_final = 0.0;
  resumed_search = false;
  if (fnorm_sqr() == 0.0) return ZEROFORCE;
  resumed_search = kept.resume(*this) && kept_force_is_the_force();
  if (!resumed_search) {
    steepest_descent();
    last_drop = 0.0;
  }

  for (int iter = 0; iter < maxiter; iter++) {
    if (timer->check_timeout(niter)) return TIMEOUT;
    const bigint ntimestep = ++update->ntimestep;
    niter++;

    const double before = ecurrent;
    double at = 0.0;
    const Search search = line_search(at);
    if (search == Search::FAILED) return ZEROALPHA;
    alpha_final = at;
    eprevious = before;
    last_drop = before - ecurrent;
    if (search == Search::OUT_OF_EVALUATIONS) return MAXEVAL;
    if (converged(before, ecurrent, update->ftol > 0.0 ? relative_residual() : 0.0)) return converged_code();
    if (!next_direction()) return ZEROFORCE;
    const int stop = finish_step(ntimestep);
    if (stop != KEEP_GOING) return stop;
  }
  return MAXITER;
}
