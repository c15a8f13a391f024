// pair_style polyhedron/overlap: forces and torques against finite differences of LAMMPS
// energies, relaxations with known answers, CG monotonicity, newton on/off, restart, virial.
#include "lammps_fixture.h"

#include "compute.h"
#include "domain.h"
#include "force.h"
#include "modify.h"
#include "pair.h"
#include "pair_polyhedron_overlap.h"
#include "polyhedron_overlap.h"
#include "polyhedron_rotation.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <gmock/gmock.h>

#include <cmath>
#include <fstream>
#include <map>

using ::testing::HasSubstr;
using LAMMPS_NS::Compute;
using PolyGeom::Vec3;

namespace {

const char *NAMES[] = {"tetrahedron", "cube", "octahedron", "dodecahedron", "icosahedron"};

struct Snapshot {
  std::map<int, std::array<double, 6>> ft;    // by tag: force and torque
  double energy;
};

}    // namespace

class PairPolyhedronOverlap : public LammpsTest {
 protected:
  // N random overlapping particles in a small periodic box, so that many pairs cross the boundary
  void random_overlapping(const std::string &shape, int n, double phi, const std::string &newton = "on",
                          const std::string &pair_options = "")
  {
    command("units lj");
    command("newton " + newton);
    command("atom_style polyhedron " + library() + " " + shape);
    command("atom_modify map array");
    const double side = std::cbrt(n / phi);
    command(fmt::format("region box block 0 {0} 0 {0} 0 {0}", side));
    command("create_box 1 box");
    command(fmt::format("create_atoms 1 random {} 7771 NULL", n));
    command("orient_polyhedra all random 3151");
    command("pair_style polyhedron/overlap 2.0" + pair_options);
    command("pair_coeff * * 1.0");
    command("thermo_modify norm no");
    command("min_modify line forcezero");
  }


  Snapshot snapshot()
  {
    Snapshot s;
    s.energy = energy();
    for (int i = 0; i < lmp->atom->nlocal; i++) {
      auto &row = s.ft[lmp->atom->tag[i]];
      for (int k = 0; k < 3; k++) {
        row[k] = lmp->atom->f[i][k];
        row[3 + k] = lmp->atom->torque[i][k];
      }
    }
    return s;
  }

  double *quat_of(int tag) { return lmp->atom->quat[lmp->atom->map(tag)]; }

  void rotate_atom(int tag, const Vec3 &rotation)
  {
    double *q = quat_of(tag);
    const PolyGeom::Quat r = PolyGeom::rotation_exp(rotation) * PolyGeom::Quat(q[0], q[1], q[2], q[3]);
    q[0] = r.w();
    q[1] = r.x();
    q[2] = r.y();
    q[3] = r.z();
  }

  Compute *compute(const std::string &id) { return lmp->modify->get_compute_by_id(id); }

  void separate_two_cubes(const std::string &style);
};

TEST_F(PairPolyhedronOverlap, ForcesAndTorquesMatchFiniteDifferencesForEveryPlatonicSolid)
{
  for (const char *shape : NAMES) {
    SCOPED_TRACE(shape);
    start();
    random_overlapping(shape, 20, 0.45);
    const Snapshot s = snapshot();
    ASSERT_GT(s.energy, 1e-6);
    const double h = 1e-6;
    double fscale = 0.0;
    for (const auto &entry : s.ft)
      for (double c : entry.second) fscale = std::max(fscale, std::abs(c));
    for (int tag = 1; tag <= 20; tag += 3) {
      for (int k = 0; k < 3; k++) {
        double *x = lmp->atom->x[lmp->atom->map(tag)];
        const double x0 = x[k];
        x[k] = x0 + h;
        const double ep = energy();
        x = lmp->atom->x[lmp->atom->map(tag)];
        x[k] = x0 - h;
        const double em = energy();
        lmp->atom->x[lmp->atom->map(tag)][k] = x0;
        EXPECT_NEAR(-(ep - em) / (2 * h), s.ft.at(tag)[k], 1e-6 * fscale) << "force, atom " << tag << " dim " << k;

        double saved[4];
        std::copy(quat_of(tag), quat_of(tag) + 4, saved);
        rotate_atom(tag, h * Vec3::Unit(k));
        const double rp = energy();
        std::copy(saved, saved + 4, quat_of(tag));
        rotate_atom(tag, -h * Vec3::Unit(k));
        const double rm = energy();
        std::copy(saved, saved + 4, quat_of(tag));
        EXPECT_NEAR(-(rp - rm) / (2 * h), s.ft.at(tag)[3 + k], 1e-6 * fscale) << "torque, atom " << tag << " axis " << k;
      }
    }
  }
}

