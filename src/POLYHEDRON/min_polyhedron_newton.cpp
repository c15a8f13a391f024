/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Newton's method in a trust region on the exact-gradient,
   difference-quotient Hessian, in (x, u = D theta) per particle: the step
   minimizes the quadratic model within a radius (PolyGeom::trust_region_step,
   which also leaves saddles along their negative curvature); it is accepted
   when the energy drops (or, where the drop is below rounding, when the
   residual drops), and the radius follows how well the model predicted the
   drop. Near a minimum this converges quadratically whatever the
   conditioning, which near jamming is what defeats first-order methods.
------------------------------------------------------------------------- */

#include "min_polyhedron_newton.h"

#include "atom.h"
#include "broadcast_asleep.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "modify.h"
#include "output.h"
#include "gather_on_rank0.h"
#include "pair_polyhedron_overlap.h"
#include "polyhedron_block_cache.h"
#include "thermo.h"
#include "timer.h"
#include "update.h"

#include <algorithm>
#include <cfloat>
#include <climits>
#include <cmath>
#include <cstring>
#include <tuple>

using namespace LAMMPS_NS;

// min_modify stall's defaults: accepted steps in a row that must at least halve the residual or
// lower the energy by STALL_DROP of itself
static constexpr int STALL_STEPS = 200;
static constexpr double STALL_DROP = 1.0e-3;
// the default trust region is the ellipsoid of min_modify trust diagonal with this floor
// (bench/README.md, "Which trust region")
static constexpr double TRUST_FLOOR = 0.01;
// relative to the mean diagonal of H: below it (H + mu I) counts as singular (exact zero modes, a
// rigid translation of the packing)
static constexpr double ZERO_MODE_SHIFT = 1.0e-10;
// relative to the mean diagonal of H: negative eigenvalues closer to zero may be the error of the
// difference-quotient Hessian (about 1e-8 of its entries)
static constexpr double CURVATURE_RESOLUTION = 1.0e-7;

/* ---------------------------------------------------------------------- */

MinPolyhedronNewton::MinPolyhedronNewton(LAMMPS *lmp) :
    MinPolyhedron(lmp), ndof(0), radius(0.0), hessians(0), factorizations(0), saddles(0), extensions(0), saddles_left(0), indefinite(false), hessian_current(false), saddle_found(false), saddle_shift(0.0), stiffest(0.0), krylov(true), stall_steps(STALL_STEPS), stall_drop(STALL_DROP), trust_floor(TRUST_FLOOR), factor_first(false), stretch(STRETCH_AUTO)
{
}

/* ----------------------------------------------------------------------
   min_modify KEYWORD VALUE with VALUE one of names: its index, else an
   error naming the keyword, the value and the choices
------------------------------------------------------------------------- */

int MinPolyhedronNewton::keyword_choice(int narg, char **arg, const std::vector<std::string> &names, const char *what)
{
  if (narg < 2) utils::missing_cmd_args(FLERR, std::string("min_modify ") + arg[0], error);
  for (std::size_t k = 0; k < names.size(); k++)
    if (names[k] == arg[1]) return (int) k;
  std::string expected = names.front();
  for (std::size_t k = 1; k < names.size(); k++) expected += (k + 1 < names.size() ? ", " : " or ") + names[k];
  error->all(FLERR, "min_modify {} {}: unknown {}, expected {}", arg[0], arg[1], what, expected);
  return -1;
}

/* ----------------------------------------------------------------------
   min_modify stretch: auto is the stretched step's length where a
   factorization is cheap (Eigen's simplicial LDL^T), the radius rule where
   factorizations take the time (bench/README.md, "The radius after a
   stretched step")
------------------------------------------------------------------------- */

bool MinPolyhedronNewton::next_radius_from_stretch() const
{
  if (stretch == STRETCH_AUTO) return ndof < PolyGeom::ShiftedFactor::SUPERNODAL_ROWS;
  return stretch == STRETCH_LENGTH;
}

/* ----------------------------------------------------------------------
   min_modify subproblem exact|krylov, min_modify stall steps drop,
   min_modify trust sphere|diagonal floor, min_modify factor needed|first,
   min_modify stretch auto|rule|length
------------------------------------------------------------------------- */

