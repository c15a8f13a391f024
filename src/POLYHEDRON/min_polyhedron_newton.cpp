/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Levenberg-Marquardt on the exact-gradient, difference-quotient Hessian:
   solve (H + lambda hbar I) p = -g in (x, u = D theta) per particle (hbar:
   mean positive diagonal of H), accept p when the energy drops (or, where
   the drop is below rounding, when the residual drops), and adapt lambda
   to how well the quadratic model predicted the drop (Nielsen's rule).
   Near a minimum this converges quadratically whatever the conditioning,
   which near jamming is what defeats first-order methods.
------------------------------------------------------------------------- */

#include "min_polyhedron_newton.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "modify.h"
#include "output.h"
#include "gather_on_rank0.h"
#include "pair_polyhedron_overlap.h"
#include "thermo.h"
#include "timer.h"
#include "update.h"

#include <Eigen/SparseCholesky>

#include <cfloat>
#include <climits>
#include <cmath>

using namespace LAMMPS_NS;

// energy changes this small relative to the energy are rounding, not a trend
static constexpr double ENERGY_RESOLUTION = 1.0e-14;
static constexpr double INITIAL_DAMPING = 1.0e-3;
static constexpr double LARGEST_DAMPING = 1.0e12;
// keeps rounding-level gradients along exact zero modes (a rigid translation of the packing) from
// turning into long steps
static constexpr double SMALLEST_DAMPING = 1.0e-10;

/* ---------------------------------------------------------------------- */

MinPolyhedronNewton::MinPolyhedronNewton(LAMMPS *lmp) :
    MinPolyhedron(lmp), ndof(0), damping(INITIAL_DAMPING), growth(2.0), hessians(0), stiffest(0.0)
{
}

/* ---------------------------------------------------------------------- */

void MinPolyhedronNewton::init()
{
  MinPolyhedron::init();
  if (6.0 * (double) atom->natoms > (double) INT_MAX)
    error->all(FLERR, "min_style polyhedron/newton: {} particles are too many for one Hessian", atom->natoms);
  damping = INITIAL_DAMPING;
  growth = 2.0;
  hessians = 0;
}

/* ---------------------------------------------------------------------- */

void MinPolyhedronNewton::setup_style()
{
  if (!atom->tag_enable || !atom->tag_consecutive())
    error->all(FLERR, "min_style polyhedron/newton indexes its Hessian by atom ID and needs IDs 1 to N "
               "(reset_atoms id renumbers them)");
  // its steps come from the pair style's Hessian, which knows nothing of forces a fix changes
  for (const auto &fix : modify->get_fix_list())
    if ((fix->setmask() & (FixConst::MIN_POST_FORCE | FixConst::MIN_PRE_REVERSE | FixConst::MIN_PRE_FORCE)) &&
        !utils::strmatch(fix->style, "^halt$"))
      error->all(FLERR, "min_style polyhedron/newton steps on the pair style's Hessian and cannot honour fix {} "
                 "({}), which changes forces during minimization; use min_style polyhedron/fire", fix->id,
                 fix->style);
  ndof = 6 * (int) atom->natoms;
  step.assign(ndof, 0.0);
  if (comm->me == 0)
    utils::logmesg(lmp, "  Parameters for polyhedron/newton: dmax {} rotations {} dofs {}\n", dmax,
                   pair->rotates() ? "yes" : "no", ndof);
}

/* ---------------------------------------------------------------------- */

void MinPolyhedronNewton::reset_vectors()
{
  nvec = 3 * atom->nlocal;
  xvec = nvec ? atom->x[0] : nullptr;
  fvec = nvec ? atom->f[0] : nullptr;
}

/* ----------------------------------------------------------------------
   dE/d(x, u) of every particle, by ID, on rank 0
------------------------------------------------------------------------- */

void MinPolyhedronNewton::gather_gradient()
{
  std::vector<double> local(ndof, 0.0);
  double **f = atom->f, **torque = atom->torque;
  for (int i = 0; i < atom->nlocal; i++) {
    const int at = 6 * (int) (atom->tag[i] - 1);
    const double d = pair->diameter(i);
    for (int k = 0; k < 3; k++) {
      local[at + k] = -f[i][k];
      local[at + 3 + k] = -torque[i][k] / d;
    }
  }
  gradient.assign(comm->me == 0 ? ndof : 0, 0.0);
  MPI_Reduce(local.data(), gradient.data(), ndof, MPI_DOUBLE, MPI_SUM, 0, world);
}

/* ----------------------------------------------------------------------
   every rank's pair blocks, assembled into one sparse matrix on rank 0
------------------------------------------------------------------------- */

void MinPolyhedronNewton::gather_hessian()
{
  pair->hessian_triplets(triplets);
  hessians++;
  const std::vector<double> all = gather_on_rank0(triplets, MPI_DOUBLE, world);
  if (comm->me == 0) {
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(all.size() / 3);
    for (size_t n = 0; n + 2 < all.size(); n += 3) entries.emplace_back((int) all[n], (int) all[n + 1], all[n + 2]);
    hessian.resize(ndof, ndof);
    hessian.setFromTriplets(entries.begin(), entries.end());
    stiffest = ndof ? hessian.diagonal().maxCoeff() : 0.0;
  }
  MPI_Bcast(&stiffest, 1, MPI_DOUBLE, 0, world);
}

/* ----------------------------------------------------------------------
   coordinates are exact only to about DBL_EPSILON |x|; the stiffest
   contact turns that into a force error, which sets the smallest relative
   residual any minimizer can reach (near jamming, where contact forces
   vanish, it rises)
------------------------------------------------------------------------- */

double MinPolyhedronNewton::precision_floor()
{
  double largest = 0.0, farthest = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < 3; k++) largest = MAX(largest, fabs(atom->x[i][k]));
  MPI_Allreduce(&largest, &farthest, 1, MPI_DOUBLE, MPI_MAX, world);
  double local[2] = {pair->contact_force_sum(), pair->contact_count()}, global[2];
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, world);
  if (global[0] <= 0.0) return 0.0;
  return DBL_EPSILON * farthest * stiffest / (global[0] / global[1]);
}

