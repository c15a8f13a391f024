/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Overlap-volume contact energy of rigid convex polyhedra
   (Smith, Alam & Fisher, Phys. Rev. E 2010, Eqs. 11-14):
     E = Y V^m (V_i + V_j)^(1-m) / m,  F_i = -dE/dV grad_xi V,
     torque_i = -dE/dV dV/dtheta_i, from the LAMMPS-free geometry kernel.
------------------------------------------------------------------------- */

#include "pair_polyhedron_overlap.h"

#include "atom.h"
#include "atom_vec_polyhedron.h"
#include "collective_error.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "gather_on_rank0.h"
#include "memory.h"
#include "min_polyhedron.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "polyhedron_rotation.h"
#include "update.h"

#include <algorithm>

#include <cmath>
#include <cstring>
#include <exception>

using namespace LAMMPS_NS;
using PolyGeom::Vec3;

// far more than any packing of convex bodies can have within two circumradii plus the skin
static constexpr double MAX_EXPECTED_NEIGHBORS = 5000.0;

/* ---------------------------------------------------------------------- */

PairPolyhedronOverlap::PairPolyhedronOverlap(LAMMPS *lmp) :
    Pair(lmp), exponent(2.0), rotate(1), rotmax(0.1), reproducible_sums(0), modulus(nullptr), avec(nullptr), force_sum(0.0),
    touching(0.0), largest_reduced(0.0), nmax_min(0),
    min_rot(nullptr), min_torque(nullptr)
{
  single_enable = 0;
  restartinfo = 1;
  writedata = 1;
}

/* ---------------------------------------------------------------------- */

PairPolyhedronOverlap::~PairPolyhedronOverlap()
{
  memory->destroy(min_rot);
  memory->destroy(min_torque);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(modulus);
  }
}

/* ---------------------------------------------------------------------- */

PairPolyhedronOverlap *PairPolyhedronOverlap::require(LAMMPS *lmp, const std::string &who)
{
  auto pair = dynamic_cast<PairPolyhedronOverlap *>(lmp->force->pair_match("polyhedron/overlap", 1));
  if (!pair) lmp->error->all(FLERR, "{} requires pair_style polyhedron/overlap", who);
  return pair;
}

/* ---------------------------------------------------------------------- */

PolyGeom::Pose PairPolyhedronOverlap::pose(int i) const
{
  const double *q = atom->quat[i];
  return PolyGeom::Pose{Vec3(atom->x[i][0], atom->x[i][1], atom->x[i][2]),
                        PolyGeom::Quat(q[0], q[1], q[2], q[3])};
}

/* ----------------------------------------------------------------------
   overlap of atoms i and j from the kernel; a pair its internal
   consistency checks reject is skipped and remembered (as in the Hessian
   loop), and the loop that asked raises it on every rank
   (raise_kernel_failure), so that the message reaches log.lammps
   whichever rank owns the pair
------------------------------------------------------------------------- */

bool PairPolyhedronOverlap::overlap(int i, const PolyGeom::Pose &pose_i, int j, PolyGeom::Overlap &ov,
                                    unsigned want)
{
  try {
    return calculator.compute(avec->shape(atom->type[i]), pose_i, avec->shape(atom->type[j]), pose(j), ov, want);
  } catch (std::exception &e) {
    if (kernel_failure.empty())
      kernel_failure = fmt::format("Pair polyhedron/overlap: atoms {} and {}: {}", atom->tag[i], atom->tag[j], e.what());
  }
  return false;
}

/* ----------------------------------------------------------------------
   collective: one integer reduction per loop over the pairs (0.6 us on
   2 ranks of one node against 0.25 ms for a 25-particle evaluation). A
   rank with less work waits here, so LAMMPS's breakdown shows load
   imbalance as Pair time on every rank. A non-blocking reduction checked
   at the next evaluation was measured 13% slower per evaluation on 2
   ranks (12800 tetrahedra: 32.7 against 29.0 ms, best of 3 each).
------------------------------------------------------------------------- */

void PairPolyhedronOverlap::raise_kernel_failure()
{
  const std::string failure = kernel_failure;
  kernel_failure.clear();
  raise_first_error(error, world, failure, FLERR);
}

/* ----------------------------------------------------------------------
   bounding-sphere diameter D_i: the paper's length that scales rotations
------------------------------------------------------------------------- */

double PairPolyhedronOverlap::diameter(int i) const
{
  return 2.0 * avec->shape(atom->type[i]).circumradius;
}

