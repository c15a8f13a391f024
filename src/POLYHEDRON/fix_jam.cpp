/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#include "fix_jam.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "min.h"

#include <cmath>
#include <cstring>
#include <fstream>

using namespace LAMMPS_NS;

static const char *STAGE_NAMES[] = {"consolidate", "expand", "done"};
static constexpr int RECORD_DOUBLES = 21;
// first value of the restart block; older blocks began with the (positive) target energy
// format -3 added the modulus parameter, the protocol's overshoot energy and G per state; -2
// files (one entry fewer in each) still resume
static constexpr double RESTART_FORMAT = -3.0;
static constexpr double RESTART_FORMAT_2 = -2.0;
// relative residual that ends a relaxation with the POLYHEDRON min styles, unless given
static constexpr double DEFAULT_FTOL = 1.0e-10;

/* ---------------------------------------------------------------------- */

const char *JamRecord::stop_name() const
{
  switch (stop) {
    case Min::ETOL: return "etol";
    case Min::FTOL: return "ftol";
    case Min::ZEROFORCE: return "zeroforce";
    case Min::TIMEOUT: return "halt";
    case Min::MAXITER: return "maxiter";
    case Min::MAXEVAL: return "maxeval";
    case Min::MAXVDOTF: return "uphill";
    case Min::TRSMALL: return "stalled";
    default: return "linesearch";
  }
}

/* ----------------------------------------------------------------------
   fix ID group jam keyword value ...
------------------------------------------------------------------------- */

FixJam::FixJam(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), etol_consolidate(-1.0), etol_expand(-1.0), ftol(-1.0), maxiter(1000000),
    maxeval(10000000), file("jam"), restart_every(0), strained(false), modulus(false)
{
  restart_global = 1;
  if (igroup != 0) error->all(FLERR, "Fix jam: the protocol strains the whole box, so its group must be all, not {}", arg[1]);
  PolyGeom::JamParameters par;
  for (int iarg = 3; iarg < narg; iarg += 2) {
    if (iarg + 2 > narg) error->all(FLERR, "Fix jam: keyword {} needs a value", arg[iarg]);
    const char *key = arg[iarg], *value = arg[iarg + 1];
    auto positive = [&](const char *what) {
      const double x = utils::numeric(FLERR, value, false, lmp);
      if (!(x > 0.0)) error->all(FLERR, "Fix jam: {} must be > 0, not {}", what, value);
      return x;
    };
    if (strcmp(key, "target") == 0) par.target = positive("target energy E_t");
    else if (strcmp(key, "strain") == 0) {
      par.strain = utils::numeric(FLERR, value, false, lmp);
      if (!(par.strain < 0.0 && par.strain > -1.0))
        error->all(FLERR, "Fix jam: consolidation strain must compress, -1 < strain < 0, not {}", value);
    } else if (strcmp(key, "gamma") == 0) par.gamma = positive("gamma");
    else if (strcmp(key, "floor") == 0) par.floor = positive("floor energy");
    else if (strcmp(key, "etol") == 0) etol_consolidate = etol_expand = positive("etol");
    else if (strcmp(key, "etol_consolidate") == 0) etol_consolidate = positive("etol_consolidate");
    else if (strcmp(key, "etol_expand") == 0) etol_expand = positive("etol_expand");
    else if (strcmp(key, "ftol") == 0) ftol = positive("ftol");
    else if (strcmp(key, "maxsteps") == 0) par.max_steps = (int) positive("maxsteps");
    else if (strcmp(key, "backoff") == 0) {
      par.backoff = utils::numeric(FLERR, value, false, lmp);
      if (par.backoff != 0.0 && !(par.backoff > 1.0))
        error->all(FLERR, "Fix jam: backoff must be 0 (never) or a factor > 1, not {}", value);
    }
    else if (strcmp(key, "unrelaxed") == 0) {
      par.unrelaxed = utils::inumeric(FLERR, value, false, lmp);
      if (par.unrelaxed < 0) error->all(FLERR, "Fix jam: unrelaxed must be 0 (never) or a number of states, not {}", value);
    }
    else if (strcmp(key, "maxiter") == 0) maxiter = (int) positive("maxiter");
    else if (strcmp(key, "maxeval") == 0) maxeval = (int) positive("maxeval");
    else if (strcmp(key, "file") == 0) file = value;
    else if (strcmp(key, "modulus") == 0) modulus = utils::logical(FLERR, value, false, lmp) == 1;
    else if (strcmp(key, "restart") == 0) {
      if (iarg + 3 > narg) error->all(FLERR, "Fix jam: keyword restart needs N and a file name");
      restart_every = utils::inumeric(FLERR, value, false, lmp);
      if (restart_every < 1) error->all(FLERR, "Fix jam: restart N must be a positive integer, not {}", value);
      restart_file = arg[iarg + 2];
      iarg++;
    } else error->all(FLERR, "Fix jam: unknown keyword {}", key);
  }
  if (par.floor >= par.target) error->all(FLERR, "Fix jam: floor energy must be below the target energy");
  protocol = PolyGeom::JamProtocol(par);
}