TEST_F(PairPolyhedronOverlap, NewtonOnAndOffAgree)
{
  random_overlapping("octahedron", 20, 0.45, "on");
  const Snapshot on = snapshot();
  start();
  random_overlapping("octahedron", 20, 0.45, "off");
  const Snapshot off = snapshot();
  EXPECT_NEAR(on.energy, off.energy, 1e-13 * on.energy);
  for (const auto &entry : on.ft)
    for (int k = 0; k < 6; k++) EXPECT_NEAR(entry.second[k], off.ft.at(entry.first)[k], 1e-12);
}

// Reproducible sums change how terms are added, not what they are: the same energy, forces, torques
// and virial as the plain sums to rounding; newton_pair on is refused; a restart keeps the setting.
// (That they are the same bits on any rank count is the ctest ReproducibleSums.BitwiseOnAnyRankCount.)
TEST_F(PairPolyhedronOverlap, ReproducibleSumsAgreeWithPlainOnes)
{
  const auto virial_xx = [this]() {
    command("compute virial all pressure NULL virial");
    command("run 0 post no");
    compute("virial")->compute_vector();
    return compute("virial")->vector[0];
  };
  random_overlapping("octahedron", 20, 0.45, "off");
  const Snapshot plain = snapshot();
  const double plain_virial = virial_xx();
  start();
  random_overlapping("octahedron", 20, 0.45, "off", " reproducible yes");
  const Snapshot exact = snapshot();
  EXPECT_NEAR(exact.energy, plain.energy, 1e-13 * plain.energy);
  for (const auto &entry : plain.ft)
    for (int k = 0; k < 6; k++) EXPECT_NEAR(entry.second[k], exact.ft.at(entry.first)[k], 1e-12);
  EXPECT_NEAR(virial_xx(), plain_virial, 1e-12 * std::abs(plain_virial));

  command("write_restart exact.restart");
  start();
  command("newton off");
  command("read_restart exact.restart");
  auto *pair = dynamic_cast<LAMMPS_NS::PairPolyhedronOverlap *>(lmp->force->pair);
  ASSERT_NE(pair, nullptr);
  EXPECT_TRUE(pair->reproducible());
  EXPECT_TRUE(pair->rotates());
  EXPECT_EQ(energy(), exact.energy);

  start();
  random_overlapping("octahedron", 20, 0.45, "on", " reproducible yes");
  EXPECT_THAT(error_of("run 0"), HasSubstr("reproducible yes needs 'newton off'"));
}

TEST_F(PairPolyhedronOverlap, VirialIsTheStrainDerivativeOfTheEnergy)
{
  random_overlapping("cube", 20, 0.45);
  command("compute virial all pressure NULL virial");
  command("thermo_style custom step pe c_virial[1]");
  command("run 0 post no");
  const double volume = lmp->domain->xprd * lmp->domain->yprd * lmp->domain->zprd;
  compute("virial")->compute_vector();
  const double wxx = compute("virial")->vector[0] * volume;
  const double eps = 1e-7;
  command(fmt::format("change_box all x scale {} remap", 1 + eps));
  const double ep = energy();
  command(fmt::format("change_box all x scale {} remap", (1 - eps) / (1 + eps)));
  const double em = energy();
  EXPECT_NEAR(-(ep - em) / (2 * eps), wxx, 1e-6 * std::abs(wxx));
}