/* ---------------------------------------------------------------------- */

double PairPolyhedronOverlap::gradient_sqr(int i) const
{
  const double *f = atom->f[i], *t = atom->torque[i];
  const double d = diameter(i);
  return f[0] * f[0] + f[1] * f[1] + f[2] * f[2] + (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]) / (d * d);
}

/* ---------------------------------------------------------------------- */

double PairPolyhedronOverlap::relative_residual(double gradient_sqr_sum, double natoms, double force_sum,
                                                double touching)
{
  if (touching <= 0.0 || force_sum <= 0.0) return gradient_sqr_sum > 0.0 ? INFINITY : 0.0;
  return std::sqrt(gradient_sqr_sum / natoms) / (force_sum / touching);
}

/* ---------------------------------------------------------------------- */

void PairPolyhedronOverlap::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  force_sum = touching = largest_reduced = 0.0;

  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const unsigned want = PolyGeom::WANT_GRADIENT | (rotate ? PolyGeom::WANT_TORQUE : 0u);
  PolyGeom::Overlap ov;
  const tagint *tag = atom->tag;
  const bool exact = reproducible_sums != 0;
  if (exact) {
    shares.clear();
    force_sum_exact = PolyGeom::ExactSum();
    for (auto &sum : tally_exact) sum = PolyGeom::ExactSum();
  }

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int itype = type[i];
    const PolyGeom::ConvexShape &shape_i = avec->shape(itype);
    const PolyGeom::Pose pose_i = pose(i);
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const int jtype = type[j];
      const Vec3 del = pose_i.x - Vec3(atom->x[j][0], atom->x[j][1], atom->x[j][2]);
      if (del.squaredNorm() >= cutsq[itype][jtype]) continue;
      const PolyGeom::ConvexShape &shape_j = avec->shape(jtype);
      if (!overlap(i, pose_i, j, ov, want)) continue;

      const double vsum = shape_i.volume + shape_j.volume;
      const double reduced = ov.volume / vsum;
      const double de_dv = modulus[itype][jtype] * std::pow(reduced, exponent - 1.0);
      const Vec3 fi = -de_dv * ov.grad_xA;
      const Vec3 ti = rotate ? Vec3(-de_dv * ov.grad_rotA) : Vec3::Zero();
      const Vec3 tj = rotate ? Vec3(-de_dv * ov.grad_rotB) : Vec3::Zero();
      const bool tally_j = newton_pair || j < nlocal;
      // without newton_pair a pair with a ghost partner is computed on both ranks
      const double share = tally_j ? 1.0 : 0.5;
      touching += share;
      largest_reduced = MAX(largest_reduced, reduced);
      if (exact) {
        force_sum_exact.add(share * fi.norm());
        shares.push_back({i, tag[j], {del.x(), del.y(), del.z()}, {fi.x(), fi.y(), fi.z()}, {ti.x(), ti.y(), ti.z()}});
        if (tally_j)
          shares.push_back({j, tag[i], {-del.x(), -del.y(), -del.z()}, {-fi.x(), -fi.y(), -fi.z()}, {tj.x(), tj.y(), tj.z()}});
      } else {
        force_sum += share * fi.norm();
        add_to_atom(i, fi, ti);
        if (tally_j) add_to_atom(j, -fi, tj);
      }
      const double evdwl = eflag ? modulus[itype][jtype] * vsum * std::pow(reduced, exponent) / exponent : 0.0;
      if (evflag)
        ev_tally_xyz(i, j, nlocal, newton_pair, evdwl, 0.0, fi.x(), fi.y(), fi.z(), del.x(), del.y(), del.z());
      if (exact && eflag_global) tally_exact[0].add(share * evdwl);
      if (exact && vflag_global) {
        const double v[6] = {del.x() * fi.x(), del.y() * fi.y(), del.z() * fi.z(),
                             del.x() * fi.y(), del.x() * fi.z(), del.y() * fi.z()};
        for (int k = 0; k < 6; k++) tally_exact[1 + k].add(share * v[k]);
      }
    }
  }
  raise_kernel_failure();
  if (exact) add_shares_in_order();
  if (exact && (eflag_global || vflag_global)) {
    // the totals whole on rank 0: LAMMPS's sum over ranks then adds only zeros to them
    RankSums totals(7, true);
    for (int k = 0; k < 7; k++) totals.add(k, tally_exact[k]);
    double total[7];
    totals.reduce(world, total);
    if (eflag_global) eng_vdwl = comm->me == 0 ? total[0] : 0.0;
    if (vflag_global)
      for (int k = 0; k < 6; k++) virial[k] = comm->me == 0 ? total[1 + k] : 0.0;
  }
  if (vflag_fdotr) virial_fdotr_compute();
}

