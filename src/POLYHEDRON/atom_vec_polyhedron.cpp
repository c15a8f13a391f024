/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#include "atom_vec_polyhedron.h"

#include "atom.h"
#include "collective_error.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "update.h"
#include "utils.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   the orientation (w,i,j,k), body to space frame, is core LAMMPS's per-atom
   quat, so set quat/random, displace_atoms rotate, fix move, compute
   property/atom quatw ... and extract_atom("quat") all see it
------------------------------------------------------------------------- */

AtomVecPolyhedron::AtomVecPolyhedron(LAMMPS *lmp) : AtomVec(lmp)
{
  molecular = Atom::ATOMIC;
  mass_type = PER_TYPE;
  atom->torque_flag = atom->quat_flag = 1;

  // orientation reaches ghosts every step; torque comes back from them
  fields_grow = {"torque", "quat"};
  fields_copy = {"quat"};
  fields_comm = {"quat"};
  fields_comm_vel = {"quat"};
  fields_reverse = {"torque"};
  fields_border = {"quat"};
  fields_border_vel = {"quat"};
  fields_exchange = {"quat"};
  fields_restart = {"quat"};
  fields_create = {"quat"};
  fields_data_atom = {"id", "type", "x", "quat"};
  fields_data_vel = {"id", "v"};
}

/* ---------------------------------------------------------------------- */

AtomVecPolyhedron *AtomVecPolyhedron::require(LAMMPS *lmp, const std::string &who)
{
  auto avec = dynamic_cast<AtomVecPolyhedron *>(lmp->atom->style_match("polyhedron"));
  if (!avec) lmp->error->all(FLERR, "{} requires atom_style polyhedron", who);
  return avec;
}

/* ---------------------------------------------------------------------- */

AtomVecPolyhedron::~AtomVecPolyhedron() = default;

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
  std::string units;
  std::istringstream in(read_on_rank0(library, "shape file", &units));
  if (!units.empty() && units != update->unit_style)
    error->all(FLERR, "atom_style polyhedron: shape file {} is for units {}, but units are {}", library, units,
               update->unit_style);

  std::vector<PolyGeom::ConvexShape> library_shapes;
  try {
    library_shapes = PolyGeom::read_shape_library(in, library);
    for (const auto &name : names) {
      if (utils::strmatch(name, "\\.off$")) {
        std::istringstream off(read_on_rank0(name, "OFF file"));
        const std::string base = platform::path_basename(name);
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

/* ----------------------------------------------------------------------
   whole file as text, found as LAMMPS finds potential files (the name, then
   $LAMMPS_POTENTIALS): rank 0 reads it and every rank gets a copy, so all
   ranks parse the same text and fail, if they fail, together; units from
   the file's UNITS: tag when asked for
------------------------------------------------------------------------- */

static void broadcast(std::string &text, MPI_Comm world)
{
  long size = (long) text.size();
  MPI_Bcast(&size, 1, MPI_LONG, 0, world);
  text.resize(size);
  MPI_Bcast(text.data(), (int) size, MPI_CHAR, 0, world);
}

std::string AtomVecPolyhedron::read_on_rank0(const std::string &name, const char *what, std::string *units)
{
  std::string text, path;
  int readable = 0;
  if (comm->me == 0) {
    path = utils::get_potential_file_path(name);
    std::ifstream in(path, std::ios::binary);
    if (!path.empty() && in) {
      std::ostringstream buffer;
      buffer << in.rdbuf();
      text = buffer.str();
      readable = 1;
      if (units) *units = utils::get_potential_units(path, "polyhedron shape");
    }
  }
  MPI_Bcast(&readable, 1, MPI_INT, 0, world);
  if (!readable)
    error->all(FLERR, "atom_style polyhedron: cannot open {} {} (looked in the working folder and in $LAMMPS_POTENTIALS)",
               what, name);
  broadcast(text, world);
  if (units) broadcast(*units, world);
  return text;
}

/* ---------------------------------------------------------------------- */

void AtomVecPolyhedron::init()
{
  AtomVec::init();
  report_invalid_quaternions();
  if (domain->dimension != 3) error->all(FLERR, "atom_style polyhedron requires a 3d simulation (dimension 3)");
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
  double *q = atom->quat[ilocal];
  q[0] = 1.0;
  q[1] = q[2] = q[3] = 0.0;
}

/* ---------------------------------------------------------------------- */

void AtomVecPolyhedron::data_atom_post(int ilocal)
{
  check_quaternion(ilocal, "Atoms section of data file");
}

/* ---------------------------------------------------------------------- */

void AtomVecPolyhedron::unpack_restart_init(int ilocal)
{
  check_quaternion(ilocal, "restart file");
}

/* ----------------------------------------------------------------------
   |q| without overflow; 0 for a zero or non-finite quaternion
------------------------------------------------------------------------- */

static double quaternion_norm(const double *q)
{
  double largest = 0.0;
  for (int k = 0; k < 4; k++) largest = std::max(largest, std::abs(q[k]));
  if (!(largest > 0.0 && std::isfinite(largest))) return 0.0;
  double norm = 0.0;
  for (int k = 0; k < 4; k++) norm += (q[k] / largest) * (q[k] / largest);
  norm = largest * std::sqrt(norm);
  return std::isfinite(norm) ? norm : 0.0;
}

/* ----------------------------------------------------------------------
   normalize; a zero or non-finite quaternion is left for the next init()
   to raise: data and restart files reach this on the rank that owns the
   atom alone, and a per-rank error would never reach log.lammps
------------------------------------------------------------------------- */

void AtomVecPolyhedron::check_quaternion(int i, const char *where)
{
  double *q = atom->quat[i];
  const double norm = quaternion_norm(q);
  if (norm == 0.0) {
    if (invalid_source.empty()) invalid_source = where;
    return;
  }
  // already unit quaternions stay bit for bit, so write_data/read_data round trips are exact
  if (std::abs(norm - 1.0) > 4.0 * std::numeric_limits<double>::epsilon())
    for (int k = 0; k < 4; k++) q[k] /= norm;
}

/* ----------------------------------------------------------------------
   collective: an atom whose quaternion is still zero or non-finite (that
   of the lowest rank holding one) is an error every rank raises, so that
   log.lammps has it
------------------------------------------------------------------------- */

void AtomVecPolyhedron::report_invalid_quaternions()
{
  std::string mine;
  for (int i = 0; i < atom->nlocal && mine.empty(); i++)
    if (quaternion_norm(atom->quat[i]) == 0.0) {
      const double *q = atom->quat[i];
      mine = fmt::format("Invalid quaternion ({} {} {} {}) for atom {}{}: it must be finite and non-zero", q[0], q[1],
                         q[2], q[3], atom->tag[i], invalid_source.empty() ? "" : " in " + invalid_source);
    }
  invalid_source.clear();
  raise_first_error(error, world, mine, FLERR);
}
