// min_style polyhedron/newton and polyhedron/fire: relaxations with known answers (separating
// cubes, a rotated cube between held neighbours, a perturbed open crystal to E = 0, a compressed
// crystal to the same minimum as CG), frozen rotations, and what each refuses.
#include "lammps_fixture.h"

#include "force.h"
#include "min.h"
#include "min_polyhedron.h"
#include "pair.h"
#include "update.h"
#include "variable.h"

#include <gmock/gmock.h>

#include <algorithm>
#include <cmath>

using ::testing::HasSubstr;

namespace {

// polyhedron/newton with the words after it as settings: "exact", min_modify subproblem exact (the
// default is krylov); "sphere", min_modify trust sphere (the default is diagonal 0.01); "first",
// min_modify factor first (the default is needed); "rule" and "length", min_modify stretch rule or
// length (the default, auto, is length for these small systems)
const char *STYLES[] = {"polyhedron/newton", "polyhedron/newton exact", "polyhedron/newton sphere",
                        "polyhedron/newton exact sphere", "polyhedron/newton first", "polyhedron/newton rule",
                        "polyhedron/newton length", "polyhedron/fire", "polyhedron/cg"};

}    // namespace

class MinPolyhedron : public LammpsTest, public ::testing::WithParamInterface<const char *> {
 protected:
  bool newton() const { return std::string(GetParam()).rfind("polyhedron/newton", 0) == 0; }

  void min_style()
  {
    const std::string style = GetParam();
    command("min_style " + (newton() ? std::string("polyhedron/newton") : style));
    if (style.find(" exact") != std::string::npos) command("min_modify subproblem exact");
    if (style.find(" sphere") != std::string::npos) command("min_modify trust sphere");
    if (style.find(" first") != std::string::npos) command("min_modify factor first");
    if (style.find(" rule") != std::string::npos) command("min_modify stretch rule");
    if (style.find(" length") != std::string::npos) command("min_modify stretch length");
  }

  void cubes_in_box(double side)
  {
    command("units lj");
    command("atom_style polyhedron " + library() + " cube");
    command("atom_modify map array");
    command(fmt::format("region box block 0 {0} 0 {0} 0 {0}", side));
    command("create_box 1 box");
  }

  void cube_pair_style()
  {
    command("pair_style polyhedron/overlap 2.0");
    command("pair_coeff * * 1.0");
    command("thermo_modify norm no");
    command("timestep 0.1");
    min_style();
  }

  // simple cubic crystal of aligned unit cubes with the given spacing, n^3 of them
  void cube_crystal(int n, double spacing)
  {
    command("units lj");
    command("atom_style polyhedron " + library() + " cube");
    command("atom_modify map array");
    command(fmt::format("lattice sc {}", 1.0 / std::pow(spacing, 3)));
    command(fmt::format("region box block 0 {0} 0 {0} 0 {0}", n));
    command("create_box 1 box");
    command("create_atoms 1 box");
  }


  double residual()
  {
    command("compute res all polyhedron/fnorm relative");
    command("variable res equal c_res");
    command("run 0 post no");
    const double r = lmp->input->variable->compute_equal("v_res");
    command("uncompute res");
    return r;
  }

  int stop_condition() const { return lmp->update->minimize->stop_condition; }
  const double *x_of(int tag) { return lmp->atom->x[lmp->atom->map(tag)]; }
  const double *q_of(int tag) { return lmp->atom->quat[lmp->atom->map(tag)]; }
};

TEST_P(MinPolyhedron, TwoOverlappingCubesSeparate)
{
  cubes_in_box(10.0);
  command("create_atoms 1 single 5.0 5.0 5.0");
  command("create_atoms 1 single 5.7 5.2 5.1");
  command("set atom 2 quat 1 1 0 30");
  cube_pair_style();
  ASSERT_GT(energy(), 1e-3);
  command("minimize 0 1e-10 100000 100000");
  EXPECT_LT(energy(), 1e-14);
}

TEST_P(MinPolyhedron, RotatedCubeBetweenHeldNeighboursTurnsIntoTheGap)
{
  cubes_in_box(10.0);
  command("create_atoms 1 single 3.99 5.0 5.0");    // gap 1.02 between the neighbours' faces
  command("create_atoms 1 single 5.0 5.0 5.0");
  command("create_atoms 1 single 6.01 5.0 5.0");
  command("set atom 2 quat 0 0 1 25");
  command("group held id 1 3");
  command("fix hold held setforce 0.0 0.0 0.0");
  cube_pair_style();
  ASSERT_GT(energy(), 1e-4);
  if (newton()) {
    // its steps come from the pair Hessian, which knows nothing of the held neighbours
    EXPECT_THAT(error_of("minimize 0 1e-10 1000 1000"), HasSubstr("cannot honour fix hold (setforce)"));
    return;
  }
  command("minimize 0 1e-10 1000000 1000000");
  EXPECT_LT(energy(), 1e-14);
  EXPECT_EQ(x_of(1)[0], 3.99);
  EXPECT_EQ(x_of(3)[0], 6.01);
}

