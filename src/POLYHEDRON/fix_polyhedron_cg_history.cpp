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
#include "gather_on_rank0.h"
#include "memory.h"
#include "min_polyhedron_cg.h"
#include "update.h"

#include <unordered_map>
#include <vector>

using namespace LAMMPS_NS;

// the global record: timestep, force . direction, last energy drop, atom count, then per atom its ID
// and VALUES values
static constexpr int HEADER = 4;

/* ---------------------------------------------------------------------- */

FixPolyhedronCGHistory::FixPolyhedronCGHistory(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), tracked(nullptr), stored(nullptr), restored(false), restored_step(-1),
    restored_along(0.0), restored_drop(0.0)
{
  maxexchange = VALUES;
  FixPolyhedronCGHistory::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
}

FixPolyhedronCGHistory::~FixPolyhedronCGHistory()
{
  atom->delete_callback(id, Atom::GROW);
  memory->destroy(stored);
}

/* ---------------------------------------------------------------------- */

void FixPolyhedronCGHistory::track(MinPolyhedronCG *search)
{
  tracked = search;
  restart_global = search ? 1 : 0;
}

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
   the tracked search, every atom's on rank 0 (collective)
------------------------------------------------------------------------- */

void FixPolyhedronCGHistory::write_restart(FILE *fp)
{
  std::vector<double> mine;
  mine.reserve((std::size_t) atom->nlocal * (1 + VALUES));
  for (int i = 0; i < atom->nlocal; i++) {
    mine.push_back((double) atom->tag[i]);
    for (const double *v : {tracked->hx, tracked->hu, tracked->fx, tracked->fu})
      for (int k = 0; k < 3; k++) mine.push_back(v[3 * i + k]);
  }
  const std::vector<double> all = gather_on_rank0(mine, MPI_DOUBLE, world);
  if (comm->me != 0) return;
  const double header[HEADER] = {(double) update->ntimestep, tracked->along, tracked->last_drop,
                                 (double) (all.size() / (1 + VALUES))};
  const int size = (int) ((HEADER + all.size()) * sizeof(double));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(header, sizeof(double), HEADER, fp);
  fwrite(all.data(), sizeof(double), all.size(), fp);
}

/* ----------------------------------------------------------------------
   each rank takes its atoms' values; the search is kept only if every
   atom had one (collective: add_fix calls it on every rank)
------------------------------------------------------------------------- */

void FixPolyhedronCGHistory::restart(char *buf)
{
  const double *list = (const double *) buf;
  restored_step = (bigint) list[0];
  restored_along = list[1];
  restored_drop = list[2];
  const bigint count = (bigint) list[3];
  std::unordered_map<tagint, int> local;
  for (int i = 0; i < atom->nlocal; i++) local[atom->tag[i]] = i;
  bigint found = 0;
  for (bigint n = 0; n < count; n++) {
    const double *entry = list + HEADER + n * (1 + VALUES);
    const auto at = local.find((tagint) entry[0]);
    if (at == local.end()) continue;
    for (int k = 0; k < VALUES; k++) stored[at->second][k] = entry[1 + k];
    found++;
  }
  bigint total = 0;
  MPI_Allreduce(&found, &total, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  restored = total == atom->natoms && count == atom->natoms;
}

/* ----------------------------------------------------------------------
   the restored values travel with their atoms until the minimization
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