TEST_F(PairPolyhedronOverlap, TheTwoParticleSceneGivesTheOverlapVolume)
{
  const std::string dir = std::string(POLYHEDRON_SOURCE_DIR) + "/examples/two/";
  command("units lj");
  command("atom_style polyhedron " + library() + " cube tetrahedron");
  command("boundary p p p");
  command("read_data " + dir + "two.data");
  command("pair_style polyhedron/overlap 1.0");
  command("pair_coeff * * 1.0");
  const double r = avec()->shape(2).circumradius;
  EXPECT_NEAR(energy(), std::pow(0.1 / (4 * r / 3), 3), 1e-16);
}

TEST_F(PairPolyhedronOverlap, TwoOverlappingCubesSeparate)
{
  for (const char *style : {"cg", "sd"}) {
    SCOPED_TRACE(style);
    start();
    separate_two_cubes(style);
  }
}

void PairPolyhedronOverlap::separate_two_cubes(const std::string &style)
{
  command("units lj");
  command("atom_style polyhedron " + library() + " cube");
  command("region box block -4 4 -4 4 -4 4");
  command("create_box 1 box");
  command("create_atoms 1 single 0 0 0");
  command("create_atoms 1 single 0.8 0.3 0.1");
  command("orient_polyhedra all quat 1 0 0 0");
  command("set atom 2 x 0.8");
  command("pair_style polyhedron/overlap");
  command("pair_coeff * * 1.0");
  command("min_style " + style);
  command("min_modify line forcezero");
  EXPECT_GT(energy(), 1e-3);
  command("minimize 0 0 1000 10000");
  EXPECT_LT(lmp->force->pair->eng_vdwl, 1e-14);
}

TEST_F(PairPolyhedronOverlap, ARotatedCubeBetweenAlignedNeighboursRotatesBack)
{
  command("units lj");
  command("atom_style polyhedron " + library() + " cube");
  command("atom_modify map array");
  command("region box block -4 4 -4 4 -4 4");
  command("create_box 1 box");
  command("create_atoms 1 single -1 0 0");
  command("create_atoms 1 single 0 0 0");
  command("create_atoms 1 single 1 0 0");
  command(fmt::format("set atom 2 x 0"));
  command("group middle id 2");
  command(fmt::format("orient_polyhedra middle quat {} 0 0 {}", std::cos(0.05), std::sin(0.05)));
  command("pair_style polyhedron/overlap");
  command("pair_coeff * * 1.0");
  command("fix frozen all setforce 0 0 0");
  command("min_style cg");
  command("min_modify line forcezero");
  EXPECT_GT(energy(), 1e-8);
  command("minimize 0 0 2000 20000");
  EXPECT_LT(lmp->force->pair->eng_vdwl, 1e-14);
  // the remaining rotation is a symmetry of the cube or nothing: the faces align again
  const double *q = quat_of(2);
  const double angle = 2 * std::atan2(std::abs(q[3]), std::abs(q[0]));
  EXPECT_LT(std::min(angle, std::abs(angle - M_PI / 2)), 1e-4);
}

TEST_F(PairPolyhedronOverlap, FrozenRotationsLeaveOrientationsAndSkipTorques)
{
  random_overlapping("tetrahedron", 20, 0.45);
  command("pair_style polyhedron/overlap 2.0 rotate no");
  command("pair_coeff * * 1.0");
  std::vector<double> before(quat_of(7), quat_of(7) + 4);
  command("minimize 0 0 50 500");
  EXPECT_EQ(std::vector<double>(quat_of(7), quat_of(7) + 4), before);
  for (int i = 0; i < lmp->atom->nlocal; i++)
    for (int k = 0; k < 3; k++) EXPECT_EQ(lmp->atom->torque[i][k], 0.0);
}