int MinPolyhedronNewton::modify_param(int narg, char **arg)
{
  if (strcmp(arg[0], "subproblem") == 0) {
    krylov = keyword_choice(narg, arg, {"exact", "krylov"}, "solver") == 1;
    return 2;
  }
  if (strcmp(arg[0], "stall") == 0) {
    if (narg < 3) utils::missing_cmd_args(FLERR, "min_modify stall", error);
    const int steps = utils::inumeric(FLERR, arg[1], false, lmp);
    const double drop = utils::numeric(FLERR, arg[2], false, lmp);
    if (steps < 0) error->all(FLERR, "min_modify stall {}: the number of steps must be >= 0 (0: never)", arg[1]);
    if (!(drop >= 0.0 && drop < 1.0))
      error->all(FLERR, "min_modify stall {} {}: the relative energy drop must be in [0, 1)", arg[1], arg[2]);
    stall_steps = steps;
    stall_drop = drop;
    return 3;
  }
  if (strcmp(arg[0], "factor") == 0) {
    factor_first = keyword_choice(narg, arg, {"needed", "first"}, "choice") == 1;
    return 2;
  }
  if (strcmp(arg[0], "stretch") == 0) {
    stretch = keyword_choice(narg, arg, {"auto", "rule", "length"}, "choice");    // STRETCH_AUTO, _RULE, _LENGTH
    return 2;
  }
  if (strcmp(arg[0], "trust") == 0) {
    if (narg < 2) utils::missing_cmd_args(FLERR, "min_modify trust", error);
    if (strcmp(arg[1], "sphere") == 0) {
      trust_floor = 0.0;
      return 2;
    }
    if (strcmp(arg[1], "diagonal") != 0)
      error->all(FLERR, "min_modify trust {}: unknown trust region, expected sphere or diagonal", arg[1]);
    if (narg < 3) utils::missing_cmd_args(FLERR, "min_modify trust diagonal", error);
    const double floor = utils::numeric(FLERR, arg[2], false, lmp);
    if (!(floor > 0.0 && floor <= 1.0))
      error->all(FLERR, "min_modify trust diagonal {}: the floor must be in (0, 1]", arg[2]);
    trust_floor = floor;
    return 3;
  }
  return 0;
}

/* ---------------------------------------------------------------------- */

void MinPolyhedronNewton::init()
{
  MinPolyhedron::init();
  if (6.0 * (double) atom->natoms > (double) INT_MAX)
    error->all(FLERR, "min_style polyhedron/newton: {} particles are too many for one Hessian", atom->natoms);
  radius = dmax;
  hessians = 0;
  factorizations = 0;
  saddles = 0;
  extensions = 0;
  saddles_left = 0;
  saddle_shift = 0.0;
  saddle_found = false;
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
    utils::logmesg(lmp, "  Parameters for polyhedron/newton: dmax {} rotations {} dofs {} subproblem {} stall {} {} trust {} factor {} stretch {}\n",
                   dmax, pair->rotates() ? "yes" : "no", ndof, krylov ? "krylov" : "exact", stall_steps, stall_drop,
                   trust_floor > 0.0 ? fmt::format("diagonal {}", trust_floor) : "sphere", factor_first ? "first" : "needed",
                   fmt::format(fmt::runtime(stretch == STRETCH_AUTO ? "auto ({})" : "{}"),
                               next_radius_from_stretch() ? "length" : "rule"));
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
  gradient.setZero(comm->me == 0 ? ndof : 0);
  MPI_Reduce(local.data(), gradient.data(), ndof, MPI_DOUBLE, MPI_SUM, 0, world);
}

/* ----------------------------------------------------------------------
   every rank's pair blocks, assembled into one sparse matrix on rank 0
------------------------------------------------------------------------- */