TEST_P(MinPolyhedron, PerturbedOpenCrystalRelaxesToZeroEnergy)
{
  cube_crystal(3, 1.02);
  command("displace_atoms all random 0.04 0.04 0.04 2468");
  command("orient_polyhedra all perturb 0.08 1357");
  cube_pair_style();
  ASSERT_GT(energy(), 1e-6);
  command("minimize 0 1e-10 100000 20000");
  EXPECT_LT(energy(), 1e-14);
  // Newton may go on until the overlaps are below the volumes' rounding ("forces are zero"); on
  // some paths (this one, since the trust region) it crawls below E = 1e-16 with face-face
  // overlaps of 1e-8 until the evaluation cap, a limit stated in doc/min_polyhedron_newton.rst
}

TEST_P(MinPolyhedron, CompressedCrystalEndsInAStableMinimumNearCGs)
{
  // spacing 0.98: every neighbour pair overlaps face to face, a landscape of many minima with E > 0
  cube_crystal(3, 0.98);
  command("displace_atoms all random 0.01 0.01 0.01 4321");
  command("orient_polyhedra all perturb 0.02 8765");
  command("write_restart crystal.restart");
  cube_pair_style();
  command("minimize 0 1e-10 100000 1000000");
  const double ours = energy(), ours_residual = residual();
  EXPECT_EQ(stop_condition(), LAMMPS_NS::Min::FTOL);
  EXPECT_LT(ours_residual, 1e-10);

  // a minimum, not a saddle: kicked off it, the minimizer comes back to the same energy
  command("displace_atoms all random 1e-4 1e-4 1e-4 97531");
  command("orient_polyhedra all perturb 1e-4 86420");
  ASSERT_GT(energy(), ours * (1.0 + 1e-8));
  command("minimize 0 1e-10 100000 1000000");
  EXPECT_NEAR(energy(), ours, 1e-9 * ours);

  command("clear");
  command("read_restart crystal.restart");
  command("pair_style polyhedron/overlap 2.0");
  command("pair_coeff * * 1.0");
  command("min_style cg");
  command("min_modify line forcezero");
  command("minimize 0 1e-14 20000 200000");
  const double cg = energy();
  // which of the nearby minima a path ends in depends on the path: the trust-region Newton ends
  // 1.3% above CG here, FIRE and the earlier damped Newton at or below it; all within a few %
  EXPECT_NEAR(ours, cg, 0.03 * cg) << "CG " << cg;
}

// min_modify stall belongs to polyhedron/newton
class MinPolyhedronNewton : public MinPolyhedron {};

TEST_P(MinPolyhedronNewton, ASlowRelaxationStopsAsStalled)
{
  cube_crystal(3, 0.98);
  command("displace_atoms all random 0.01 0.01 0.01 4321");
  command("orient_polyhedra all perturb 0.02 8765");
  command("write_restart crystal.restart");
  cube_pair_style();
  // steps of at most 1e-5 (the overlaps are 0.02 deep) lower the energy by far less than half of
  // itself in 5 steps, and the residual does not halve
  command("min_modify dmax 1e-5 stall 5 0.5");
  const double start = energy();
  command("minimize 0 1e-10 100000 1000000");
  EXPECT_EQ(stop_condition(), LAMMPS_NS::Min::TRSMALL);
  EXPECT_EQ(lmp->update->minimize->niter, 5);
  EXPECT_LT(energy(), start);
  // stall 0: never stalled, so the same start runs to the iteration cap
  command("clear");
  command("read_restart crystal.restart");
  cube_pair_style();
  command("min_modify dmax 1e-5 stall 0 0.5");
  command("minimize 0 1e-10 50 1000000");
  EXPECT_EQ(stop_condition(), LAMMPS_NS::Min::MAXITER);
}

// polyhedron/cg's D_E is relative: where LAMMPS's cg adds 1e-8 to the energy in its etol test
class MinPolyhedronCG : public MinPolyhedron {};