TEST_F(PairPolyhedronOverlap, EnergyNeverIncreasesAlongCG)
{
  random_overlapping("icosahedron", 20, 0.5);
  command("thermo 1");
  command("thermo_style custom step pe");
  command("thermo_modify format float %.17g");
  command("log cg.log");
  command("minimize 0 0 200 2000");
  command("log none");
  std::ifstream in("cg.log");
  std::vector<double> e;
  bool table = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("Step", 0) == 0 || line.find(" Step ") != std::string::npos) table = true;
    else if (line.rfind("Loop time", 0) == 0) table = false;
    else if (table) {
      std::istringstream words(line);
      int step;
      double pe;
      if (words >> step >> pe) e.push_back(pe);
    }
  }
  ASSERT_GT(e.size(), 20u);
  for (std::size_t k = 1; k < e.size(); k++) EXPECT_LE(e[k], e[k - 1] * (1 + 1e-14)) << "iteration " << k;
  EXPECT_LT(e.back(), 0.5 * e.front());
}

TEST_F(PairPolyhedronOverlap, RestartMidMinimizationContinuesIdentically)
{
  random_overlapping("dodecahedron", 20, 0.5);
  command("minimize 0 0 20 200");
  command("write_restart mid.restart");
  command("minimize 0 0 20 200");
  const Snapshot uninterrupted = snapshot();
  start();
  command("read_restart mid.restart");
  command("min_modify line forcezero");    // minimizer settings are not part of a restart file
  command("minimize 0 0 20 200");
  const Snapshot resumed = snapshot();
  // atom order (and so summation order) may differ after read_restart: agree to round-off
  EXPECT_NEAR(resumed.energy, uninterrupted.energy, 1e-10 * uninterrupted.energy);
}

TEST_F(PairPolyhedronOverlap, ContactComputesAndTorqueInclusiveFnorm)
{
  random_overlapping("cube", 20, 0.45);
  command("compute contacts all polyhedron/contacts");
  command("compute list all polyhedron/contact/local");
  command("compute fn all polyhedron/fnorm");
  command("run 0 post no");
  Compute *stats = compute("contacts"), *list = compute("list");
  stats->compute_vector();
  const double z = stats->vector[0];
  EXPECT_GT(z, 0.0);
  EXPECT_NEAR(z, stats->vector[1] + stats->vector[2] + stats->vector[3] + stats->vector[4] + stats->vector[5], 1e-12);
  double f2 = 0.0;
  for (int i = 0; i < lmp->atom->nlocal; i++)
    for (int k = 0; k < 3; k++) f2 += lmp->atom->f[i][k] * lmp->atom->f[i][k];
  EXPECT_GT(compute("fn")->compute_scalar(), std::sqrt(f2));    // torques add to it
  list->compute_local();
  EXPECT_DOUBLE_EQ(2.0 * list->size_local_rows / 20.0, z);
  for (int r = 0; r < list->size_local_rows; r++) {
    EXPECT_GT(list->array_local[r][2], 0.0);
    EXPECT_NEAR(list->array_local[r][3] * list->array_local[r][8], list->array_local[r][2], 1e-14);
  }
}

TEST_F(PairPolyhedronOverlap, RattlersArePrunedOneAfterAnother)
{
  // a compressed simple-cubic crystal (spacing 0.98: faces, edges and corners of all 26 neighbours
  // overlap) and, in another box, a plus: a cube with 4 arms in a plane, each arm touching the
  // centre and its 2 neighbouring arms (edge to edge). The arms (3 contacts) are rattlers; without
  // them the centre (4 contacts) has none left, so it is one too.
  command("units lj");
  command("atom_style polyhedron " + library() + " cube");
  command(fmt::format("lattice sc {}", 1.0 / std::pow(0.98, 3)));
  command("region box block 0 3 0 3 0 3");
  command("create_box 1 box");
  command("create_atoms 1 box");
  command("pair_style polyhedron/overlap 2.0");
  command("pair_coeff * * 1.0");
  command("compute contacts all polyhedron/contacts");
  command("run 0 post no");
  Compute *stats = compute("contacts");
  stats->compute_vector();
  EXPECT_NEAR(stats->vector[0], 26.0, 1e-12);
  EXPECT_NEAR(stats->vector[9], 26.0, 1e-12);
  EXPECT_EQ(stats->vector[10], 0.0);

  start();
  command("units lj");
  command("atom_style polyhedron " + library() + " cube");
  command("region box block -5 5 -5 5 -5 5");
  command("create_box 1 box");
  command("create_atoms 1 single 0 0 0");
  for (const char *arm : {"0.98 0 0", "-0.98 0 0", "0 0.98 0", "0 -0.98 0"})
    command(std::string("create_atoms 1 single ") + arm);
  command("pair_style polyhedron/overlap 2.0");
  command("pair_coeff * * 1.0");
  command("compute contacts all polyhedron/contacts");
  command("run 0 post no");
  stats = compute("contacts");
  stats->compute_vector();
  EXPECT_NEAR(stats->vector[0], 16.0 / 5.0, 1e-12);
  EXPECT_EQ(stats->vector[9], 0.0);
  EXPECT_EQ(stats->vector[10], 5.0);
}