/* ---------------------------------------------------------------------- */

void PairPolyhedronOverlap::add_to_atom(int i, const Vec3 &force, const Vec3 &turn)
{
  for (int k = 0; k < 3; k++) atom->f[i][k] += force[k];
  if (rotate)
    for (int k = 0; k < 3; k++) atom->torque[i][k] += turn[k];
}

/* ----------------------------------------------------------------------
   reproducible sums: each atom's pair forces and torques added in the order
   of the partners' IDs (then of the separations, for periodic images of one
   partner), which is the same on any number of ranks; with newton_pair off
   every share is computed by the rank that owns its atom, from the same
   coordinates, and the kernel's A/B symmetry gives both atoms of a pair the
   same bits whichever rank computes it
------------------------------------------------------------------------- */

void PairPolyhedronOverlap::add_shares_in_order()
{
  std::sort(shares.begin(), shares.end(), [](const PairShare &a, const PairShare &b) {
    if (a.atom != b.atom) return a.atom < b.atom;
    if (a.partner != b.partner) return a.partner < b.partner;
    return std::lexicographical_compare(a.del, a.del + 3, b.del, b.del + 3);
  });
  for (const PairShare &s : shares) add_to_atom(s.atom, Vec3(s.f[0], s.f[1], s.f[2]), Vec3(s.t[0], s.t[1], s.t[2]));
}

/* ----------------------------------------------------------------------
   this rank's terms of sum |F_ij| over touching pairs (at k) and of their
   number (at k + 1), from the last compute
------------------------------------------------------------------------- */

void PairPolyhedronOverlap::add_contact_sums(RankSums &sums, int k) const
{
  if (reproducible_sums)
    sums.add(k, force_sum_exact);
  else
    sums.add(k, force_sum);
  sums.add(k + 1, touching);
}

/* ---------------------------------------------------------------------- */

void PairPolyhedronOverlap::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(modulus, n + 1, n + 1, "pair:modulus");
}

/* ----------------------------------------------------------------------
   pair_style polyhedron/overlap [m] [rotate yes|no] [rotmax angle] [reproducible yes|no]
------------------------------------------------------------------------- */

void PairPolyhedronOverlap::settings(int narg, char **arg)
{
  int iarg = 0;
  if (narg > 0 && strcmp(arg[0], "rotate") != 0 && strcmp(arg[0], "rotmax") != 0 && strcmp(arg[0], "reproducible") != 0) {
    exponent = utils::numeric(FLERR, arg[0], false, lmp);
    if (!(exponent > 0.0)) error->all(FLERR, "Pair style polyhedron/overlap: exponent m must be > 0, not {}", arg[0]);
    iarg = 1;
  }
  while (iarg < narg) {
    if (iarg + 2 > narg) error->all(FLERR, "Pair style polyhedron/overlap: keyword {} needs a value", arg[iarg]);
    if (strcmp(arg[iarg], "rotate") == 0) {
      if (strcmp(arg[iarg + 1], "yes") != 0 && strcmp(arg[iarg + 1], "no") != 0)
        error->all(FLERR, "Pair style polyhedron/overlap: rotate takes yes or no, not {}", arg[iarg + 1]);
      rotate = strcmp(arg[iarg + 1], "yes") == 0;
    } else if (strcmp(arg[iarg], "reproducible") == 0) {
      reproducible_sums = utils::logical(FLERR, arg[iarg + 1], false, lmp);
    } else if (strcmp(arg[iarg], "rotmax") == 0) {
      rotmax = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(rotmax > 0.0)) error->all(FLERR, "Pair style polyhedron/overlap: rotmax must be > 0");
    } else {
      error->all(FLERR, "Pair style polyhedron/overlap: unknown keyword {}", arg[iarg]);
    }
    iarg += 2;
  }
}

/* ----------------------------------------------------------------------
   pair_coeff I J Y
------------------------------------------------------------------------- */

void PairPolyhedronOverlap::coeff(int narg, char **arg)
{
  if (narg != 3) error->all(FLERR, "Pair coeff for polyhedron/overlap: expected I J Y");
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  const double y = utils::numeric(FLERR, arg[2], false, lmp);
  if (!(y > 0.0)) error->all(FLERR, "Pair coeff for polyhedron/overlap: modulus Y must be > 0, not {}", arg[2]);
  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      modulus[i][j] = y;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients");
}

