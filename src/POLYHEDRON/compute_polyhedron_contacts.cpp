/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#include "compute_polyhedron_contacts.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "pair_polyhedron_overlap.h"
#include "update.h"

#include <algorithm>

using namespace LAMMPS_NS;

// vector: Z, Z per topology (vertex-face, edge-edge, edge-face, face-face, other),
// largest V / min(V_i, V_j), mean contact depth, number of contacts
static constexpr int NVALUES = 9;

/* ---------------------------------------------------------------------- */

ComputePolyhedronContacts::ComputePolyhedronContacts(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr)
{
  if (narg != 3) error->all(FLERR, "Illegal compute polyhedron/contacts command: expected no arguments");
  if (igroup != 0) error->all(FLERR, "Compute polyhedron/contacts must use group all");
  vector_flag = 1;
  size_vector = NVALUES;
  extvector = 0;
  vector = new double[NVALUES];
}

/* ---------------------------------------------------------------------- */

ComputePolyhedronContacts::~ComputePolyhedronContacts()
{
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputePolyhedronContacts::init()
{
  pair = PairPolyhedronOverlap::require(lmp, "Compute polyhedron/contacts");
}

/* ---------------------------------------------------------------------- */

void ComputePolyhedronContacts::compute_vector()
{
  invoked_vector = update->ntimestep;
  std::vector<PolyhedronContact> contacts;
  pair->collect_contacts(contacts);

  // summed over ranks: contact count, counts per topology (indices 1-5 = Topology), sum of depths
  constexpr int NSUMS = 7;
  double local[NSUMS] = {0.0};
  double vmax = 0.0;
  for (const auto &c : contacts) {
    local[0] += 1.0;
    local[c.topology] += 1.0;    // Topology::NONE is 0 and never listed
    local[6] += c.depth;
    vmax = std::max(vmax, c.volume_fraction);
  }
  double total[NSUMS], vmax_all;
  MPI_Allreduce(local, total, NSUMS, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&vmax, &vmax_all, 1, MPI_DOUBLE, MPI_MAX, world);

  const double per_particle = atom->natoms > 0 ? 2.0 / atom->natoms : 0.0;
  for (int k = 0; k <= 5; k++) vector[k] = per_particle * total[k];
  vector[6] = vmax_all;
  vector[7] = total[0] > 0.0 ? total[6] / total[0] : 0.0;
  vector[8] = total[0];
}