/* ----------------------------------------------------------------------
   parameters, whether the pending strain is applied, protocol state, then
   the history, as one block of doubles
------------------------------------------------------------------------- */

static const char *const PARAMETER_NAMES[] = {"target",           "strain",      "gamma", "floor",   "maxsteps",
                                              "etol_consolidate", "etol_expand", "ftol",  "maxiter", "maxeval",
                                              "backoff",          "modulus"};
static constexpr int NPARAMETERS = sizeof(PARAMETER_NAMES) / sizeof(PARAMETER_NAMES[0]);
static constexpr int FLOOR_PARAMETER = 3;

std::vector<double> FixJam::parameter_list() const
{
  const auto &par = protocol.parameters();
  return {par.target,       par.strain,  par.gamma, par.floor,        (double) par.max_steps,
          etol_consolidate, etol_expand, ftol,      (double) maxiter, (double) maxeval,
          par.backoff,      modulus ? 1.0 : 0.0};
}

void FixJam::write_restart(FILE *fp)
{
  std::vector<double> list = {RESTART_FORMAT};
  const std::vector<double> parameters = parameter_list();
  list.insert(list.end(), parameters.begin(), parameters.end());
  list.push_back(strained ? 1.0 : 0.0);
  const std::vector<double> state = protocol.state();
  list.insert(list.end(), state.begin(), state.end());
  list.push_back((double) history.size());
  for (const auto &r : history) {
    const double row[RECORD_DOUBLES] = {(double) r.stage, (double) r.step, r.phi,      r.energy,      r.depth,
                                        r.z[0],           r.z[1],          r.z[2],     r.z[3],        r.z[4],
                                        r.z[5],           r.pressure,      r.iterations, r.evaluations, r.residual,
                                        r.residual_floor, (double) r.stop, r.z_backbone, r.rattlers,
                                        r.undone ? 1.0 : 0.0, r.shear_modulus};
    list.insert(list.end(), row, row + RECORD_DOUBLES);
  }
  if (comm->me == 0) {
    const int size = (int) (list.size() * sizeof(double));
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list.data(), sizeof(double), list.size(), fp);
  }
}

/* ----------------------------------------------------------------------
   a resumed protocol must go on with the parameters it started with
------------------------------------------------------------------------- */

void FixJam::restart(char *buf)
{
  const double *list = (const double *) buf;
  const bool format_2 = list[0] == RESTART_FORMAT_2;
  if (list[0] != RESTART_FORMAT && !format_2)
    error->all(FLERR, "Fix jam {}: the restart file holds the protocol of an older POLYHEDRON version; "
               "start the protocol again", id);
  list++;
  // a format -2 file has no modulus parameter (it measured none), overshoot energy or G per state
  const int nparameters = NPARAMETERS - (format_2 ? 1 : 0), record_doubles = RECORD_DOUBLES - (format_2 ? 1 : 0);
  std::vector<double> stored(list, list + nparameters);
  if (format_2) stored.push_back(0.0);
  const std::vector<double> now = parameter_list();
  for (int k = 0; k < NPARAMETERS; k++) {
    if (stored[k] == now[k]) continue;
    // the floor only says where the expansion ends, not how a state is reached: it may change
    if (k == FLOOR_PARAMETER) {
      if (comm->me == 0)
        utils::logmesg(lmp, "Fix jam {}: resumed with floor {} (the run started with {}); the expansion "
                       "ends once the mean energy falls below the new floor\n", id, now[k], stored[k]);
      continue;
    }
    error->all(FLERR,
                 "Fix jam {}: the restart file's protocol has {} {:.17g}, this fix command {:.17g}; "
                 "resume with the parameters the run started with",
                 id, PARAMETER_NAMES[k], stored[k], now[k]);
  }
  strained = list[nparameters] != 0.0;
  list += nparameters + 1;
  const std::size_t nstate = protocol.state().size() - (format_2 ? 1 : 0);
  protocol.restore(std::vector<double>(list, list + nstate));
  const int nrecords = (int) list[nstate];
  history.clear();
  for (int n = 0; n < nrecords; n++) {
    const double *row = list + nstate + 1 + n * record_doubles;
    history.push_back({(int) row[0], (int) row[1], row[2], row[3], row[4],
                       {row[5], row[6], row[7], row[8], row[9], row[10]}, row[17], row[18], row[11], row[12],
                       row[13], row[14], row[15], (int) row[16], row[19] != 0.0, format_2 ? 0.0 : row[20]});
  }
}

