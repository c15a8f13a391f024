// atom_style polyhedron: shapes, data and restart round trips, bad input, phi, orientation tools.
#include "lammps_fixture.h"

#include "compute.h"
#include "modify.h"

#include <gmock/gmock.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

using ::testing::HasSubstr;

namespace {

const char *DATA_HEAD = "LAMMPS data file for POLYHEDRON tests\n\n3 atoms\n2 atom types\n\n"
                        "0 6 xlo xhi\n0 6 ylo yhi\n0 6 zlo zhi\n\nAtoms # polyhedron\n\n";

std::string write_file(const std::string &name, const std::string &text)
{
  std::ofstream(name) << text;
  return name;
}

std::string data_with(const std::string &atoms) { return write_file("test_polyhedron.data", DATA_HEAD + atoms); }

const char *GOOD_ATOMS = "1 1 1.0 1.0 1.0 2.0 0.0 0.0 0.0\n"
                         "2 2 3.0 3.0 3.0 1.0 1.0 1.0 1.0\n"
                         "3 1 5.5 0.5 2.0 0.3 -0.2 0.9 0.1\n";

}    // namespace

class AtomStylePolyhedron : public LammpsTest {
 protected:
  void setup_two_types()
  {
    command("units lj");
    command("atom_style polyhedron " + library() + " cube tetrahedron");
  }

  std::vector<double> quaternion(int tag)
  {
    int i = 0;
    while (lmp->atom->tag[i] != tag) ++i;
    return {lmp->atom->quat[i][0], lmp->atom->quat[i][1], lmp->atom->quat[i][2], lmp->atom->quat[i][3]};
  }
};

TEST_F(AtomStylePolyhedron, ShapesPerTypeFromTheLibrary)
{
  setup_two_types();
  command("read_data " + data_with(GOOD_ATOMS));
  ASSERT_NE(avec(), nullptr);
  EXPECT_EQ(avec()->shape(1).name, "cube");
  EXPECT_EQ(avec()->shape(2).name, "tetrahedron");
  EXPECT_NEAR(avec()->shape(2).sphericity, 0.671, 5e-4);
  // unset masses default to the particle volume
  EXPECT_DOUBLE_EQ(lmp->atom->mass[1], 1.0);
}

TEST_F(AtomStylePolyhedron, QuaternionsAreNormalizedOnRead)
{
  setup_two_types();
  command("read_data " + data_with(GOOD_ATOMS));
  EXPECT_EQ(quaternion(1), (std::vector<double>{1, 0, 0, 0}));
  for (double c : quaternion(2)) EXPECT_DOUBLE_EQ(c, 0.5);
  const auto q3 = quaternion(3);
  EXPECT_NEAR(q3[0] * q3[0] + q3[1] * q3[1] + q3[2] * q3[2] + q3[3] * q3[3], 1.0, 1e-15);
}

TEST_F(AtomStylePolyhedron, WriteDataReadDataRoundTripIsExact)
{
  setup_two_types();
  command("read_data " + data_with(GOOD_ATOMS));
  const auto before = quaternion(3);
  command("write_data test_roundtrip.data");
  start();
  setup_two_types();
  command("read_data test_roundtrip.data");
  EXPECT_EQ(quaternion(3), before);
  EXPECT_EQ(lmp->atom->natoms, 3);
}

TEST_F(AtomStylePolyhedron, RestartRoundTripKeepsShapesAndOrientations)
{
  setup_two_types();
  command("read_data " + data_with(GOOD_ATOMS));
  const auto before = quaternion(3);
  command("write_restart test_polyhedron.restart");
  start();
  command("read_restart test_polyhedron.restart");
  ASSERT_NE(avec(), nullptr);
  EXPECT_EQ(avec()->shape(2).name, "tetrahedron");
  EXPECT_EQ(quaternion(3), before);
}

TEST_F(AtomStylePolyhedron, BadQuaternionsAreErrorsNamingTheAtom)
{
  setup_two_types();
  // raised collectively by the next command that initializes the system (here write_data), on
  // every rank, so that log.lammps has it whichever rank read the atom
  command("read_data " + data_with("1 1 1 1 1 1 0 0 0\n2 2 3 3 3 0 0 0 0\n3 1 5 1 2 1 0 0 0\n"));
  EXPECT_THAT(error_of("write_data checked.data"),
              HasSubstr("Invalid quaternion (0 0 0 0) for atom 2 in Atoms section of data file"));
  // set right before that, it is no error
  command("set atom 2 quat 0 0 1 0");
  EXPECT_EQ(error_of("write_data checked.data"), "");
  start();
  setup_two_types();
  EXPECT_THAT(error_of("read_data " + data_with("1 1 1 1 1 1 0 0 0\n2 2 3 3 3 1 0 0 0\n3 1 5 1 2 nan 0 0 0\n")),
              HasSubstr("instead of 'nan'"));
  // huge but finite components are fine: the norm is taken without overflow
  start();
  setup_two_types();
  command("read_data " + data_with("1 1 1 1 1 1e300 0 0 1e300\n2 2 3 3 3 1 0 0 0\n3 1 5 1 2 1 0 0 0\n"));
  EXPECT_DOUBLE_EQ(quaternion(1)[0], std::sqrt(0.5));
}

