/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#include "jam.h"

#include "atom.h"
#include "comm.h"
#include "compute.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "fix_jam.h"
#include "force.h"
#include "gather_on_rank0.h"
#include "input.h"
#include "min_polyhedron.h"
#include "modify.h"
#include "pair_polyhedron_overlap.h"
#include "update.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <unordered_map>

using namespace LAMMPS_NS;
using PolyGeom::JamStage;

static constexpr std::size_t SAVED_DOUBLES = 9;    // per particle in save_particles()

/* ----------------------------------------------------------------------
   jam fix-ID [steps N]: run the protocol of fix-ID to its end, or for at
   most N strain steps (the rest can follow after a restart);
   jam fix-ID fit: the fits of the states recorded so far, nothing relaxed
   (the interim results of a long run, e.g. from its restart file)
------------------------------------------------------------------------- */

void Jam::command(int narg, char **arg)
{
  if (narg < 1 || narg > 3)
    error->all(FLERR, "Illegal jam command: expected fix-ID [steps N] or fix-ID fit");
  Fix *named = modify->get_fix_by_id(arg[0]);
  if (!named) error->all(FLERR, "jam: no fix with ID {}", arg[0]);
  fix = dynamic_cast<FixJam *>(named);
  if (!fix) error->all(FLERR, "jam: fix {} is not a fix jam", arg[0]);
  if (narg == 2) {
    if (strcmp(arg[1], "fit") != 0)
      error->all(FLERR, "Illegal jam command: unknown keyword {} (expected steps N or fit)", arg[1]);
    fix->write_results();
    return;
  }
  int limit = -1;
  if (narg == 3) {
    if (strcmp(arg[1], "steps") != 0) error->all(FLERR, "Illegal jam command: unknown keyword {}", arg[1]);
    limit = utils::inumeric(FLERR, arg[2], false, lmp);
    if (limit < 1) error->all(FLERR, "jam: steps must be a positive integer");
  }
  auto pair = PairPolyhedronOverlap::require(lmp, "jam");
  if (!domain->xperiodic || !domain->yperiodic || !domain->zperiodic || domain->triclinic)
    error->all(FLERR, "jam requires an orthogonal box periodic in x, y and z");
  if (atom->natoms == 0) error->all(FLERR, "jam: there are no particles");
  fix->protocol.set_exponent(pair->energy_exponent());
  relative_ftol = dynamic_cast<MinPolyhedron *>(update->minimize) != nullptr;
  if (fix->ftol > 0.0 && !relative_ftol)
    error->all(FLERR, "jam: fix {} ftol is a residual relative to the mean contact force, which only "
               "the POLYHEDRON min styles (polyhedron/newton, fire, cg) test (min_style is {})", fix->id,
               update->minimize_style);
  if (fix->modulus && !relative_ftol)
    error->all(FLERR, "jam: fix {} modulus yes relaxes the sheared states to the relative residual, which only "
               "the POLYHEDRON min styles (polyhedron/newton, fire, cg) test (min_style is {})", fix->id,
               update->minimize_style);

  prefix = std::string("jam_") + fix->id + "_";
  add_helpers();
  for (int done = 0; fix->protocol.stage() != JamStage::DONE && done != limit; done++) {
    // a restart written inside a relaxation already has this step's strain in its box
    const bool resumed_inside = fix->strained;
    if (!fix->strained) apply_strain(fix->protocol.pending_strain());
    fix->strained = true;
    relax(fix->protocol.halt_energy(), fix->etol(fix->protocol.stage()));
    const auto *polyhedron_min = dynamic_cast<MinPolyhedron *>(update->minimize);
    const bool search_kept = polyhedron_min && polyhedron_min->search_resumed();
    JamRecord record = measure();
    const JamStage before = fix->protocol.stage();
    const int backoffs = fix->protocol.backoffs();
    // convex bodies fill space at phi = 1 (aligned cubes jam there); past phi = 2 at least half of
    // the particles' volume overlaps, and a consolidation that got there will not reach its target
    if (before == JamStage::CONSOLIDATE && record.phi > 2.0)
      error->all(FLERR,
                 "jam: consolidation compressed the box to phi = {:.6g} > 2 without reaching the target "
                 "energy (mean energy {:.6g}, target {:.6g}); lower fix jam's target (or the pair style's m)",
                 record.phi, record.energy, fix->protocol.parameters().target);
    const int unrelaxed = fix->unrelaxed_run(record);
    fix->protocol.observe(record.energy, record.z[0] > 0.0, unrelaxed);
    record.undone = fix->protocol.backoffs() > backoffs;
    fix->strained = false;
    const bool expansion_branch = before == JamStage::EXPAND || fix->protocol.stage() == JamStage::EXPAND;
    record.stage = (int) (expansion_branch ? JamStage::EXPAND : JamStage::CONSOLIDATE);
    record.step = fix->protocol.steps();
    if (fix->modulus && expansion_branch && !record.undone && fix->in_equilibrium(record))
      record.shear_modulus = shear_modulus();
    fix->history.push_back(record);
    fix->write_history();
    if (fix->restart_every > 0 && record.step % fix->restart_every == 0) write_restart_file();
    if (comm->me == 0)
      utils::logmesg(lmp,
                     "jam step {} {}: phi {:.8f} E {:.6e} Z {:.4f} depth {:.6e} iterations {} evaluations {} "
                     "residual {:.3e} stop {}{} next strain {:.6e}\n",
                     record.step, expansion_branch ? "expand" : "consolidate", record.phi, record.energy,
                     record.z[0], record.depth, (long) record.iterations, (long) record.evaluations,
                     record.residual, record.stop_name(), record.undone ? " (E fell too far: step undone)" : "",
                     fix->protocol.pending_strain());
    if (resumed_inside && comm->me == 0) note_resumed_relaxation(record, search_kept);
    if (fix->protocol.stage() == JamStage::DONE && fix->protocol.ends_expansion(unrelaxed) && comm->me == 0)
      utils::logmesg(lmp, "jam: the expansion ends: {} states in a row out of equilibrium above the floor "
                     "(fix jam unrelaxed {}); the fits use the states before them\n", unrelaxed,
                     fix->protocol.parameters().unrelaxed);
  }
  remove_helpers();
  if (fix->protocol.stage() == JamStage::DONE) {
    if (!fix->protocol.consolidated() && comm->me == 0)
      error->warning(FLERR, "jam: consolidation did not reach the target energy within maxsteps");
    fix->write_results();
  }
}