/* ---------------------------------------------------------------------- */

std::string FixJam::restart_name() const
{
  std::string name = restart_file;
  const auto star = name.find('*');
  if (star != std::string::npos) name.replace(star, 1, std::to_string(protocol.steps()));
  return name;
}

/* ---------------------------------------------------------------------- */

PolyGeom::JammingFit FixJam::fit(bool backbone) const
{
  // the last expansion: a packing consolidated again after it rearranged starts a new one
  std::size_t first = 0;
  for (std::size_t k = 0; k < history.size(); k++)
    if (history[k].stage == (int) PolyGeom::JamStage::CONSOLIDATE) first = k + 1;
  std::vector<double> phi, e, d, z, p, g;
  for (std::size_t k = first; k < history.size(); k++) {
    const JamRecord &r = history[k];
    if (r.stage != (int) PolyGeom::JamStage::EXPAND || r.undone || !in_equilibrium(r)) continue;
    phi.push_back(r.phi);
    e.push_back(r.energy);
    d.push_back(r.depth);
    z.push_back(backbone ? r.z_backbone : r.z[0]);
    p.push_back(r.pressure);
    g.push_back(r.shear_modulus);
  }
  return PolyGeom::fit_jamming(phi, e, d, z, p, g);
}

/* ---------------------------------------------------------------------- */

void FixJam::write_history() const
{
  if (comm->me != 0) return;
  std::ofstream out(file + ".csv");
  if (!out) error->one(FLERR, "Fix jam: cannot write {}.csv", file);
  out << "stage,step,phi,energy,depth,Z,Z_vertex_face,Z_edge_edge,Z_edge_face,Z_face_face,Z_other,Z_no_rattlers,"
         "rattlers,pressure,"
         "iterations,evaluations,residual,residual_floor,stop,equilibrium,undone"
      << (modulus ? ",G\n" : "\n");
  for (const auto &r : history) {
    out << fmt::format("{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{},"
                       "{:.17g},{},{},"
                       "{:.6g},{:.6g},{},{},{}",
                       STAGE_NAMES[r.stage], r.step, r.phi, r.energy, r.depth, r.z[0], r.z[1], r.z[2], r.z[3],
                       r.z[4], r.z[5], r.z_backbone, (long) r.rattlers, r.pressure, (long) r.iterations, (long) r.evaluations, r.residual,
                       r.residual_floor, r.stop_name(), in_equilibrium(r) ? 1 : 0, r.undone ? 1 : 0);
    // an empty G: the state was not probed (consolidation, undone, or not in equilibrium)
    if (modulus) out << (r.shear_modulus != 0.0 ? fmt::format(",{:.17g}", r.shear_modulus) : std::string(","));
    out << "\n";
  }
}

/* ---------------------------------------------------------------------- */

