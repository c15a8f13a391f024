// Orientations are core LAMMPS's per-atom quat: the core commands that read or move quaternions
// (set, displace_atoms, fix move, compute property/atom, dump, the library interface) act on
// polyhedra, and rigid motions of the whole scene leave the overlap energy unchanged.
#include "lammps_fixture.h"

#include "compute.h"
#include "force.h"
#include "library.h"
#include "modify.h"
#include "pair.h"
#include "polyhedron_rotation.h"

#include <gmock/gmock.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

using ::testing::HasSubstr;
using LAMMPS_NS::Compute;

namespace {

using Quaternion = std::array<double, 4>;

// a cluster of overlapping tetrahedra in the middle of a large periodic box, so that rigid motions
// about the box centre keep every particle and contact away from the boundary
const int NATOMS = 12;

double norm(const double *q) { return std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]); }

}    // namespace

class CoreOrientation : public LammpsTest {
 protected:
  void overlapping_cluster()
  {
    command("units lj");
    command("atom_style polyhedron " + library() + " tetrahedron");
    command("atom_modify map array");
    command("region box block 0 20 0 20 0 20");
    command("create_box 1 box");
    command("region core block 8.5 11.5 8.5 11.5 8.5 11.5");
    command(fmt::format("create_atoms 1 random {} 4242 core", NATOMS));
    command("set group all quat/random 777");
    command("pair_style polyhedron/overlap 2.0");
    command("pair_coeff * * 1.0");
    command("thermo_modify norm no");
  }


  std::map<int, Quaternion> quaternions()
  {
    std::map<int, Quaternion> by_tag;
    for (int i = 0; i < lmp->atom->nlocal; i++)
      std::copy(lmp->atom->quat[i], lmp->atom->quat[i] + 4, by_tag[lmp->atom->tag[i]].begin());
    return by_tag;
  }
};

