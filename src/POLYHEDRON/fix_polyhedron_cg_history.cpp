/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#include "fix_polyhedron_cg_history.h"

#include "atom.h"
#include "comm.h"
#include "memory.h"
#include "min_polyhedron_cg.h"
#include "update.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

FixPolyhedronCGHistory::FixPolyhedronCGHistory(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), tracked(nullptr), stored(nullptr), restored(false), restored_step(-1),
    restored_along(0.0), restored_drop(0.0)
{
  restart_global = 1;
  restart_peratom = 1;
  maxexchange = VALUES;
  FixPolyhedronCGHistory::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

FixPolyhedronCGHistory::~FixPolyhedronCGHistory()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(stored);
}

/* ---------------------------------------------------------------------- */

bool FixPolyhedronCGHistory::resume(MinPolyhedronCG &search)
{
  if (!restored || restored_step != update->ntimestep) return false;
  restored = false;
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < 3; k++) {
      search.hx[3 * i + k] = stored[i][k];
      search.hu[3 * i + k] = stored[i][3 + k];
      search.fx[3 * i + k] = stored[i][6 + k];
      search.fu[3 * i + k] = stored[i][9 + k];
    }
  search.along = restored_along;
  search.last_drop = restored_drop;
  return true;
}

/* ----------------------------------------------------------------------
   global part: whether a search was in progress, its timestep and scalars
------------------------------------------------------------------------- */

void FixPolyhedronCGHistory::write_restart(FILE *fp)
{
  const double list[4] = {tracked ? 1.0 : 0.0, (double) update->ntimestep, tracked ? tracked->along : 0.0,
                          tracked ? tracked->last_drop : 0.0};
  if (comm->me == 0) {
    const int size = (int) sizeof(list);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 4, fp);
  }
}

void FixPolyhedronCGHistory::restart(char *buf)
{
  const double *list = (const double *) buf;
  restored = list[0] != 0.0;
  restored_step = (bigint) list[1];
  restored_along = list[2];
  restored_drop = list[3];
}

/* ----------------------------------------------------------------------
   per atom: the search's vectors while one is tracked, else nothing
   (buf[0] is the count, itself included, as other fixes read it)
------------------------------------------------------------------------- */

int FixPolyhedronCGHistory::pack_restart(int i, double *buf)
{
  if (!tracked) {
    buf[0] = 1;
    return 1;
  }
  buf[0] = VALUES + 1;
  for (int k = 0; k < 3; k++) {
    buf[1 + k] = tracked->hx[3 * i + k];
    buf[4 + k] = tracked->hu[3 * i + k];
    buf[7 + k] = tracked->fx[3 * i + k];
    buf[10 + k] = tracked->fu[3 * i + k];
  }
  return VALUES + 1;
}

void FixPolyhedronCGHistory::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  if (static_cast<int>(extra[nlocal][m]) != VALUES + 1) return;
  for (int k = 0; k < VALUES; k++) stored[nlocal][k] = extra[nlocal][m + 1 + k];
}

int FixPolyhedronCGHistory::maxsize_restart()
{
  return tracked ? VALUES + 1 : 1;
}

int FixPolyhedronCGHistory::size_restart(int)
{
  return tracked ? VALUES + 1 : 1;
}

/* ----------------------------------------------------------------------
   the restored vectors travel with their atoms until the minimization
   takes them
------------------------------------------------------------------------- */

void FixPolyhedronCGHistory::grow_arrays(int nmax)
{
  memory->grow(stored, nmax, VALUES, "polyhedron/cg:stored");
}

void FixPolyhedronCGHistory::copy_arrays(int i, int j, int)
{
  for (int k = 0; k < VALUES; k++) stored[j][k] = stored[i][k];
}

int FixPolyhedronCGHistory::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < VALUES; k++) buf[k] = stored[i][k];
  return VALUES;
}

int FixPolyhedronCGHistory::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < VALUES; k++) stored[nlocal][k] = buf[k];
  return VALUES;
}

double FixPolyhedronCGHistory::memory_usage()
{
  return (double) atom->nmax * VALUES * sizeof(double);
}
