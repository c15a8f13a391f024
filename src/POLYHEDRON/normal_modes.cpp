/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   normal_modes PREFIX [zero T] [dump K]: the Hessian of the packing in
   (x, u = D theta) per particle, its stiffness part and their spectra over
   the non-rattlers (PolyGeom::spectrum_of), written as PREFIX.modes.csv,
   PREFIX.modes.json and, with dump, the K softest non-trivial modes as
   PREFIX.modes.dump (one frame per mode, for OVITO)
------------------------------------------------------------------------- */

#include "normal_modes.h"

#include "atom.h"
#include "atom_vec_polyhedron.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "gather_on_rank0.h"
#include "input.h"
#include "pair_polyhedron_overlap.h"
#include "polyhedron_modes.h"

#include <fstream>
#include <utility>

using namespace LAMMPS_NS;

// dense eigen-decomposition on rank 0: 6N coordinates, O((6N)^3) time, (6N)^2 doubles
static constexpr bigint LARGEST_N = 2000;
// global translations of the periodic box: zero modes every packing has
static constexpr int TRANSLATIONS = 3;

/* ---------------------------------------------------------------------- */

void NormalModes::command(int narg, char **arg)
{
  AtomVecPolyhedron::require(lmp, "normal_modes");
  auto pair = PairPolyhedronOverlap::require(lmp, "normal_modes");
  if (narg < 1) error->all(FLERR, "Illegal normal_modes command: expected a file prefix");
  const std::string prefix = arg[0];
  double zero_tolerance = 1.0e-8;
  int dumped = 0;
  for (int iarg = 1; iarg < narg; iarg += 2) {
    if (iarg + 1 >= narg) error->all(FLERR, "Illegal normal_modes command: keyword {} needs a value", arg[iarg]);
    const std::string keyword = arg[iarg];
    if (keyword == "zero") {
      zero_tolerance = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(zero_tolerance > 0.0 && zero_tolerance < 1.0))
        error->all(FLERR, "normal_modes: zero must be between 0 and 1 (a fraction of the largest eigenvalue)");
    } else if (keyword == "dump") {
      dumped = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (dumped < 0) error->all(FLERR, "normal_modes: dump must be 0 or more modes");
    } else
      error->all(FLERR, "Illegal normal_modes command: unknown keyword {}", keyword);
  }
  if (!domain->xperiodic || !domain->yperiodic || !domain->zperiodic)
    error->all(FLERR, "normal_modes counts the 3 translations of a periodic box as trivial: the box must be "
               "periodic in x, y and z");
  if (!atom->tag_enable || !atom->tag_consecutive())
    error->all(FLERR, "normal_modes indexes the Hessian by atom ID and needs IDs 1 to N (reset_atoms id)");
  if (atom->natoms > LARGEST_N)
    error->all(FLERR, "normal_modes diagonalizes a dense 6N x 6N matrix on rank 0; {} particles are more than "
               "its limit of {}", atom->natoms, LARGEST_N);
  per_particle = pair->rotates() ? 6 : 3;

  // forces, neighbour lists and contacts of the current state
  input->one("run 0 post no");
  std::vector<double> full, stiffness;
  pair->hessian_triplets(full);
  pair->hessian_triplets(stiffness, true);
  std::vector<PolyhedronContact> contacts;
  pair->collect_contacts(contacts);
  const std::vector<tagint> touching = PairPolyhedronOverlap::contact_tags_on_rank0(contacts, world);
  const std::vector<double> all_full = gather_on_rank0(full, MPI_DOUBLE, world);
  const std::vector<double> all_stiffness = gather_on_rank0(stiffness, MPI_DOUBLE, world);
  if (comm->me != 0) return;

  const int n = (int) atom->natoms;
  std::vector<std::pair<int, int>> pairs;
  for (size_t k = 0; k + 1 < touching.size(); k += 2) pairs.emplace_back((int) touching[k] - 1, (int) touching[k + 1] - 1);
  const std::vector<bool> rattler = PolyGeom::find_rattlers(n, pairs);
  std::vector<bool> backbone(n);
  int kept = 0, kept_contacts = 0;
  for (int i = 0; i < n; i++) kept += (backbone[i] = !rattler[i]);
  for (const auto &[a, b] : pairs) kept_contacts += backbone[a] && backbone[b];

  const PolyGeom::Spectrum h = PolyGeom::spectrum_of(dense_on_rank0(all_full, backbone), per_particle, zero_tolerance);
  const PolyGeom::Spectrum k =
      PolyGeom::spectrum_of(dense_on_rank0(all_stiffness, backbone), per_particle, zero_tolerance);
  const int deficit = per_particle * kept - kept_contacts - TRANSLATIONS;

  std::ofstream csv(prefix + ".modes.csv");
  if (!csv) error->one(FLERR, "normal_modes: cannot write {}.modes.csv", prefix);
  csv << "matrix,index,eigenvalue,participation,translational\n";
  for (const auto &[name, s] : {std::make_pair("hessian", &h), std::make_pair("stiffness", &k)})
    for (Eigen::Index m = 0; m < s->eigenvalues.size(); m++)
      csv << fmt::format("{},{},{:.17g},{:.6g},{:.6g}\n", name, m + 1, s->eigenvalues[m], s->participation[m],
                         s->translational[m]);

  std::ofstream json(prefix + ".modes.json");
  if (!json) error->one(FLERR, "normal_modes: cannot write {}.modes.json", prefix);
  auto summary = [&](const PolyGeom::Spectrum &s) {
    const Eigen::Index first = std::min<Eigen::Index>(s.zero, s.eigenvalues.size() - 1);
    return fmt::format("{{\"zero\": {}, \"nontrivial_zero\": {}, \"negative\": {}, \"threshold\": {:.17g}, "
                       "\"lowest_nonzero\": {:.17g}, \"largest\": {:.17g}}}",
                       s.zero, s.zero - TRANSLATIONS, s.negative, s.threshold,
                       s.eigenvalues.size() ? s.eigenvalues[first] : 0.0,
                       s.eigenvalues.size() ? s.eigenvalues[s.eigenvalues.size() - 1] : 0.0);
  };
  json << "{\n";
  json << fmt::format("  \"N\": {},\n  \"coordinates_per_particle\": {},\n", n, per_particle);
  json << fmt::format("  \"contacts\": {},\n  \"Z\": {:.17g},\n", pairs.size(), n ? 2.0 * pairs.size() / n : 0.0);
  json << fmt::format("  \"rattlers\": {},\n  \"backbone\": {},\n  \"backbone_contacts\": {},\n", n - kept, kept,
                      kept_contacts);
  json << fmt::format("  \"Z_backbone\": {:.17g},\n", kept ? 2.0 * kept_contacts / kept : 0.0);
  json << fmt::format("  \"deficit\": {},\n  \"zero_tolerance\": {:.17g},\n", deficit, zero_tolerance);
  json << fmt::format("  \"hessian\": {},\n  \"stiffness\": {}\n}}\n", summary(h), summary(k));

  if (dumped > 0) {
    std::ofstream dump(prefix + ".modes.dump");
    if (!dump) error->one(FLERR, "normal_modes: cannot write {}.modes.dump", prefix);
    // rows of the backbone's particles in the spectrum's coordinates
    std::vector<int> row(n, -1);
    for (int i = 0, r = 0; i < n; i++)
      if (backbone[i]) row[i] = per_particle * r++;
    for (int m = TRANSLATIONS; m < std::min<int>(TRANSLATIONS + dumped, (int) h.eigenvalues.size()); m++) {
      dump << fmt::format("ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\n", m + 1, n);
      dump << fmt::format("ITEM: BOX BOUNDS pp pp pp\n{} {}\n{} {}\n{} {}\n", domain->boxlo[0], domain->boxhi[0],
                          domain->boxlo[1], domain->boxhi[1], domain->boxlo[2], domain->boxhi[2]);
      dump << "ITEM: ATOMS id dx dy dz ux uy uz eigenvalue\n";
      for (int i = 0; i < n; i++) {
        double v[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
        if (row[i] >= 0)
          for (int c = 0; c < per_particle; c++) v[c] = h.modes(row[i] + c, m);
        dump << fmt::format("{} {:.9g} {:.9g} {:.9g} {:.9g} {:.9g} {:.9g} {:.9g}\n", i + 1, v[0], v[1], v[2], v[3],
                            v[4], v[5], h.eigenvalues[m]);
      }
    }
  }
  utils::logmesg(lmp,
                 "normal_modes: {} particles, {} rattlers, {} contacts among the other {} (Z {:.4f}); deficit "
                 "{} x {} - {} - {} = {}; zero modes beyond the {} translations (|lambda| <= {:.3g}): Hessian {}, "
                 "stiffness part {}; negative: Hessian {}\n",
                 n, n - kept, kept_contacts, kept, kept ? 2.0 * kept_contacts / kept : 0.0, per_particle, kept,
                 kept_contacts, TRANSLATIONS, deficit, TRANSLATIONS, h.threshold, h.zero - TRANSLATIONS,
                 k.zero - TRANSLATIONS, h.negative);
}

/* ----------------------------------------------------------------------
   the gathered triplets as a dense matrix over the kept particles'
   coordinates (rotation coordinates dropped when there are none)
------------------------------------------------------------------------- */

Eigen::MatrixXd NormalModes::dense_on_rank0(const std::vector<double> &triplets, const std::vector<bool> &keep) const
{
  const int n = (int) keep.size();
  std::vector<int> index(6 * (size_t) n, -1);
  int rows = 0;
  for (int i = 0; i < n; i++)
    if (keep[i])
      for (int c = 0; c < per_particle; c++) index[6 * i + c] = rows++;
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(rows, rows);
  for (size_t t = 0; t + 2 < triplets.size(); t += 3) {
    const int r = index[(size_t) triplets[t]], c = index[(size_t) triplets[t + 1]];
    if (r >= 0 && c >= 0) dense(r, c) += triplets[t + 2];
  }
  return dense;
}