/* ---------------------------------------------------------------------- */

void PairPolyhedronOverlap::init_style()
{
  avec = AtomVecPolyhedron::require(lmp, "Pair style polyhedron/overlap");
  neighbor->add_request(this);
  // with newton_pair on, a ghost's share of a pair reaches its owner by a sum whose order follows
  // the decomposition; off, the owner computes it itself
  if (reproducible_sums && force->newton_pair)
    error->all(FLERR, "Pair style polyhedron/overlap reproducible yes needs 'newton off' (newton_pair off)");

  // orientations become extra per-atom dofs; the request list is rebuilt for every minimize
  const double dmax = 2.0 * largest_circumradius();
  // (the POLYHEDRON min styles turn orientations themselves)
  if (rotate && update->whichflag == 2 && !dynamic_cast<MinPolyhedron *>(update->minimize))
    update->minimize->request(this, 3, rotmax * dmax);
  check_run_settings(dmax);
}

/* ---------------------------------------------------------------------- */

double PairPolyhedronOverlap::largest_circumradius() const
{
  double rmax = 0.0;
  for (int t = 1; t <= atom->ntypes; t++) rmax = MAX(rmax, avec->shape(t).circumradius);
  return rmax;
}

/* ----------------------------------------------------------------------
   settings that give a silently wrong or ruinous run: checked at init
------------------------------------------------------------------------- */

void PairPolyhedronOverlap::check_run_settings(double cutmax)
{
  // the neighbor shell grows with the skin: one far larger than the particles fills memory
  const double shell = cutmax + neighbor->skin;
  const double neighbors = atom->natoms / (domain->xprd * domain->yprd * domain->zprd) * 4.0 / 3.0 * M_PI *
                           shell * shell * shell;
  if (neighbors > MAX_EXPECTED_NEIGHBORS)
    error->all(FLERR,
               "Pair style polyhedron/overlap: with neighbor skin {} each particle would have about {:.3g} "
               "neighbors (cutoff {:.6g}, twice the largest circumradius); choose a skin near the particle "
               "size, e.g. 'neighbor {:.3g} bin'",
               neighbor->skin, neighbors, cutmax, 0.1 * cutmax);

  // no integrator of LAMMPS turns these orientations except fix move (which prescribes them)
  if (update->whichflag != 1 || !rotate || comm->me != 0) return;
  bool integrates = false, moves = false;
  for (const auto &fix : modify->get_fix_list()) {
    integrates = integrates || fix->time_integrate;
    moves = moves || utils::strmatch(fix->style, "^move");
  }
  if (integrates && !moves)
    error->warning(FLERR,
                   "Pair style polyhedron/overlap computes torques, but no fix of this run integrates "
                   "orientations: the run moves centroids only (orientations relax under minimize)");
}

/* ----------------------------------------------------------------------
   cutoff = sum of circumradii: independent of orientation, as neighbor
   rebuilds only watch centre displacements
------------------------------------------------------------------------- */

double PairPolyhedronOverlap::init_one(int i, int j)
{
  if (setflag[i][j] == 0) {
    if (setflag[i][i] == 0 || setflag[j][j] == 0)
      error->all(FLERR, "Pair coeff for polyhedron/overlap: types {} {} have no modulus to mix", i, j);
    // pair_modify mix: geometric (default) or arithmetic mean of the two moduli
    if (mix_flag == ARITHMETIC) modulus[i][j] = 0.5 * (modulus[i][i] + modulus[j][j]);
    else if (mix_flag == GEOMETRIC) modulus[i][j] = std::sqrt(modulus[i][i] * modulus[j][j]);
    else error->all(FLERR, "Pair style polyhedron/overlap: pair_modify mix sixthpower has no meaning for a modulus; use geometric or arithmetic");
  }
  modulus[j][i] = modulus[i][j];
  return avec->shape(i).circumradius + avec->shape(j).circumradius;
}

/* ---------------------------------------------------------------------- */

void PairPolyhedronOverlap::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) fwrite(&modulus[i][j], sizeof(double), 1, fp);
    }
}

/* ---------------------------------------------------------------------- */

void PairPolyhedronOverlap::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (comm->me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j]) {
        if (comm->me == 0) utils::sfread(FLERR, &modulus[i][j], sizeof(double), 1, fp, nullptr, error);
        MPI_Bcast(&modulus[i][j], 1, MPI_DOUBLE, 0, world);
      }
    }
}