TEST_P(MinPolyhedronCG, TheEnergyCriterionIsFreeOfTheEnergyScale)
{
  cube_crystal(3, 0.98);
  command("displace_atoms all random 0.01 0.01 0.01 4321");
  command("orient_polyhedra all perturb 0.02 8765");
  command("write_restart crystal.restart");
  // the modulus Y scales every energy and force; the paper's CG and line search scale with it
  const auto relax = [&](const std::string &style, double modulus) {
    command("clear");
    command("read_restart crystal.restart");
    command("pair_style polyhedron/overlap 2.0");
    command(fmt::format("pair_coeff * * {}", modulus));
    command("thermo_modify norm no");
    command("min_style " + style);
    if (style == "cg") command("min_modify line forcezero");
    command("minimize 1e-8 0 100000 1000000");
    return std::make_pair(energy() / modulus, (int) lmp->update->minimize->niter);
  };
  const auto [stiff, stiff_iterations] = relax("polyhedron/cg", 1.0);
  const auto [soft, soft_iterations] = relax("polyhedron/cg", 1e-9);
  EXPECT_EQ(stop_condition(), LAMMPS_NS::Min::ETOL);
  EXPECT_GT(stiff_iterations, 20);
  EXPECT_NEAR(soft_iterations, stiff_iterations, 0.1 * stiff_iterations);
  EXPECT_NEAR(soft, stiff, 1e-6 * stiff);
  // LAMMPS's cg: at Y = 1e-9 its etol test is met by the absolute 1e-8 long before
  const auto [cg_stiff, cg_stiff_iterations] = relax("cg", 1.0);
  const auto [cg_soft, cg_soft_iterations] = relax("cg", 1e-9);
  EXPECT_LT(cg_soft_iterations, cg_stiff_iterations / 2) << cg_stiff << " " << cg_soft;
  EXPECT_GT(cg_soft, cg_stiff * (1.0 + 1e-6));
}

// A restart file written inside a polyhedron/cg minimization keeps its search (direction, last force,
// last energy drop): resumed there, the minimization goes on as if never stopped, where a fresh
// steepest-descent start ends elsewhere.
TEST_P(MinPolyhedronCG, ARestartWrittenInsideGoesOnWithItsSearch)
{
  cube_crystal(3, 0.98);
  command("displace_atoms all random 0.01 0.01 0.01 4321");
  command("orient_polyhedra all perturb 0.02 8765");
  const auto styles = [&] {
    command("newton off on");    // reproducible yes sums without newton_pair
    command("pair_style polyhedron/overlap 2.0 reproducible yes");
    command("pair_coeff * * 1.0");
    command("thermo_modify norm no");
    command("min_style polyhedron/cg");
  };
  styles();
  command("restart 20 inside.*.restart");
  command("minimize 0 0 60 1000000");    // no criterion: 60 iterations
  ASSERT_EQ(lmp->update->minimize->niter, 60);
  const double uninterrupted = energy();

  const auto resumed = [&](const std::string &before_minimizing) {
    command("clear");
    command("read_restart inside.20.restart");
    styles();
    if (!before_minimizing.empty()) command(before_minimizing);
    command("minimize 0 0 40 1000000");
    EXPECT_EQ(lmp->update->minimize->niter, 40);
    return std::make_pair(energy(), dynamic_cast<LAMMPS_NS::MinPolyhedron *>(lmp->update->minimize)->search_resumed());
  };
  // to rounding (4e-16 relative when written: not bit for bit, the resumed run's atoms and lists
  // being rebuilt from the file), where the fresh start is 0.7% away
  const auto [kept, went_on] = resumed("");
  EXPECT_TRUE(went_on);
  EXPECT_NEAR(kept, uninterrupted, 1e-12 * uninterrupted);
  // a run before the minimization: LAMMPS hands what the file holds for undefined fixes to no one
  const auto [fresh, went_on_after_a_run] = resumed("run 0 post no");
  EXPECT_FALSE(went_on_after_a_run);
  EXPECT_GT(std::fabs(fresh - uninterrupted), 1e-4 * uninterrupted) << fresh << " " << uninterrupted;
  // the state changed since the file (particles moved, the box strained, another modulus): the kept
  // search is not this state's and is not used; the commands themselves are allowed after
  // read_restart, which per-atom restart data would forbid
  EXPECT_FALSE(resumed("displace_atoms all random 1e-4 1e-4 1e-4 999").second);
  EXPECT_FALSE(resumed("change_box all x scale 1.0001 y scale 1.0001 z scale 1.0001 remap").second);
  EXPECT_FALSE(resumed("pair_coeff * * 2.0").second);
}