/* ----------------------------------------------------------------------
   rank 0 solves (H + lambda hbar I) p = -g, raising lambda until the
   matrix is positive definite; no dof moves more than dmax. Everyone gets
   p, the predicted energy drop -(g.p + p.H.p / 2) and lambda.
------------------------------------------------------------------------- */

bool MinPolyhedronNewton::solve_step(double &predicted)
{
  double header[3] = {0.0, 0.0, damping};    // solved, predicted drop, damping
  if (comm->me == 0) {
    const Eigen::Map<const Eigen::VectorXd> g(gradient.data(), ndof);
    const Eigen::VectorXd diagonal = hessian.diagonal();
    double sum = 0.0;
    int positive = 0;
    for (int k = 0; k < ndof; k++)
      if (diagonal[k] > 0.0) {
        sum += diagonal[k];
        positive++;
      }
    const double hbar = positive ? sum / positive : 1.0;
    Eigen::SparseMatrix<double> identity(ndof, ndof);
    identity.setIdentity();
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
    for (; damping <= LARGEST_DAMPING; damping *= 10.0) {
      ldlt.compute(hessian + (damping * hbar) * identity);
      if (ldlt.info() == Eigen::Success && ldlt.vectorD().minCoeff() > 0.0) break;
    }
    if (damping <= LARGEST_DAMPING) {
      Eigen::VectorXd p = ldlt.solve(-g);
      const double largest = p.cwiseAbs().maxCoeff();
      if (largest > dmax) p *= dmax / largest;
      header[0] = 1.0;
      header[1] = -(g.dot(p) + 0.5 * p.dot(hessian * p));
      // in the units of Min's energies, which follow thermo_modify norm
      if (output->thermo->normflag) header[1] /= (double) atom->natoms;
      Eigen::Map<Eigen::VectorXd>(step.data(), ndof) = p;
    }
    header[2] = damping;
  }
  MPI_Bcast(header, 3, MPI_DOUBLE, 0, world);
  damping = header[2];
  if (header[0] == 0.0) return false;
  MPI_Bcast(step.data(), ndof, MPI_DOUBLE, 0, world);
  predicted = header[1];
  return true;
}