/* ---------------------------------------------------------------------- */

void PairPolyhedronOverlap::write_restart_settings(FILE *fp)
{
  fwrite(&exponent, sizeof(double), 1, fp);
  // bit 1: reproducible, so restart files written before it existed read as before
  const int flags = rotate | (reproducible_sums << 1);
  fwrite(&flags, sizeof(int), 1, fp);
  fwrite(&rotmax, sizeof(double), 1, fp);
}

/* ---------------------------------------------------------------------- */

void PairPolyhedronOverlap::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) {
    utils::sfread(FLERR, &exponent, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &rotate, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &rotmax, sizeof(double), 1, fp, nullptr, error);
  }
  MPI_Bcast(&exponent, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&rotate, 1, MPI_INT, 0, world);
  MPI_Bcast(&rotmax, 1, MPI_DOUBLE, 0, world);
  reproducible_sums = (rotate >> 1) & 1;
  rotate &= 1;
}

/* ---------------------------------------------------------------------- */

void PairPolyhedronOverlap::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++) fmt::print(fp, "{} {}\n", i, modulus[i][i]);
}

/* ---------------------------------------------------------------------- */

void PairPolyhedronOverlap::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) fmt::print(fp, "{} {} {}\n", i, j, modulus[i][j]);
}

/* ----------------------------------------------------------------------
   minimizer dofs: u = D_i log(q_i) (rotation vector times bounding-sphere
   diameter, the paper's S^(-1/2) scaling), generalized force J_l^T tau / D_i
------------------------------------------------------------------------- */

void PairPolyhedronOverlap::grow_min_arrays()
{
  if (atom->nmax <= nmax_min) return;
  nmax_min = atom->nmax;
  memory->grow(min_rot, 3 * nmax_min, "pair:min_rot");
  memory->grow(min_torque, 3 * nmax_min, "pair:min_torque");
}

/* ---------------------------------------------------------------------- */

void PairPolyhedronOverlap::min_xf_pointers(int /*ignore*/, double **xextra, double **fextra)
{
  grow_min_arrays();
  *xextra = min_rot;
  *fextra = min_torque;
}

/* ----------------------------------------------------------------------
   called after every force evaluation, also right after atoms migrated and
   before min_xf_pointers is called again, so the arrays may need to grow
------------------------------------------------------------------------- */

void PairPolyhedronOverlap::min_xf_get(int /*ignore*/)
{
  grow_min_arrays();
  double **torque = atom->torque;
  for (int i = 0; i < atom->nlocal; i++) {
    const double *q = atom->quat[i];
    const double d = diameter(i);
    const Vec3 phi = PolyGeom::rotation_log(PolyGeom::Quat(q[0], q[1], q[2], q[3]));
    const Vec3 gen = PolyGeom::rotation_left_jacobian(phi).transpose() * Vec3(torque[i][0], torque[i][1], torque[i][2]);
    for (int k = 0; k < 3; k++) {
      min_rot[3 * i + k] = d * phi[k];
      min_torque[3 * i + k] = gen[k] / d;
    }
  }
}

/* ---------------------------------------------------------------------- */

void PairPolyhedronOverlap::min_x_set(int /*ignore*/)
{
  for (int i = 0; i < atom->nlocal; i++) {
    const double d = diameter(i);
    const PolyGeom::Quat q =
        PolyGeom::rotation_exp(Vec3(min_rot[3 * i], min_rot[3 * i + 1], min_rot[3 * i + 2]) / d);
    double *qi = atom->quat[i];
    qi[0] = q.w();
    qi[1] = q.x();
    qi[2] = q.y();
    qi[3] = q.z();
  }
}

/* ---------------------------------------------------------------------- */

double PairPolyhedronOverlap::memory_usage()
{
  return Pair::memory_usage() + 6.0 * nmax_min * sizeof(double);
}

/* ----------------------------------------------------------------------
   12 x 12 blocks of every overlapping pair, by central differences of the
   exact pair gradient, in (x, D theta) of both; a pair with a ghost partner
   is on both ranks without newton_pair and counts half on each, as its
   energy does. Without rotations only the centroid blocks are computed.
------------------------------------------------------------------------- */

