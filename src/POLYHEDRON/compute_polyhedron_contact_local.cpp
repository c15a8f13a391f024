/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#include "compute_polyhedron_contact_local.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "pair_polyhedron_overlap.h"
#include "update.h"

using namespace LAMMPS_NS;

// columns: tag_i tag_j volume depth topology nx ny nz area
static constexpr int NCOLUMNS = 9;

/* ---------------------------------------------------------------------- */

ComputePolyhedronContactLocal::ComputePolyhedronContactLocal(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr), nmax(0)
{
  if (narg != 3) error->all(FLERR, "Illegal compute polyhedron/contact/local command: expected no arguments");
  local_flag = 1;
  size_local_cols = NCOLUMNS;
  size_local_rows = 0;
  array_local = nullptr;
}

/* ---------------------------------------------------------------------- */

ComputePolyhedronContactLocal::~ComputePolyhedronContactLocal()
{
  memory->destroy(array_local);
}

/* ---------------------------------------------------------------------- */

void ComputePolyhedronContactLocal::init()
{
  pair = PairPolyhedronOverlap::require(lmp, "Compute polyhedron/contact/local");
}

/* ----------------------------------------------------------------------
   one row per touching pair with both particles in the group
------------------------------------------------------------------------- */

void ComputePolyhedronContactLocal::compute_local()
{
  invoked_local = update->ntimestep;
  std::vector<PolyhedronContact> contacts;
  pair->collect_contacts(contacts);

  const int *mask = atom->mask;
  std::vector<const PolyhedronContact *> kept;
  for (const auto &c : contacts)
    if ((mask[c.i] & groupbit) && (mask[c.j] & groupbit)) kept.push_back(&c);

  if ((int) kept.size() > nmax) {
    nmax = kept.size();
    memory->destroy(array_local);
    memory->create(array_local, nmax, NCOLUMNS, "polyhedron/contact/local:array");
  }
  size_local_rows = kept.size();
  for (std::size_t n = 0; n < kept.size(); n++) {
    const PolyhedronContact &c = *kept[n];
    const double row[NCOLUMNS] = {(double) c.tag_i, (double) c.tag_j, c.volume, c.depth, (double) c.topology,
                                  c.normal[0], c.normal[1], c.normal[2], c.area};
    for (int k = 0; k < NCOLUMNS; k++) array_local[n][k] = row[k];
  }
}

/* ---------------------------------------------------------------------- */

double ComputePolyhedronContactLocal::memory_usage()
{
  return (double) nmax * NCOLUMNS * sizeof(double);
}