/* ----------------------------------------------------------------------
   written under a temporary name and renamed, so that a run killed while
   writing leaves the previous restart file whole
------------------------------------------------------------------------- */

void Jam::write_restart_file()
{
  const std::string name = fix->restart_name(), partial = name + ".partial";
  input->one("write_restart " + partial);
  int renamed = 1;
  if (comm->me == 0) renamed = std::rename(partial.c_str(), name.c_str()) == 0;
  MPI_Bcast(&renamed, 1, MPI_INT, 0, world);
  if (!renamed) error->all(FLERR, "jam: cannot rename {} to {}: {}", partial, name, utils::getsyserror());
}

/* ----------------------------------------------------------------------
   computes for energy, pressure, contacts and phi; the mean energy variable
   lets fix halt end consolidation relaxations early
------------------------------------------------------------------------- */

void Jam::add_helpers()
{
  input->one(fmt::format("compute {}pe all pe", prefix));
  input->one(fmt::format("compute {}press all pressure NULL virial", prefix));
  input->one(fmt::format("compute {}contacts all polyhedron/contacts", prefix));
  input->one(fmt::format("compute {}phi all polyhedron/phi", prefix));
  input->one(fmt::format("compute {}residual all polyhedron/fnorm relative", prefix));
  input->one(fmt::format("variable {}emean equal c_{}pe/atoms", prefix, prefix));
  // the quadratic and backtrack line searches stall on soft overlap energies
  input->one("min_modify line forcezero");
}