int PairPolyhedronOverlap::hessian_triplets(std::vector<double> &triplets, bool stiffness_only)
{
  triplets.clear();
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  PolyGeom::Matrix12 block;
  int pairs = 0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const PolyGeom::Pose pose_i = pose(i);
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const Vec3 del = pose_i.x - Vec3(atom->x[j][0], atom->x[j][1], atom->x[j][2]);
      if (del.squaredNorm() >= cutsq[type[i]][type[j]]) continue;
      // reproducible: a pair once, by the owner of its lower ID, with that atom first, so that
      // the same rank-independent coordinates give the block (a pair of images of one atom stays
      // halved, both halves on the same rank)
      if (reproducible_sums && j >= nlocal && tag[i] > tag[j]) continue;
      const bool swap = reproducible_sums && tag[i] > tag[j];
      const int a = swap ? j : i, b = swap ? i : j;
      const PolyGeom::Pose pose_a = swap ? pose(j) : pose_i, pose_b = swap ? pose_i : pose(j);
      const PolyGeom::PairEnergyLaw law{modulus[type[a]][type[b]], exponent};
      bool touching = false;
      try {
        touching = stiffness_only ? pair_hessian.stiffness(avec->shape(type[a]), pose_a, avec->shape(type[b]),
                                                           pose_b, law, block, rotate != 0)
                                  : pair_hessian.hessian(avec->shape(type[a]), pose_a, avec->shape(type[b]),
                                                         pose_b, law, block, rotate != 0);
      } catch (std::exception &e) {
        if (kernel_failure.empty())
          kernel_failure =
              fmt::format("Pair polyhedron/overlap: Hessian of atoms {} and {}: {}", tag[i], tag[j], e.what());
      }
      if (!touching) continue;
      pairs++;
      const bool both_ranks = !force->newton_pair && j >= nlocal && (!reproducible_sums || tag[i] == tag[j]);
      const double weight = both_ranks ? 0.5 : 1.0;
      const int atoms[2] = {a, b};
      for (int r = 0; r < 12; r++) {
        const int ra = atoms[r / 6], rk = r % 6;
        const double rscale = rk < 3 ? 1.0 : 1.0 / diameter(ra);
        for (int c = 0; c < 12; c++) {
          const int ca = atoms[c / 6], ck = c % 6;
          const double value = block(r, c);
          if (value == 0.0) continue;
          triplets.push_back(6.0 * (double) (tag[ra] - 1) + rk);
          triplets.push_back(6.0 * (double) (tag[ca] - 1) + ck);
          triplets.push_back(weight * value * rscale * (ck < 3 ? 1.0 : 1.0 / diameter(ca)));
        }
      }
    }
  }
  raise_kernel_failure();
  return pairs;
}

/* ----------------------------------------------------------------------
   touching pairs with their contact geometry; a pair with a ghost partner
   is listed on both ranks when newton_pair is off, so keep it once by tag
------------------------------------------------------------------------- */

void PairPolyhedronOverlap::collect_contacts(std::vector<PolyhedronContact> &contacts)
{
  contacts.clear();
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  PolyGeom::Overlap ov;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const PolyGeom::Pose pose_i = pose(i);
    const PolyGeom::ConvexShape &shape_i = avec->shape(type[i]);
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (!force->newton_pair && j >= nlocal && tag[i] > tag[j]) continue;
      const PolyGeom::ConvexShape &shape_j = avec->shape(type[j]);
      if (!overlap(i, pose_i, j, ov, PolyGeom::WANT_CONTACT)) continue;
      contacts.push_back({i, j, tag[i], tag[j], ov.volume, ov.depth, ov.area,
                          {ov.normal.x(), ov.normal.y(), ov.normal.z()}, (int) ov.topology,
                          ov.volume / MIN(shape_i.volume, shape_j.volume)});
    }
  }
  raise_kernel_failure();
}

/* ---------------------------------------------------------------------- */

std::vector<tagint> PairPolyhedronOverlap::contact_tags_on_rank0(const std::vector<PolyhedronContact> &contacts,
                                                                 MPI_Comm world)
{
  std::vector<tagint> mine;
  for (const auto &c : contacts) {
    mine.push_back(c.tag_i);
    mine.push_back(c.tag_j);
  }
  return gather_on_rank0(mine, MPI_LMP_TAGINT, world);
}

/* ----------------------------------------------------------------------
   per-type-pair modulus Y, for fix adapt and the library interface
------------------------------------------------------------------------- */

void *PairPolyhedronOverlap::extract(const char *name, int &dim)
{
  dim = 2;
  if (strcmp(name, "modulus") == 0) return (void *) modulus;
  return nullptr;
}