TEST_F(PairPolyhedronOverlap, BadArgumentsAreClearErrors)
{
  command("units lj");
  command("atom_style polyhedron " + library() + " cube");
  command("region box block 0 5 0 5 0 5");
  command("create_box 1 box");
  EXPECT_THAT(error_of("pair_style polyhedron/overlap -1"), HasSubstr("exponent m must be > 0"));
  EXPECT_THAT(error_of("pair_style polyhedron/overlap 2 rotate maybe"), HasSubstr("rotate takes yes or no"));
  EXPECT_THAT(error_of("pair_style polyhedron/overlap 2 spin yes"), HasSubstr("unknown keyword spin"));
  EXPECT_THAT(error_of("pair_style polyhedron/overlap 2 reproducible maybe"), HasSubstr("boolean"));
  command("pair_style polyhedron/overlap");
  EXPECT_THAT(error_of("pair_coeff * * 0"), HasSubstr("modulus Y must be > 0"));
  command("pair_coeff * * 1");
  EXPECT_THAT(error_of("min_style fire"), HasSubstr(""));
  start();
  command("units lj");
  command("region box block 0 5 0 5 0 5");
  command("create_box 1 box");
  command("create_atoms 1 single 1 1 1");
  command("mass * 1");
  command("pair_style polyhedron/overlap");
  command("pair_coeff * * 1");
  EXPECT_THAT(error_of("run 0"), HasSubstr("requires atom_style polyhedron"));
}

TEST_F(PairPolyhedronOverlap, MixingFollowsPairModifyMix)
{
  command("units lj");
  command("atom_style polyhedron " + library() + " cube cube");
  command("region box block 0 5 0 5 0 5");
  command("create_box 2 box");
  command("create_atoms 1 single 1 1 1");
  command("pair_style polyhedron/overlap");
  command("pair_coeff 1 1 1.0");
  command("pair_coeff 2 2 4.0");
  command("run 0 post no");
  auto modulus = [&]() {
    lmp->force->pair->init_one(1, 2);
    int dim = 0;
    auto y = static_cast<double **>(lmp->force->pair->extract("modulus", dim));
    return y ? y[1][2] : -1.0;
  };
  EXPECT_DOUBLE_EQ(modulus(), 2.0);    // geometric by default
  command("pair_modify mix arithmetic");
  command("run 0 post no");
  EXPECT_DOUBLE_EQ(modulus(), 2.5);
  command("pair_modify mix sixthpower");
  EXPECT_THAT(error_of("run 0 post no"), HasSubstr("mix sixthpower has no meaning"));
}