TEST_P(MinPolyhedron, FrozenRotationsLeaveOrientationsBitwiseAlone)
{
  cube_crystal(2, 0.98);
  command("displace_atoms all random 0.01 0.01 0.01 4321");
  command("orient_polyhedra all perturb 0.05 8765");
  command("pair_style polyhedron/overlap 2.0 rotate no");
  command("pair_coeff * * 1.0");
  command("timestep 0.1");
  min_style();
  std::vector<std::array<double, 4>> before;
  for (int t = 1; t <= 8; t++) before.push_back({q_of(t)[0], q_of(t)[1], q_of(t)[2], q_of(t)[3]});
  const double start = energy();
  command("minimize 0 1e-10 100000 1000000");
  EXPECT_LT(energy(), start);
  for (int t = 1; t <= 8; t++)
    for (int k = 0; k < 4; k++) EXPECT_EQ(q_of(t)[k], before[t - 1][k]);
}

TEST_P(MinPolyhedron, Refusals)
{
  cubes_in_box(10.0);
  command("create_atoms 1 single 5.0 5.0 5.0");
  command("create_atoms 1 single 5.9 5.0 5.0");
  min_style();
  command("pair_style zero 3.0");
  command("pair_coeff * *");
  EXPECT_THAT(error_of("minimize 0 1e-10 100 100"), HasSubstr("pair_style polyhedron/overlap"));
  cube_pair_style();
  command("min_modify norm max");
  EXPECT_THAT(error_of("minimize 0 1e-10 100 100"), HasSubstr("min_modify norm two"));
  command("min_modify norm two");
  if (newton()) {
    EXPECT_THAT(error_of("min_modify subproblem lanczos"), HasSubstr("min_modify subproblem lanczos: unknown solver"));
    EXPECT_THAT(error_of("min_modify subproblem"), HasSubstr("min_modify subproblem"));
    EXPECT_THAT(error_of("min_modify stall -1 0.1"), HasSubstr("min_modify stall -1: the number of steps must be >= 0"));
    EXPECT_THAT(error_of("min_modify stall 10 1.5"), HasSubstr("min_modify stall 10 1.5: the relative energy drop"));
    EXPECT_THAT(error_of("min_modify stall 10"), HasSubstr("min_modify stall"));
    EXPECT_THAT(error_of("min_modify trust cube"), HasSubstr("min_modify trust cube: unknown trust region"));
    EXPECT_THAT(error_of("min_modify trust diagonal 0"), HasSubstr("min_modify trust diagonal 0: the floor must be in (0, 1]"));
    EXPECT_THAT(error_of("min_modify trust diagonal 2"), HasSubstr("min_modify trust diagonal 2: the floor"));
    EXPECT_THAT(error_of("min_modify trust diagonal"), HasSubstr("min_modify trust diagonal"));
    EXPECT_THAT(error_of("min_modify factor sometimes"), HasSubstr("min_modify factor sometimes: unknown choice"));
    EXPECT_THAT(error_of("min_modify stretch far"), HasSubstr("min_modify stretch far: unknown choice, expected auto, rule or length"));
    EXPECT_THAT(error_of("min_modify factor"), HasSubstr("min_modify factor"));
    command("fix hold all setforce 0.0 0.0 0.0");
    EXPECT_THAT(error_of("minimize 0 1e-10 100 100"), HasSubstr("cannot honour fix hold (setforce)"));
    command("unfix hold");
    command("create_atoms 1 single 2.0 2.0 2.0");
    command("group second id 2");
    command("delete_atoms group second compress no");
    EXPECT_THAT(error_of("minimize 0 1e-10 100 100"), HasSubstr("needs IDs 1 to N"));
  } else if (std::string(GetParam()) == "polyhedron/fire") {
    command("min_modify integrator verlet");
    EXPECT_THAT(error_of("minimize 0 1e-10 100 100"), HasSubstr("eulerimplicit only"));
  }
}

namespace {

std::string style_name(const ::testing::TestParamInfo<const char *> &info)
{
  std::string name = std::string(info.param).substr(11);
  std::replace(name.begin(), name.end(), ' ', '_');
  return name;
}

}    // namespace

INSTANTIATE_TEST_SUITE_P(Styles, MinPolyhedron, ::testing::ValuesIn(STYLES), style_name);
INSTANTIATE_TEST_SUITE_P(Styles, MinPolyhedronCG, ::testing::Values("polyhedron/cg"), style_name);
INSTANTIATE_TEST_SUITE_P(Styles, MinPolyhedronNewton, ::testing::Values(STYLES[0], STYLES[1], STYLES[2], STYLES[3], STYLES[4], STYLES[5], STYLES[6]), style_name);
