/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#include "atom_vec_polyhedron.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"
#include "update.h"
#include "utils.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

using namespace LAMMPS_NS;

// per-atom field name; "quat" and "quatw" are taken by core LAMMPS consumers
static const char QUAT_FIELD[] = "pquat";
static const char *const QUAT_PROPERTIES[] = {"pquatw", "pquati", "pquatj", "pquatk"};

/* ---------------------------------------------------------------------- */

AtomVecPolyhedron::AtomVecPolyhedron(LAMMPS *lmp) : AtomVec(lmp), quat(nullptr)
{
  molecular = Atom::ATOMIC;
  mass_type = PER_TYPE;
  atom->torque_flag = 1;

  atom->add_peratom(QUAT_FIELD, &quat, Atom::DOUBLE, 4);

  // orientation reaches ghosts every step; torque comes back from them
  fields_grow = (char *) "torque pquat";
  fields_copy = (char *) "pquat";
  fields_comm = (char *) "pquat";
  fields_comm_vel = (char *) "pquat";
  fields_reverse = (char *) "torque";
  fields_border = (char *) "pquat";
  fields_border_vel = (char *) "pquat";
  fields_exchange = (char *) "pquat";
  fields_restart = (char *) "pquat";
  fields_create = (char *) "pquat";
  fields_data_atom = (char *) "id type x pquat";
  fields_data_vel = (char *) "id v";
}

/* ---------------------------------------------------------------------- */

AtomVecPolyhedron *AtomVecPolyhedron::require(LAMMPS *lmp, const std::string &who)
{
  auto avec = dynamic_cast<AtomVecPolyhedron *>(lmp->atom->style_match("polyhedron"));
  if (!avec) lmp->error->all(FLERR, "{} requires atom_style polyhedron", who);
  return avec;
}

/* ----------------------------------------------------------------------
   Atom keeps our field's address in its peratom list; a later atom_style
   command would otherwise find this stale entry first
------------------------------------------------------------------------- */

AtomVecPolyhedron::~AtomVecPolyhedron()
{
  memory->destroy(quat);
  for (int i = 0; i < atom->nperatom; i++) {
    if (atom->peratom[i].address != (void *) &quat) continue;
    delete[] atom->peratom[i].name;
    for (int j = i + 1; j < atom->nperatom; j++) atom->peratom[j - 1] = atom->peratom[j];
    atom->nperatom--;
    break;
  }
}

/* ----------------------------------------------------------------------
   atom_style polyhedron library.poly shape1 [shape2 ...]: shape i for type i;
   a name ending in .off is read from that OFF file instead
------------------------------------------------------------------------- */

void AtomVecPolyhedron::process_args(int narg, char **arg)
{
  if (narg < 2)
    error->all(FLERR, "Illegal atom_style polyhedron command: expected a shape file and one shape name per atom type");
  load_shapes(arg[0], std::vector<std::string>(arg + 1, arg + narg));
  setup_fields();
}

/* ---------------------------------------------------------------------- */

void AtomVecPolyhedron::load_shapes(const std::string &library, const std::vector<std::string> &names)
{
  const std::string path = utils::get_potential_file_path(library);
  if (path.empty()) error->all(FLERR, "atom_style polyhedron: cannot open shape file {}", library);
  const std::string units = utils::get_potential_units(path, "polyhedron shape");
  if (!units.empty() && units != update->unit_style)
    error->all(FLERR, "atom_style polyhedron: shape file {} is for units {}, but units are {}", library, units,
               update->unit_style);

  std::vector<PolyGeom::ConvexShape> library_shapes;
  try {
    std::ifstream in(path);
    library_shapes = PolyGeom::read_shape_library(in, library);
    for (const auto &name : names) {
      if (utils::strmatch(name, "\\.off$")) {
        std::ifstream off(utils::get_potential_file_path(name));
        if (!off) error->all(FLERR, "atom_style polyhedron: cannot open OFF file {}", name);
        const std::string base = utils::path_basename(name);
        shapes.push_back(PolyGeom::read_off(off, name, base.substr(0, base.size() - 4)));
        continue;
      }
      bool found = false;
      for (const auto &s : library_shapes)
        if (s.name == name) {
          shapes.push_back(s);
          found = true;
        }
      if (!found) error->all(FLERR, "atom_style polyhedron: shape {} is not in file {}", name, library);
    }
  } catch (PolyGeom::ShapeError &e) {
    error->all(FLERR, "atom_style polyhedron: {}", e.what());
  }

  if (comm->me != 0) return;
  for (std::size_t t = 0; t < shapes.size(); t++) {
    const auto &s = shapes[t];
    utils::logmesg(lmp,
                   "polyhedron shape {} (type {}): {} vertices, {} faces, volume {:.10g}, "
                   "circumradius {:.10g}, sphericity psi {:.4f}\n",
                   s.name, t + 1, s.vertices.size(), s.faces.size(), s.volume, s.circumradius, s.sphericity);
  }
}