/* ---------------------------------------------------------------------- */

void Jam::remove_helpers()
{
  for (const char *name : {"pe", "press", "contacts", "phi", "residual"})
    input->one(fmt::format("uncompute {}{}", prefix, name));
  input->one(fmt::format("variable {}emean delete", prefix));
}

/* ----------------------------------------------------------------------
   affine isotropic strain dV/V about the box centre; orientations are kept
------------------------------------------------------------------------- */

void Jam::apply_strain(double volumetric)
{
  if (volumetric == 0.0) return;
  const double s = std::cbrt(1.0 + volumetric);
  input->one(fmt::format("change_box all x scale {0:.17g} y scale {0:.17g} z scale {0:.17g} remap", s));
}

/* ----------------------------------------------------------------------
   a relaxation resumed from a restart file written inside it. Only
   polyhedron/cg keeps its search in restart files; every other minimizer
   starts afresh there (no CG direction, no trust radius), and a stop on the
   energy change alone, which depends on that history, may come sooner than
   without the restart (bench/README.md: a paper-engine relaxation resumed in
   a crawl stopped after 2 iterations, before the search was kept)
------------------------------------------------------------------------- */

void Jam::note_resumed_relaxation(const JamRecord &record, bool went_on)
{
  const bool energy_alone = !relative_ftol || fix->relative_ftol() >= 1.0;
  utils::logmesg(lmp, "jam step {}: resumed inside its relaxation from a restart file; its iterations are counted "
                 "from the restart ({}), where the minimizer {}{}\n", record.step, (long) record.iterations,
                 went_on ? "went on with the search the file kept" : "began its search anew",
                 !went_on && energy_alone ? ", so with the energy criterion alone it may have stopped sooner than "
                                            "the uninterrupted relaxation would have" : "");
}

/* ----------------------------------------------------------------------
   the minimizer to equilibrium (relative energy change below etol, and
   with the POLYHEDRON min styles the relative residual below fix jam's
   ftol) or until the mean energy falls below halt_energy
------------------------------------------------------------------------- */

void Jam::relax(double halt_energy, double etol)
{
  input->one(fmt::format("fix {}halt all halt 1 v_{}emean < {:.17g} error continue message no", prefix, prefix,
                         halt_energy));
  input->one(fmt::format("minimize {:.17g} {:.17g} {} {}", etol, relative_ftol ? fix->relative_ftol() : 0.0,
                         fix->maxiter, fix->maxeval));
  input->one(fmt::format("unfix {}halt", prefix));
}

/* ----------------------------------------------------------------------
   one force evaluation with the given helper computes tallied. The
   minimization just before initialised the same styles and printed their
   warnings; the only new one run 0 would print, "no fixes with time
   integration", means nothing for a zero-step evaluation, so warnings are
   held back for it.
------------------------------------------------------------------------- */

void Jam::evaluate(std::initializer_list<const char *> tallied)
{
  for (const char *name : tallied) helper(name)->addstep(update->ntimestep);
  const int maxwarn = error->get_maxwarn(), numwarn = error->get_numwarn();
  error->set_maxwarn(-1);
  input->one("run 0 post no");
  error->set_maxwarn(maxwarn);
  error->set_numwarn(numwarn);
}

/* ----------------------------------------------------------------------
   G of the relaxed state: simple shears xy, xz, yz by +-SHEAR_STRAIN
   (centroids mapped affinely, orientations kept), each relaxed at its
   fixed box; G_ab = -(p_ab(+) - p_ab(-)) / (2 strain), G their mean. The
   virial is the strain derivative of the energy and the relaxed state
   has no force, so this is the relaxed energy's second derivative over V
   (doc/stability/in.shear does the same from a restart file). The state
   is put back exactly (box, coordinates, image flags, orientations), so
   the protocol goes on as it would without the probes.
------------------------------------------------------------------------- */