void MinPolyhedronNewton::gather_hessian()
{
  pair->hessian_triplets(triplets);
  hessians++;
  drop_model();
  const std::vector<double> all = gather_on_rank0(triplets, MPI_DOUBLE, world);
  if (comm->me == 0) {
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(all.size() / 3);
    for (size_t n = 0; n + 2 < all.size(); n += 3) entries.emplace_back((int) all[n], (int) all[n + 1], all[n + 2]);
    // reproducible: the entries of one place summed in an order that the ranks' order cannot change
    if (pair->reproducible())
      std::sort(entries.begin(), entries.end(), [](const auto &a, const auto &b) {
        return std::make_tuple(a.row(), a.col(), a.value()) < std::make_tuple(b.row(), b.col(), b.value());
      });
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
  RankSums sums(2, pair->reproducible());
  pair->add_contact_sums(sums, 0);
  double global[2];
  sums.reduce(world, global);
  if (global[0] <= 0.0) return 0.0;
  return DBL_EPSILON * farthest * stiffest / (global[0] / global[1]);
}

/* ----------------------------------------------------------------------
   rank 0 finds the trust-region step within radius, no dof moving more
   than dmax. Everyone gets it, its length and the predicted energy drop.
------------------------------------------------------------------------- */

bool MinPolyhedronNewton::solve_step(double &predicted, double &length)
{
  double header[4] = {0.0, 0.0, 0.0, 0.0};    // solved, predicted drop, length, saddle
  if (comm->me == 0) {
    if (!model) build_model();
    if (model->solvable()) {
      PolyGeom::TrustRegionStep trust = model->step(radius);
      // the next model's search starts here (a Krylov model factors its Hessian only when a step needs it)
      if (model->smallest_shift_known()) saddle_shift = model->smallest_shift();
      Eigen::VectorXd &p = trust.p;
      if (trust_floor > 0.0) p = p.cwiseQuotient(weight);
      const double largest = p.cwiseAbs().maxCoeff();
      if (largest > dmax) p *= dmax / largest;
      header[0] = 1.0;
      header[1] = PolyGeom::model_drop(hessian, gradient, p);    // of the step as capped
      // in the units of Min's energies, which follow thermo_modify norm
      if (output->thermo->normflag) header[1] /= (double) atom->natoms;
      header[2] = trust_floor > 0.0 ? p.cwiseProduct(weight).norm() : p.norm();    // in the trust region's norm
      header[3] = model->indefinite() ? 1.0 : 0.0;
      Eigen::Map<Eigen::VectorXd>(step.data(), ndof) = p;
    }
  }
  // rank 0 may have factored a Hessian meanwhile: the others wait asleep
  broadcast_asleep(header, 4, MPI_DOUBLE, world);
  if (header[0] == 0.0) return false;
  MPI_Bcast(step.data(), ndof, MPI_DOUBLE, 0, world);
  predicted = header[1];
  length = header[2];
  indefinite = header[3] != 0.0;
  return true;
}

/* ----------------------------------------------------------------------
   the quadratic model of the last Hessian, on rank 0. With trust diagonal
   the trust region is the ellipsoid |W p| <= radius, W_k = sqrt(H_kk /
   mean H_kk) (at least sqrt(floor)): a stiff dof, such as the normal of a
   shallow face-face contact beside soft vertex-face ones, is trusted as
   far as its stiffness allows, not as far as the softest, whose moves the
   sphere then caps. The model is solved in w = W p, where the region is a
   sphere again: H -> W^-1 H W^-1, g -> W^-1 g.
------------------------------------------------------------------------- */

void MinPolyhedronNewton::build_model()
{
  const double mean = PolyGeom::mean_positive_diagonal(hessian);
  const double zero_mode_shift = ZERO_MODE_SHIFT * mean;
  const Eigen::SparseMatrix<double> *h = &hessian;
  const Eigen::VectorXd *g = &gradient;
  if (trust_floor > 0.0) {
    weight = (hessian.diagonal().cwiseMax(trust_floor * mean) / mean).cwiseSqrt();
    const Eigen::VectorXd inverse = weight.cwiseInverse();
    weighted_hessian = inverse.asDiagonal() * hessian * inverse.asDiagonal();
    weighted_gradient = inverse.cwiseProduct(gradient);
    h = &weighted_hessian;
    g = &weighted_gradient;
  }
  // a Krylov model factors its Hessian only when a step needs it, except at a saddle, whose way
  // out, the lowest mode, comes from the first factorization
  if (krylov)
    model = std::make_unique<PolyGeom::KrylovTrustRegionModel>(*h, *g, zero_mode_shift, saddle_shift,
                                                               factor_first || saddle_found);
  else
    model = std::make_unique<PolyGeom::TrustRegionModel>(*h, *g, zero_mode_shift, saddle_shift);
  saddle_found = false;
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
  // each Hessian's factor on the memory of the last one's
  PolyGeom::CholmodBlockCache factor_memory;
  const int stop = newton_iterations(maxiter);
  drop_model();
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "  polyhedron/newton: {} Hessians (each 24 pair-gradient calls per touching pair), {} "
                   "factorizations, {} of them indefinite, {} steps stretched past the trust radius, {} saddles left, final radius "
                   "{:.3g}, residual floor of double-precision coordinates {:.3g}\n",
                   hessians, factorizations, saddles, extensions, saddles_left, radius, floor_estimate);
  return stop;
}

