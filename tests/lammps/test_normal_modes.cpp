// normal_modes: the spectrum of a relaxed compressed crystal (no negative mode, the 3 translations
// as its only zero modes, the stiffness part's null space at least the constraint deficit), the
// softest mode's eigenvalue against second differences of the energy alone, and clear errors.
#include "lammps_fixture.h"

#include "atom.h"
#include "pair_polyhedron_overlap.h"
#include "polyhedron_rotation.h"

#include <gmock/gmock.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

using ::testing::HasSubstr;

namespace {

// the number after "key": inside the object that follows "section": ("" for the top level)
double json_number(const std::string &json, const std::string &section, const std::string &key)
{
  const size_t from = section.empty() ? 0 : json.find("\"" + section + "\":");
  const size_t at = json.find("\"" + key + "\":", from);
  if (from == std::string::npos || at == std::string::npos) return NAN;
  return std::stod(json.substr(at + key.size() + 3));
}

struct Mode {
  double eigenvalue = 0.0;
  std::map<int, std::array<double, 6>> vector;    // by atom ID
};

// the first frame of a normal_modes dump
Mode first_dumped_mode(const std::string &file)
{
  std::ifstream in(file);
  std::string line;
  int atoms = 0;
  Mode mode;
  while (std::getline(in, line)) {
    if (line == "ITEM: NUMBER OF ATOMS") in >> atoms;
    if (line.rfind("ITEM: ATOMS", 0) == 0) {
      for (int n = 0; n < atoms; n++) {
        int id;
        std::array<double, 6> v;
        in >> id >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5] >> mode.eigenvalue;
        mode.vector[id] = v;
      }
      break;
    }
  }
  return mode;
}

}    // namespace

class NormalModes : public LammpsTest {
 protected:
  // 27 cubes at spacing 0.98 (every neighbour pair overlaps face to face), perturbed, relaxed
  void relaxed_crystal()
  {
    command("units lj");
    command("atom_style polyhedron " + library() + " cube");
    command("atom_modify map array");
    command(fmt::format("lattice sc {}", 1.0 / std::pow(0.98, 3)));
    command("region box block 0 3 0 3 0 3");
    command("create_box 1 box");
    command("create_atoms 1 box");
    command("displace_atoms all random 0.01 0.01 0.01 4321");
    command("orient_polyhedra all perturb 0.02 8765");
    command("pair_style polyhedron/overlap 2.0");
    command("pair_coeff * * 1.0");
    command("thermo_modify norm no");
    command("min_style polyhedron/newton");
    command("minimize 0 1e-12 100000 1000000");
  }

  // E with every particle moved by s times the mode (x += s v_x, q <- exp(s u / D) q)
  double energy_along(const Mode &mode, double s)
  {
    auto *pair = LAMMPS_NS::PairPolyhedronOverlap::require(lmp, "test");
    LAMMPS_NS::Atom *atom = lmp->atom;
    std::vector<std::array<double, 7>> saved(atom->nlocal);
    for (int i = 0; i < atom->nlocal; i++) {
      const auto &v = mode.vector.at((int) atom->tag[i]);
      for (int k = 0; k < 3; k++) saved[i][k] = atom->x[i][k];
      for (int k = 0; k < 4; k++) saved[i][3 + k] = atom->quat[i][k];
      for (int k = 0; k < 3; k++) atom->x[i][k] += s * v[k];
      const double d = pair->diameter(i);
      const PolyGeom::Quat q(atom->quat[i][0], atom->quat[i][1], atom->quat[i][2], atom->quat[i][3]);
      const PolyGeom::Quat turned =
          (PolyGeom::rotation_exp(PolyGeom::Vec3(v[3], v[4], v[5]) * (s / d)) * q).normalized();
      atom->quat[i][0] = turned.w();
      atom->quat[i][1] = turned.x();
      atom->quat[i][2] = turned.y();
      atom->quat[i][3] = turned.z();
    }
    const double e = energy();
    for (int i = 0; i < atom->nlocal; i++) {
      for (int k = 0; k < 3; k++) atom->x[i][k] = saved[i][k];
      for (int k = 0; k < 4; k++) atom->quat[i][k] = saved[i][3 + k];
    }
    return e;
  }
};

TEST_F(NormalModes, RelaxedCrystalIsStableWithTranslationsAsItsOnlyZeroModes)
{
  relaxed_crystal();
  command("normal_modes crystal dump 2");
  const std::string json = file_text("crystal.modes.json");
  ASSERT_FALSE(json.empty());
  EXPECT_EQ(json_number(json, "", "N"), 27);
  EXPECT_EQ(json_number(json, "", "rattlers"), 0);
  EXPECT_EQ(json_number(json, "hessian", "negative"), 0);
  EXPECT_EQ(json_number(json, "hessian", "nontrivial_zero"), 0);
  // K = sum of rank-one contact terms: its null space has at least 6 N - C dimensions
  const double deficit = json_number(json, "", "deficit");
  EXPECT_EQ(deficit, 6 * 27 - json_number(json, "", "backbone_contacts") - 3);
  EXPECT_GE(json_number(json, "stiffness", "nontrivial_zero"), deficit);

  // the three softest modes are rigid translations: every particle alike, centroids only
  std::ifstream csv("crystal.modes.csv");
  std::string line;
  std::getline(csv, line);
  for (int m = 0; m < 3; m++) {
    ASSERT_TRUE((bool) std::getline(csv, line));
    std::vector<std::string> f;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) f.push_back(cell);
    ASSERT_EQ(f.size(), 5u);
    EXPECT_EQ(f[0], "hessian");
    EXPECT_NEAR(std::stod(f[3]), 1.0, 1e-6) << line;    // participation
    EXPECT_NEAR(std::stod(f[4]), 1.0, 1e-6) << line;    // translational fraction
  }
}

TEST_F(NormalModes, SoftestModeMatchesSecondDifferencesOfTheEnergy)
{
  relaxed_crystal();
  command("normal_modes crystal dump 1");
  const Mode mode = first_dumped_mode("crystal.modes.dump");
  ASSERT_EQ(mode.vector.size(), 27u);
  ASSERT_GT(mode.eigenvalue, 0.0);
  const double e0 = energy();
  auto second_difference = [&](double s) {
    return (energy_along(mode, s) - 2.0 * e0 + energy_along(mode, -s)) / (s * s);
  };
  // Richardson: the O(s^2) truncation of a soft mode of this piecewise-polynomial energy is 0.2%
  // at s = 1e-4; rounding takes over below 1e-5
  const double curvature = (4.0 * second_difference(5e-5) - second_difference(1e-4)) / 3.0;
  EXPECT_NEAR(curvature, mode.eigenvalue, 1e-3 * mode.eigenvalue);
}

TEST_F(NormalModes, BadInputIsAClearError)
{
  relaxed_crystal();
  EXPECT_THAT(error_of("normal_modes"), HasSubstr("expected a file prefix"));
  EXPECT_THAT(error_of("normal_modes x zero 2"), HasSubstr("zero must be between 0 and 1"));
  EXPECT_THAT(error_of("normal_modes x dump -1"), HasSubstr("dump must be 0 or more"));
  EXPECT_THAT(error_of("normal_modes x sideways 1"), HasSubstr("unknown keyword sideways"));
  EXPECT_THAT(error_of("normal_modes x dump"), HasSubstr("needs a value"));
  command("change_box all boundary p p f");
  EXPECT_THAT(error_of("normal_modes x"), HasSubstr("must be periodic"));
}