double Jam::shear_modulus()
{
  static constexpr double SHEAR_STRAIN = 1.0e-6;
  static const char *const COMPONENTS[] = {"xy", "xz", "yz"};
  const std::vector<double> saved = save_particles();
  input->one("change_box all triclinic");
  double sum = 0.0;
  for (int c = 0; c < 3; c++) {
    double difference = 0.0;
    for (double sign : {1.0, -1.0}) {
      const double length = c == 0 ? domain->yprd : domain->zprd;
      input->one(fmt::format("change_box all {} final {:.17g} remap", COMPONENTS[c], sign * SHEAR_STRAIN * length));
      input->one(fmt::format("minimize 0 {:.17g} {} {}", fix->relative_ftol(), fix->maxiter, fix->maxeval));
      evaluate({"press"});
      Compute *press = helper("press");
      press->compute_vector();
      difference += sign * press->vector[3 + c];    // pxy, pxz, pyz
      input->one(fmt::format("change_box all {} final 0 remap", COMPONENTS[c]));
      restore_particles(saved);
    }
    sum += -difference / (2.0 * SHEAR_STRAIN);
  }
  // change_box maps the coordinates through the triclinic box's lamda frame and back, which moves
  // some by an ulp: put them back once more in the orthogonal box
  input->one("change_box all ortho");
  restore_particles(saved);
  return sum / 3.0;
}

/* ----------------------------------------------------------------------
   tag, x, image and quaternion of every particle, on every rank (the
   probes' relaxations may move particles to other ranks)
------------------------------------------------------------------------- */

std::vector<double> Jam::save_particles()
{
  std::vector<double> mine;
  for (int i = 0; i < atom->nlocal; i++) {
    mine.insert(mine.end(), {(double) atom->tag[i], atom->x[i][0], atom->x[i][1], atom->x[i][2],
                             (double) atom->image[i], atom->quat[i][0], atom->quat[i][1], atom->quat[i][2],
                             atom->quat[i][3]});
  }
  return gather_on_all_ranks(mine, MPI_DOUBLE, world);
}

/* ----------------------------------------------------------------------
   the saved values of this rank's particles; the next command that sets
   up a run (or change_box) moves particles to the ranks that own them
------------------------------------------------------------------------- */

void Jam::restore_particles(const std::vector<double> &saved)
{
  std::unordered_map<tagint, std::size_t> where;
  for (std::size_t k = 0; k < saved.size(); k += SAVED_DOUBLES) where[(tagint) saved[k]] = k;
  for (int i = 0; i < atom->nlocal; i++) {
    const double *s = &saved[where.at(atom->tag[i])];
    for (int d = 0; d < 3; d++) atom->x[i][d] = s[1 + d];
    atom->image[i] = (imageint) s[4];
    for (int d = 0; d < 4; d++) atom->quat[i][d] = s[5 + d];
  }
}

/* ---------------------------------------------------------------------- */

Compute *Jam::helper(const std::string &name)
{
  return modify->get_compute_by_id(prefix + name);
}

/* ---------------------------------------------------------------------- */

double Jam::scalar_of(const std::string &id)
{
  return helper(id)->compute_scalar();
}

/* ----------------------------------------------------------------------
   one force evaluation with energy and virial tallied, then the state
------------------------------------------------------------------------- */

JamRecord Jam::measure()
{
  const Min *min = update->minimize;
  JamRecord r{};
  r.iterations = min->niter;
  r.evaluations = min->neval;
  r.stop = min->stop_condition;
  const auto *ours = dynamic_cast<const MinPolyhedron *>(min);
  r.residual_floor = ours ? ours->residual_floor() : 0.0;

  evaluate({"pe", "press"});

  r.energy = scalar_of("pe") / atom->natoms;
  r.residual = scalar_of("residual");
  r.pressure = scalar_of("press");
  r.phi = scalar_of("phi");
  Compute *contacts = helper("contacts");
  contacts->compute_vector();
  for (int k = 0; k < 6; k++) r.z[k] = contacts->vector[k];
  r.depth = contacts->vector[7];
  r.z_backbone = contacts->vector[9];
  r.rattlers = contacts->vector[10];
  return r;
}