/* ----------------------------------------------------------------------
   the factored model of the last Hessian is dropped; its factorizations
   are counted for the log
------------------------------------------------------------------------- */

void MinPolyhedronNewton::drop_model()
{
  if (model) factorizations += model->factorizations();
  model.reset();
}

/* ----------------------------------------------------------------------
   the usual trust-region rule (Nocedal and Wright, Algorithm 4.1) for a
   step of this length whose actual over predicted drop was rho
------------------------------------------------------------------------- */

void MinPolyhedronNewton::update_radius(double rho, double length)
{
  if (rho < 0.25)
    radius = 0.25 * length;
  else if (rho > 0.5 && length > 0.9 * radius)
    radius = 2.0 * radius;
}

/* ----------------------------------------------------------------------
   an accepted step that the radius cut short is stretched: the step for
   twice the radius replaces it while the energy keeps falling. One force
   evaluation per try against 24 per touching pair for a new Hessian, so
   a model that holds further than the radius rule trusts is used there
   (in long rearrangements the rule alone leaves the radius stuck).
------------------------------------------------------------------------- */

void MinPolyhedronNewton::extend_step(double reach, double &residual)
{
  std::vector<double> best_step = step;
  bool stretched = false;
  double best = ecurrent;
  const double updated = radius;    // the radius rule's verdict on the accepted step
  while (neval < update->max_eval) {
    radius = 2.0 * reach;
    double predicted = 0.0, length = 0.0;
    // the best state stays as it is until a longer step is found: undone and redone it would be
    // off by rounding from the state whose forces atom->f holds, and from its ghost copies
    if (!solve_step(predicted, length) || length < 1.05 * reach) {
      step = best_step;
      break;
    }
    const std::vector<double> longer = step;
    step = best_step;
    move_by(-1.0);
    step = longer;
    move_by(1.0);
    ecurrent = energy_force(0);
    neval++;
    if (ecurrent < best) {
      best = ecurrent;
      best_step = step;
      stretched = true;
      reach = length;
      residual = relative_residual();
      if (length < 0.9 * radius) break;    // the Newton step itself
      continue;
    }
    move_by(-1.0);
    step = best_step;
    move_by(1.0);
    ecurrent = energy_force(0);
    neval++;
    break;
  }
  if (stretched) extensions++;
  // min_modify stretch rule (auto: from 300 dofs on): the next model is trusted as far as the
  // radius rule says, since a stretch shows that this model held along one direction, not that
  // the next one holds that far (near jamming the next step there ran into contacts no model knows
  // of, the energy up 1e4-fold, and the tries down from it cost factorizations: at N = 2000 3.5
  // times as many, bench/README.md)
  radius = next_radius_from_stretch() ? MAX(updated, reach) : updated;
}

/* ----------------------------------------------------------------------
   a state that meets the criteria is a minimum only where the Hessian has
   no negative curvature beyond its own difference-quotient error; at a
   saddle the next iteration's step (on the Hessian built here) leaves it
------------------------------------------------------------------------- */

bool MinPolyhedronNewton::at_saddle()
{
  gather_gradient();
  gather_hessian();
  hessian_current = true;
  int saddle = 0;
  if (comm->me == 0)
    saddle = PolyGeom::has_negative_curvature(hessian, CURVATURE_RESOLUTION * PolyGeom::mean_positive_diagonal(hessian));
  factorizations++;
  broadcast_asleep(&saddle, 1, MPI_INT, world);
  saddle_found = saddle != 0;
  if (saddle) saddles_left++;
  return saddle != 0;
}