TEST_F(CoreOrientation, SetQuatRandomGivesUnitQuaternionsThatComputePropertyAtomReports)
{
  overlapping_cluster();
  command("compute q all property/atom quatw quati quatj quatk");
  command("run 0 post no");
  Compute *q = lmp->modify->get_compute_by_id("q");
  q->compute_peratom();
  double mean_abs_w = 0.0;
  for (int i = 0; i < lmp->atom->nlocal; i++) {
    EXPECT_NEAR(norm(lmp->atom->quat[i]), 1.0, 1e-14);
    for (int k = 0; k < 4; k++) EXPECT_EQ(q->array_atom[i][k], lmp->atom->quat[i][k]);
    mean_abs_w += std::abs(lmp->atom->quat[i][0]) / lmp->atom->nlocal;
  }
  // not the identity left by create_atoms
  EXPECT_LT(mean_abs_w, 0.95);
  command("set atom 1 quat 0 0 1 90");
  const double *q1 = lmp->atom->quat[lmp->atom->map(1)];
  EXPECT_NEAR(q1[0], std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(q1[3], std::sqrt(0.5), 1e-15);
}

TEST_F(CoreOrientation, DisplaceAtomsRotateTurnsOrientationsAndKeepsTheEnergy)
{
  overlapping_cluster();
  const double e0 = energy();
  ASSERT_GT(e0, 1e-6);
  const auto before = quaternions();
  command("displace_atoms all rotate 10 10 10 0.3 -0.5 0.8 37 units box");
  EXPECT_NEAR(energy(), e0, 1e-12 * e0);
  // each orientation is the rotation composed with the old one (space frame)
  const PolyGeom::Vec3 axis = PolyGeom::Vec3(0.3, -0.5, 0.8).normalized();
  const PolyGeom::Quat turn = PolyGeom::rotation_exp(37.0 * M_PI / 180.0 * axis);
  for (const auto &[tag, q] : quaternions()) {
    const auto &q0 = before.at(tag);
    const PolyGeom::Quat expected = turn * PolyGeom::Quat(q0[0], q0[1], q0[2], q0[3]);
    EXPECT_NEAR(q[0], expected.w(), 1e-14) << "atom " << tag;
    EXPECT_NEAR(q[1], expected.x(), 1e-14) << "atom " << tag;
    EXPECT_NEAR(q[2], expected.y(), 1e-14) << "atom " << tag;
    EXPECT_NEAR(q[3], expected.z(), 1e-14) << "atom " << tag;
  }
  // a rotation of the centroids alone would change the overlaps: the check above has teeth
  command("set group all quat 1 0 0 0");
  EXPECT_GT(std::abs(energy() - e0), 1e-3 * e0);
}

TEST_F(CoreOrientation, FixMoveRotateCarriesOrientationsAlong)
{
  overlapping_cluster();
  const double e0 = energy();
  command("timestep 1");
  command("fix spin all move rotate 10 10 10 1 1 0 100");
  command("run 30 post no");
  EXPECT_NEAR(lmp->force->pair->eng_vdwl, e0, 1e-11 * e0);
  for (const auto &entry : quaternions()) EXPECT_NEAR(norm(entry.second.data()), 1.0, 1e-13);
}

TEST_F(CoreOrientation, LibraryInterfaceExtractsTheQuaternionArray)
{
  overlapping_cluster();
  EXPECT_EQ(lammps_extract_atom_datatype(lmp, "quat"), LAMMPS_DOUBLE_2D);
  auto q = static_cast<double **>(lammps_extract_atom(lmp, "quat"));
  ASSERT_EQ(q, lmp->atom->quat);
  EXPECT_NEAR(norm(q[0]), 1.0, 1e-14);
}

TEST_F(CoreOrientation, DumpNamesOrientationColumnsTheWayOvitoMapsThem)
{
  overlapping_cluster();
  command("compute q all property/atom quatw quati quatj quatk");
  command("variable one atom 1.0");
  command("dump snap all custom 1 snap.dump id type x y z c_q[1] c_q[2] c_q[3] c_q[4] v_one");
  command("dump_modify snap sort id colname c_q[1] quatw colname c_q[2] quati colname c_q[3] quatj "
          "colname c_q[4] quatk colname v_one radius format float %.17g");
  command("run 0 post no");
  command("undump snap");
  std::ifstream in("snap.dump");
  std::string line, header;
  while (std::getline(in, line) && line.rfind("ITEM: ATOMS", 0) != 0) {}
  EXPECT_EQ(line, "ITEM: ATOMS id type x y z quatw quati quatj quatk radius");
  int tag, type;
  double x, y, z, q[4], radius;
  ASSERT_TRUE(in >> tag >> type >> x >> y >> z >> q[0] >> q[1] >> q[2] >> q[3] >> radius);
  const double *stored = lmp->atom->quat[lmp->atom->map(tag)];
  for (int k = 0; k < 4; k++) EXPECT_EQ(q[k], stored[k]);
  EXPECT_EQ(radius, 1.0);
}

TEST_F(CoreOrientation, ReadRestartRefusesAZeroQuaternion)
{
  overlapping_cluster();
  lmp->atom->quat[0][0] = lmp->atom->quat[0][1] = lmp->atom->quat[0][2] = lmp->atom->quat[0][3] = 0.0;
  // the check is collective, at the next initialization: write_restart's own stops it
  EXPECT_THAT(error_of("write_restart zero.restart"), HasSubstr("Invalid quaternion (0 0 0 0)"));
  command("write_restart zero.restart noinit");
  start();
  command("read_restart zero.restart");
  EXPECT_THAT(error_of("run 0"), HasSubstr("Invalid quaternion (0 0 0 0) for atom 1 in restart file"));
}

TEST_F(CoreOrientation, TwoDimensionalSimulationsAreRefused)
{
  command("units lj");
  command("dimension 2");
  command("atom_style polyhedron " + library() + " cube");
  command("region box block 0 5 0 5 -0.5 0.5");
  command("create_box 1 box");
  EXPECT_THAT(error_of("run 0"), HasSubstr("requires a 3d simulation"));
}