void FixJam::write_results() const
{
  const PolyGeom::JammingFit f = fit(), fb = fit(true);
  const auto &par = protocol.parameters();
  // jam ... fit can ask before the protocol ends: the fits of the states so far, and the files say so
  const bool finished = protocol.stage() == PolyGeom::JamStage::DONE;
  if (comm->me != 0) return;
  if (!finished)
    utils::logmesg(lmp, "jam: the protocol is not finished ({} states so far): the results below are interim\n",
                   history.size());
  int expanded = 0, excluded = 0;
  for (const auto &r : history)
    if (r.stage == (int) PolyGeom::JamStage::EXPAND) {
      expanded++;
      excluded += in_equilibrium(r) ? 0 : 1;
    }
  if (excluded)
    utils::logmesg(lmp, "jam: {} of {} expansion states are not in equilibrium (relative residual above {:.3g}) "
                   "and stay out of the fits\n", excluded, expanded, relative_ftol());
  // a line through fewer than 3 states has no interval: undefined, never "+- 0"
  auto logged = [](const PolyGeom::LineFit &l, double value, double ci, const char *format) {
    if (!l.valid()) return fmt::format("undefined ({} states)", l.points);
    return fmt::format(fmt::runtime(format), value, ci);
  };
  utils::logmesg(lmp,
                 "jam results: phi_J = {}{} ({} states, phi {:.6f} to {:.6f}, 95%), beta = {}, Z_J = {} "
                 "(without rattlers {}), pressure exponent = {}\n",
                 logged(f.threshold, f.phi_j, f.phi_j_ci95, "{:.6f} +- {:.6f}"),
                 f.bounded ? " (bounded by the lowest jammed state)" : "", f.threshold.points, f.phi_low,
                 f.phi_high, logged(f.energy, f.beta, f.beta_ci95, "{:.3f} +- {:.3f}"),
                 logged(f.contacts, f.z_j, f.z_j_ci95, "{:.3f} +- {:.3f}"),
                 logged(fb.contacts, fb.z_j, fb.z_j_ci95, "{:.3f} +- {:.3f}"),
                 logged(f.pressure, f.p_exponent, f.p_exponent_ci95, "{:.3f} +- {:.3f}"));
  if (modulus)
    utils::logmesg(lmp, "jam results: shear-modulus exponent = {}\n",
                   logged(f.modulus, f.g_exponent, f.g_exponent_ci95, "{:.3f} +- {:.3f}"));
  std::ofstream out(file + ".json");
  if (!out) error->one(FLERR, "Fix jam: cannot write {}.json", file);
  out << "{\n";
  out << fmt::format("  \"N\": {},\n", atom->natoms);
  out << fmt::format("  \"consolidated\": {},\n", protocol.consolidated() ? "true" : "false");
  out << fmt::format("  \"finished\": {},\n", finished ? "true" : "false");
  out << PolyGeom::jamming_fit_json(f, fb);
  out << fmt::format("  \"states_out_of_equilibrium\": {},\n", excluded);
  out << fmt::format("  \"parameters\": {{\"target\": {}, \"strain\": {}, \"gamma\": {}, \"m\": {}, "
                     "\"floor\": {}, \"etol_consolidate\": {}, \"etol_expand\": {}, \"ftol\": {}, "
                     "\"backoff\": {}, \"backoffs\": {}, \"unrelaxed\": {}, \"reconsolidations\": {}, \"modulus\": {}}},\n",
                     par.target, par.strain, par.gamma, par.exponent, par.floor, etol(PolyGeom::JamStage::CONSOLIDATE),
                     etol(PolyGeom::JamStage::EXPAND), relative_ftol(), par.backoff, protocol.backoffs(), par.unrelaxed,
                     protocol.reconsolidations(), modulus ? "true" : "false");
  out << fmt::format("  \"steps\": {}\n}}\n", protocol.steps());
}

/* ----------------------------------------------------------------------
   where the input gives none, the tolerances of Smith, Alam & Fisher:
   D_E = 1e-12 at N = 25, 2.5e-13 at N = 100 and 6.25e-14 at N = 400 in
   consolidation (1e-12 * 25 / N), 1e-8 in the expansion of N >= 100
------------------------------------------------------------------------- */

double FixJam::relative_ftol() const
{
  return ftol > 0.0 ? ftol : DEFAULT_FTOL;
}

/* ----------------------------------------------------------------------
   judged by the residual whatever stopped the minimizer: a relaxation
   that ended on D_E, a cap or a failed line search may still be (or not
   be) in equilibrium. A relaxation halted below the floor was cut off
   there (the state that ends the expansion, or a dilute early state of the
   consolidation) and is not, whatever its residual (which ftol 1e10, the
   paper's D_E alone, would otherwise let through).
------------------------------------------------------------------------- */

bool FixJam::in_equilibrium(const JamRecord &r) const
{
  if (r.stop == Min::TIMEOUT && r.energy < protocol.parameters().floor) return false;
  return r.stop == Min::ZEROFORCE || r.residual < MAX(relative_ftol(), r.residual_floor);
}

/* ---------------------------------------------------------------------- */

int FixJam::unrelaxed_run(const JamRecord &r) const
{
  auto unrelaxed = [&](const JamRecord &s) {
    return !in_equilibrium(s) && s.energy >= protocol.parameters().floor;
  };
  if (protocol.stage() != PolyGeom::JamStage::EXPAND || !unrelaxed(r)) return 0;
  int run = 1;
  for (auto k = history.rbegin(); k != history.rend() && k->stage == (int) PolyGeom::JamStage::EXPAND; ++k) {
    if (k->undone) continue;    // a step taken back says nothing about relaxing
    if (!unrelaxed(*k)) break;
    run++;
  }
  return run;
}

/* ---------------------------------------------------------------------- */

double FixJam::etol(PolyGeom::JamStage stage) const
{
  const double n = (double) atom->natoms;
  const double consolidate = etol_consolidate > 0.0 ? etol_consolidate : 1.0e-12 * MIN(1.0, 25.0 / n);
  if (stage == PolyGeom::JamStage::CONSOLIDATE) return consolidate;
  if (etol_expand > 0.0) return etol_expand;
  return n >= 100.0 ? 1.0e-8 : consolidate;
}