/* ----------------------------------------------------------------------
   steps shorter than the rounding of the coordinates change nothing
------------------------------------------------------------------------- */

double MinPolyhedronNewton::smallest_radius() const
{
  // in the trust region's norm no dof weighs less than sqrt(trust_floor)
  const double lightest = trust_floor > 0.0 ? sqrt(trust_floor) : 1.0;
  return lightest * DBL_EPSILON * MAX(MAX(domain->xprd, domain->yprd), domain->zprd);
}

/* ---------------------------------------------------------------------- */

int MinPolyhedronNewton::newton_iterations(int maxiter)
{
  alpha_final = 0.0;
  hessian_current = false;
  double last_before = ecurrent, last_after = ecurrent;    // energies around the last accepted step
  double residual = relative_residual();                    // of the current state
  int window = 0;                                      // accepted steps since the window began
  double energy_window = ecurrent, residual_window = residual;    // where it began
  for (int iter = 0; iter < maxiter; iter++) {
    if (timer->check_timeout(niter)) return TIMEOUT;
    const bigint ntimestep = ++update->ntimestep;
    niter++;
    if (fnorm_sqr() == 0.0) return ZEROFORCE;

    const double before = ecurrent, residual_before = residual;
    if (!hessian_current) {
      gather_gradient();
      gather_hessian();
    }
    hessian_current = false;
    bool accepted = false, extendable = false;
    double accepted_length = 0.0;
    double residual_after = residual_before;
    while (!accepted) {
      double predicted = 0.0, length = 0.0;
      if (!solve_step(predicted, length)) break;
      move_by(1.0);
      ecurrent = energy_force(0);
      neval++;
      residual_after = relative_residual();
      const double drop = before - ecurrent;
      const bool resolved = fabs(drop) > ENERGY_RESOLUTION * fabs(before);
      accepted = resolved ? drop > 0.0 : residual_after < residual_before;
      extendable = accepted && resolved && length > 0.9 * radius;
      accepted_length = length;
      if (resolved)
        update_radius(predicted > 0.0 ? drop / predicted : 0.0, length);
      else
        // below the energy's resolution only the residual tells: longer while it falls
        radius = accepted ? MAX(radius, 2.0 * length) : 0.25 * length;
      if (accepted) break;
      move_by(-1.0);
      if (neval >= update->max_eval || radius < smallest_radius()) break;
    }
    if (extendable) extend_step(accepted_length, residual_after);
    if (indefinite) saddles++;
    if (!accepted) {
      // back where the last accepted step left it: forces of that state for the caller
      ecurrent = energy_force(0);
      neval++;
      // no step lowers energy or residual: at the precision floor that is the minimum, and a last
      // energy change below the energy's resolution is rounding, not a trend
      floor_estimate = precision_floor();
      if (niter > 1 && converged(last_before, last_after, residual_before, floor_estimate, ENERGY_RESOLUTION))
        return converged_code();
      return neval >= update->max_eval ? MAXEVAL : ZEROALPHA;
    }
    eprevious = last_before = before;
    last_after = ecurrent;
    residual = residual_after;
    floor_estimate = precision_floor();
    if (converged(before, ecurrent, residual_after, floor_estimate) && !at_saddle()) return converged_code();
    // stall_steps accepted steps that neither halve the residual nor lower the energy by stall_drop
    // of itself crawl on a floor the precision estimate misses (a 25-cube state near E = 5e-11:
    // steps below the energy's resolution; an N = 400 tetrahedron state at E = 1.3e-9: 4e-8 of E
    // per step, the residual alternating between two values, 0.08 s a step for over 40 minutes;
    // with a drop of 1e-5 another one of 400 tetrahedra at E = 1e-10 slid past that bound for 14
    // minutes until stopped; with 1e-3 the five examples reproduce their results): stop, not in
    // equilibrium
    if (stall_steps && ++window == stall_steps) {
      if (residual_after > 0.5 * residual_window && energy_window - ecurrent < stall_drop * fabs(energy_window))
        return TRSMALL;
      window = 0;
      energy_window = ecurrent;
      residual_window = residual_after;
    }
    const int stop = finish_step(ntimestep);
    if (stop != KEEP_GOING) return stop;
  }
  return MAXITER;
}