/* ----------------------------------------------------------------------
   x += sign p_x, q <- exp(sign p_u / D) q for the local particles
------------------------------------------------------------------------- */

void MinPolyhedronNewton::move_by(double sign)
{
  double **x = atom->x;
  const bool rotates = pair->rotates();
  for (int i = 0; i < atom->nlocal; i++) {
    const double *p = &step[6 * (int) (atom->tag[i] - 1)];
    for (int k = 0; k < 3; k++) x[i][k] += sign * p[k];
    if (rotates) rotate_by(i, p + 3, sign);
  }
}

/* ---------------------------------------------------------------------- */

int MinPolyhedronNewton::iterate(int maxiter)
{
  const int stop = newton_iterations(maxiter);
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "  polyhedron/newton: {} Hessians (each 24 pair-gradient calls per touching pair), final "
                   "damping {:.3g}, residual floor of double-precision coordinates {:.3g}\n",
                   hessians, damping, floor_estimate);
  return stop;
}

/* ---------------------------------------------------------------------- */

int MinPolyhedronNewton::newton_iterations(int maxiter)
{
  alpha_final = 0.0;
  double last_before = ecurrent, last_after = ecurrent;    // energies around the last accepted step
  double residual = relative_residual();                    // of the current state
  for (int iter = 0; iter < maxiter; iter++) {
    if (timer->check_timeout(niter)) return TIMEOUT;
    const bigint ntimestep = ++update->ntimestep;
    niter++;
    if (fnorm_sqr() == 0.0) return ZEROFORCE;

    const double before = ecurrent, residual_before = residual;
    gather_gradient();
    gather_hessian();
    bool accepted = false;
    double residual_after = residual_before;
    while (!accepted) {
      double predicted = 0.0;
      if (!solve_step(predicted)) break;
      move_by(1.0);
      ecurrent = energy_force(0);
      neval++;
      residual_after = relative_residual();
      const double drop = before - ecurrent;
      accepted = fabs(drop) > ENERGY_RESOLUTION * fabs(before) ? drop > 0.0 : residual_after < residual_before;
      if (accepted) {
        const double rho = predicted > 0.0 ? drop / predicted : 0.0;
        damping = MAX(SMALLEST_DAMPING, damping * MAX(1.0 / 3.0, 1.0 - pow(2.0 * rho - 1.0, 3.0)));
        growth = 2.0;
        break;
      }
      move_by(-1.0);
      damping *= growth;
      growth *= 2.0;
      if (neval >= update->max_eval || damping > LARGEST_DAMPING) break;
    }
    if (!accepted) {
      // back where the last accepted step left it: forces of that state for the caller
      ecurrent = energy_force(0);
      neval++;
      // no step lowers energy or residual: at the precision floor that is the minimum
      floor_estimate = precision_floor();
      if (niter > 1 && converged(last_before, last_after, residual_before, floor_estimate)) return converged_code();
      return neval >= update->max_eval ? MAXEVAL : ZEROALPHA;
    }
    eprevious = last_before = before;
    last_after = ecurrent;
    residual = residual_after;
    floor_estimate = precision_floor();
    if (converged(before, ecurrent, residual_after, floor_estimate)) return converged_code();
    const int stop = finish_step(ntimestep);
    if (stop != KEEP_GOING) return stop;
  }
  return MAXITER;
}