TEST_F(AtomStylePolyhedron, BadStyleArgumentsAreClearErrors)
{
  command("units lj");
  EXPECT_THAT(error_of("atom_style polyhedron " + library()), HasSubstr("one shape name per atom type"));
  EXPECT_THAT(error_of("atom_style polyhedron " + library() + " rhombicuboctahedron"),
              HasSubstr("shape rhombicuboctahedron is not in file"));
  EXPECT_THAT(error_of("atom_style polyhedron no_such_file.poly cube"), HasSubstr("cannot open shape file no_such_file.poly"));
  write_file("broken.poly", "shape wedge\nvertices 4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\nfaces 4\n3 0 1 2\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  EXPECT_THAT(error_of("atom_style polyhedron broken.poly wedge"), HasSubstr("file 'broken.poly' shape 'wedge'"));
  write_file("cube.off", "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                         "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n");
  EXPECT_EQ(error_of("atom_style polyhedron " + library() + " tetrahedron cube.off"), "");
  EXPECT_EQ(avec()->shape(2).name, "cube");
  EXPECT_NEAR(avec()->shape(2).volume, 1.0, 1e-15);
  command("region box block 0 5 0 5 0 5");
  EXPECT_THAT(error_of("create_box 3 box"), HasSubstr("lists 2 shapes, but there are 3 atom types"));
}

TEST_F(AtomStylePolyhedron, SecondAtomStyleCommandIsSafe)
{
  setup_two_types();
  command("atom_style polyhedron " + library() + " octahedron icosahedron");
  command("read_data " + data_with(GOOD_ATOMS));
  EXPECT_EQ(avec()->shape(1).name, "octahedron");
  for (double c : quaternion(2)) EXPECT_DOUBLE_EQ(c, 0.5);
  start();
  setup_two_types();
  command("atom_style atomic");
  command("atom_style polyhedron " + library() + " cube cube");
  command("read_data " + data_with(GOOD_ATOMS));
  EXPECT_DOUBLE_EQ(quaternion(2)[3], 0.5);
}

TEST_F(AtomStylePolyhedron, VolumeFractionAndRandomOrientations)
{
  command("units lj");
  command("atom_style polyhedron " + library() + " dodecahedron");
  command("region box block 0 10 0 10 0 10");
  command("create_box 1 box");
  command("create_atoms 1 random 50 1234 NULL");
  command("orient_polyhedra all random 99");
  command("compute phi all polyhedron/phi");
  command("run 0");
  auto phi = lmp->modify->get_compute_by_id("phi");
  EXPECT_NEAR(phi->compute_scalar(), 50.0 / 1000.0, 1e-15);
  // orientations are unit quaternions, spread over the sphere (mean of w near zero)
  double mean_w = 0.0;
  for (int i = 0; i < lmp->atom->nlocal; i++) {
    const double *q = lmp->atom->quat[i];
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-14);
    mean_w += q[0] / lmp->atom->nlocal;
  }
  EXPECT_LT(std::abs(mean_w), 0.2);
  EXPECT_THAT(error_of("orient_polyhedra all random 0"), HasSubstr("positive integer"));
  EXPECT_THAT(error_of("orient_polyhedra all quat 0 0 0 0"), HasSubstr("non-zero"));
  EXPECT_THAT(error_of("orient_polyhedra nogroup random 5"), HasSubstr("could not find group ID nogroup"));
  command("orient_polyhedra all quat 0 0 0 2");
  EXPECT_DOUBLE_EQ(lmp->atom->quat[0][3], 1.0);
}

TEST_F(AtomStylePolyhedron, WriteShapesExportsObjMeshes)
{
  setup_two_types();
  command("read_data " + data_with(GOOD_ATOMS));
  command("write_shapes test_mesh");
  std::ifstream in("test_mesh.2.tetrahedron.obj");
  ASSERT_TRUE(in.good());
  int vertices = 0, faces = 0;
  for (std::string line; std::getline(in, line);) {
    vertices += line.rfind("v ", 0) == 0;
    faces += line.rfind("f ", 0) == 0;
  }
  EXPECT_EQ(vertices, 4);
  EXPECT_EQ(faces, 4);
}

TEST_F(AtomStylePolyhedron, ShapeFilesAreFoundThroughLammpsPotentials)
{
  command("units lj");
  EXPECT_THAT(error_of("atom_style polyhedron platonic.poly cube"), HasSubstr("$LAMMPS_POTENTIALS"));
  setenv("LAMMPS_POTENTIALS", POLYHEDRON_POTENTIALS_DIR, 1);
  start();
  command("units lj");
  const std::string error = error_of("atom_style polyhedron platonic.poly cube");
  unsetenv("LAMMPS_POTENTIALS");
  EXPECT_EQ(error, "");
  ASSERT_NE(avec(), nullptr);
  EXPECT_EQ(avec()->shape(1).name, "cube");
}