TEST_F(PairPolyhedronOverlap, ASkinFarLargerThanTheParticlesIsRefusedBeforeItFillsMemory)
{
  // cubes of side 1e-3 at phi = 0.05 with LAMMPS's default lj skin of 0.3: millions of neighbors each
  std::ofstream("small_cube.off") << "OFF\n8 6 0\n0 0 0\n1e-3 0 0\n1e-3 1e-3 0\n0 1e-3 0\n0 0 1e-3\n1e-3 0 1e-3\n"
                                     "1e-3 1e-3 1e-3\n0 1e-3 1e-3\n4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n"
                                     "4 2 3 7 6\n4 3 0 4 7\n";
  command("units lj");
  command("atom_style polyhedron " + library() + " small_cube.off");
  const double side = std::cbrt(20 * 1e-9 / 0.05);
  command(fmt::format("region box block 0 {0} 0 {0} 0 {0}", side));
  command("create_box 1 box");
  command("create_atoms 1 random 20 5 NULL");
  command("pair_style polyhedron/overlap");
  command("pair_coeff * * 1");
  EXPECT_THAT(error_of("run 0 post no"), HasSubstr("choose a skin near the particle size"));
  command("neighbor 2e-4 bin");
  EXPECT_EQ(error_of("run 0 post no"), "");
}

TEST_F(PairPolyhedronOverlap, ARunWithoutAnOrientationIntegratorWarns)
{
  random_overlapping("cube", 8, 0.3);
  command("log warn.log");
  command("fix 1 all nve");
  command("run 1 post no");
  command("unfix 1");
  command("fix 2 all move linear 0 0 0");
  command("run 1 post no");
  command("log none");
  std::ifstream in("warn.log");
  int warnings = 0;
  for (std::string line; std::getline(in, line);) warnings += line.find("no fix of this run integrates") != std::string::npos;
  EXPECT_EQ(warnings, 1);    // fix nve warns, fix move (which prescribes orientations) does not
}

TEST_F(PairPolyhedronOverlap, MultiNeighborListsGiveTheSameForcesToAMixtureOfSizeRatio10)
{
  // cubes of side 1 and 0.1. The lists hold each type pair out to its own cutoff (the sum of the
  // circumradii) either way; `neighbor multi` also bins by size, so the small particles' searches
  // do not cover the big pairs' range. Same pairs, same forces.
  std::ofstream("tenth_cube.off") << "OFF\n8 6 0\n-0.05 -0.05 -0.05\n0.05 -0.05 -0.05\n0.05 0.05 -0.05\n"
                                       "-0.05 0.05 -0.05\n-0.05 -0.05 0.05\n0.05 -0.05 0.05\n0.05 0.05 0.05\n"
                                       "-0.05 0.05 0.05\n4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
  std::map<std::string, Snapshot> result;
  std::map<std::string, long> neighbours;
  for (const std::string style : {"bin", "multi"}) {
    start();
    command("units lj");
    command("atom_style polyhedron " + library() + " cube tenth_cube.off");
    command("atom_modify map array");
    command("region box block 0 4 0 4 0 4");
    command("create_box 2 box");
    command("create_atoms 1 random 12 4411 NULL");
    command("create_atoms 2 random 3000 4412 NULL");
    command("orient_polyhedra all random 3152");
    command("pair_style polyhedron/overlap 2.0");
    command("pair_coeff * * 1.0");
    command("thermo_modify norm no");
    command("neighbor 0.02 " + style);
    result[style] = snapshot();
    const LAMMPS_NS::NeighList *list = lmp->neighbor->lists[0];
    long count = 0;
    for (int ii = 0; ii < list->inum; ii++) count += list->numneigh[list->ilist[ii]];
    neighbours[style] = count;
  }
  const Snapshot &bin = result["bin"], &multi = result["multi"];
  ASSERT_GT(bin.energy, 0.0);
  // the same pairs summed in another order: equal to rounding
  EXPECT_NEAR(multi.energy, bin.energy, 1e-12 * bin.energy);
  double largest = 0.0;
  for (const auto &entry : bin.ft)
    for (double c : entry.second) largest = std::max(largest, std::abs(c));
  for (const auto &entry : bin.ft)
    for (int k = 0; k < 6; k++)
      EXPECT_NEAR(multi.ft.at(entry.first)[k], entry.second[k], 1e-12 * largest) << "atom " << entry.first;
  EXPECT_EQ(neighbours["multi"], neighbours["bin"]);
  EXPECT_GT(neighbours["bin"], 0);
}