/* ---------------------------------------------------------------------- */

void AtomVecPolyhedron::init()
{
  AtomVec::init();
  check_shape_count();
}

/* ---------------------------------------------------------------------- */

void AtomVecPolyhedron::check_shape_count()
{
  if (atom->ntypes != nshapes())
    error->all(FLERR, "atom_style polyhedron lists {} shapes, but there are {} atom types", nshapes(),
               atom->ntypes);
}

/* ----------------------------------------------------------------------
   unset masses default to the shape volume (unit density): the athermal
   protocol never uses them, but LAMMPS checks them before init() runs
------------------------------------------------------------------------- */

void AtomVecPolyhedron::grow(int n)
{
  AtomVec::grow(n);
  if (!atom->mass || atom->ntypes == 0) return;
  check_shape_count();
  for (int t = 1; t <= atom->ntypes; t++)
    if (!atom->mass_setflag[t]) atom->set_mass(FLERR, t, shape(t).volume);
}

/* ---------------------------------------------------------------------- */

void AtomVecPolyhedron::create_atom_post(int ilocal)
{
  quat[ilocal][0] = 1.0;
  quat[ilocal][1] = quat[ilocal][2] = quat[ilocal][3] = 0.0;
}

/* ---------------------------------------------------------------------- */

void AtomVecPolyhedron::data_atom_post(int ilocal)
{
  check_quaternion(ilocal, "Atoms section of data file");
}

/* ----------------------------------------------------------------------
   normalize, rejecting zero or non-finite quaternions
------------------------------------------------------------------------- */

void AtomVecPolyhedron::check_quaternion(int i, const char *where)
{
  double *q = quat[i];
  double largest = 0.0;
  for (int k = 0; k < 4; k++) largest = std::max(largest, std::abs(q[k]));
  double norm = 0.0;
  if (largest > 0.0 && std::isfinite(largest)) {
    for (int k = 0; k < 4; k++) norm += (q[k] / largest) * (q[k] / largest);
    norm = largest * std::sqrt(norm);
  }
  if (!std::isfinite(norm) || norm == 0.0)
    error->one(FLERR, "Invalid quaternion ({} {} {} {}) for atom {} in {}: it must be finite and non-zero", q[0], q[1],
               q[2], q[3], atom->tag[i], where);
  // already unit quaternions stay bit for bit, so write_data/read_data round trips are exact
  if (std::abs(norm - 1.0) > 4.0 * std::numeric_limits<double>::epsilon())
    for (int k = 0; k < 4; k++) q[k] /= norm;
}

/* ----------------------------------------------------------------------
   compute property/atom names pquatw pquati pquatj pquatk
------------------------------------------------------------------------- */

int AtomVecPolyhedron::property_atom(char *name)
{
  for (int k = 0; k < 4; k++)
    if (strcmp(name, QUAT_PROPERTIES[k]) == 0) return k;
  return -1;
}

/* ---------------------------------------------------------------------- */

void AtomVecPolyhedron::pack_property_atom(int index, double *buf, int nvalues, int groupbit)
{
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  for (int i = 0, n = 0; i < nlocal; i++, n += nvalues) buf[n] = (mask[i] & groupbit) ? quat[i][index] : 0.0;
}
