/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#include "compute_polyhedron_contacts.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "pair_polyhedron_overlap.h"
#include "polyhedron_modes.h"
#include "update.h"

#include <algorithm>
#include <map>
#include <utility>

using namespace LAMMPS_NS;

// vector: Z, Z per topology (vertex-face, edge-edge, edge-face, face-face, other),
// largest V / min(V_i, V_j), mean contact depth, number of contacts, Z without rattlers, rattlers
static constexpr int NVALUES = 11;
// a particle with fewer contacts than this (counting only non-rattlers) is a rattler
static constexpr int RATTLER_CONTACTS = 4;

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
  RankSums local(NSUMS, pair->reproducible());
  double vmax = 0.0;
  for (const auto &c : contacts) {
    local.add(0, 1.0);
    local.add(c.topology, 1.0);    // Topology::NONE is 0 and never listed
    local.add(6, c.depth);
    vmax = std::max(vmax, c.volume_fraction);
  }
  double total[NSUMS], vmax_all;
  local.reduce(world, total);
  MPI_Allreduce(&vmax, &vmax_all, 1, MPI_DOUBLE, MPI_MAX, world);

  const double per_particle = atom->natoms > 0 ? 2.0 / atom->natoms : 0.0;
  for (int k = 0; k <= 5; k++) vector[k] = per_particle * total[k];
  vector[6] = vmax_all;
  vector[7] = total[0] > 0.0 ? total[6] / total[0] : 0.0;
  vector[8] = total[0];
  backbone_contacts(contacts, vector[9], vector[10]);
}

/* ----------------------------------------------------------------------
   rattlers removed one after another until every particle left has at
   least RATTLER_CONTACTS contacts with the others left; z: 2 contacts /
   particles among those (rank 0 prunes the gathered contact graph)
------------------------------------------------------------------------- */

void ComputePolyhedronContacts::backbone_contacts(const std::vector<PolyhedronContact> &contacts, double &z,
                                                  double &rattlers)
{
  const std::vector<tagint> all = PairPolyhedronOverlap::contact_tags_on_rank0(contacts, world);
  double result[2] = {0.0, 0.0};
  if (comm->me == 0) {
    // particles by index in order of first contact (the graph's own numbering)
    std::map<tagint, int> index;
    std::vector<std::pair<int, int>> pairs;
    for (size_t n = 0; n + 1 < all.size(); n += 2) {
      const int a = index.emplace(all[n], (int) index.size()).first->second;
      const int b = index.emplace(all[n + 1], (int) index.size()).first->second;
      pairs.emplace_back(a, b);
    }
    const std::vector<bool> rattler = PolyGeom::find_rattlers((int) index.size(), pairs, RATTLER_CONTACTS);
    double kept_contacts = 0.0, particles = 0.0;
    for (const auto &[a, b] : pairs) kept_contacts += 2.0 * (!rattler[a] && !rattler[b]);
    for (bool r : rattler) particles += !r;
    // particles without any contact are rattlers too
    result[0] = particles > 0.0 ? kept_contacts / particles : 0.0;
    result[1] = (double) atom->natoms - particles;
  }
  MPI_Bcast(result, 2, MPI_DOUBLE, 0, world);
  z = result[0];
  rattlers = result[1];
}
