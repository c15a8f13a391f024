// fix jam / jam: the protocol on small systems, the exact threshold of an aligned cube crystal,
// resuming from a restart file, and parameter errors.
#include "lammps_fixture.h"

#include "fix_jam.h"
#include "atom.h"
#include "domain.h"
#include "input.h"
#include "variable.h"
#include "modify.h"
#include "update.h"

#include <gmock/gmock.h>

#include <cmath>
#include <fstream>
#include <sstream>

using ::testing::HasSubstr;
using ::testing::Not;
using LAMMPS_NS::FixJam;
using PolyGeom::JamStage;

class FixJamTest : public LammpsTest {
 protected:
  void random_cubes(int n)
  {
    command("units lj");
    command("atom_style polyhedron " + library() + " cube");
    command(fmt::format("variable L equal ({}/0.05)^(1/3)", n));
    command("region box block 0 ${L} 0 ${L} 0 ${L}");
    command("create_box 1 box");
    command(fmt::format("create_atoms 1 random {} 12345 NULL", n));
    command("orient_polyhedra all random 54321");
    command("pair_style polyhedron/overlap 2.0");
    command("pair_coeff * * 1.0");
    command("min_style polyhedron/newton");
  }

  // 2x2x2 aligned cubes at spacing 1.01 (contact depth d the same everywhere, phi = 1/(1-d)^3)
  void aligned_cube_crystal()
  {
  command("units lj");
  command("atom_style polyhedron " + library() + " cube");
  command(fmt::format("lattice sc {}", 1.0 / std::pow(1.01, 3)));
  command("region box block 0 2 0 2 0 2");
  command("create_box 1 box");
  command("create_atoms 1 box");
  command("pair_style polyhedron/overlap 2.0");
  command("pair_coeff * * 1.0");
  }

  FixJam *jam_fix() { return dynamic_cast<FixJam *>(lmp->modify->get_fix_by_id("protocol")); }
};

TEST_F(FixJamTest, EightCubesConsolidateIntoTheTargetBandAndExpandWithFallingEnergy)
{
  random_cubes(8);
  command("fix protocol all jam target 3.2e-5 strain -0.036 gamma 0.05 floor 1e-10 file jam8");
  command("jam protocol");
  const auto &history = jam_fix()->history;
  ASSERT_TRUE(jam_fix()->protocol.consolidated());
  std::size_t first = 0;
  while (history[first].stage != (int) JamStage::EXPAND) ++first;
  EXPECT_GE(history[first].energy, 0.25 * 3.2e-5);
  EXPECT_LE(history[first].energy, 3.2e-5);
  ASSERT_GT(history.size() - first, 4u);
  for (std::size_t k = first + 1; k < history.size(); k++) {
    if (history[k - 1].undone) continue;    // the step back after an undone step
    EXPECT_LT(history[k].energy, history[k - 1].energy) << "expansion state " << k;
    EXPECT_LT(history[k].phi, history[k - 1].phi);
  }
  const auto fit = jam_fix()->fit();
  EXPECT_GT(fit.phi_j, 0.5);
  EXPECT_LT(fit.phi_j, history[first].phi);
  std::ifstream json("jam8.json"), csv("jam8.csv");
  EXPECT_TRUE(json.good());
  EXPECT_TRUE(csv.good());
}

TEST_F(FixJamTest, AlignedCubeCrystalJamsAtPhiOne)
{
  // 2x2x2 aligned cubes at spacing 1.01, compressed: the overlap depth d is the same for
  // every contact and phi = 1/(1-d)^3, so the extrapolation to d = 0 gives phi_J = 1
  aligned_cube_crystal();
  command("fix protocol all jam target 3.2e-5 strain -0.01 gamma 0.02 floor 1e-12 file crystal");
  command("jam protocol");
  const auto fit = jam_fix()->fit();
  ASSERT_TRUE(fit.threshold.valid());
  EXPECT_NEAR(fit.phi_j, 1.0, std::max(fit.phi_j_ci95, 1e-12)) << "phi_J = " << fit.phi_j << " +- " << fit.phi_j_ci95;
  EXPECT_LT(fit.phi_j_ci95, 1e-2);
  EXPECT_NEAR(fit.beta, 2.0, std::max(fit.beta_ci95, 0.05));    // face-face contacts: E ~ (phi - phi_J)^2
}

TEST_F(FixJamTest, ResumingFromARestartEndsWhereAnUninterruptedRunEnds)
{
  random_cubes(8);
  command("fix protocol all jam target 3.2e-5 strain -0.036 gamma 0.05 floor 1e-10 file full");
  command("jam protocol steps 70");
  command("write_restart jam.restart");
  command("jam protocol");
  const auto uninterrupted = jam_fix()->fit();
  const std::size_t states = jam_fix()->history.size();

  start();
  command("read_restart jam.restart");
  command("min_style polyhedron/newton");    // restart files do not keep the min style
  command("fix protocol all jam target 3.2e-5 strain -0.036 gamma 0.05 floor 1e-10 file resumed");
  ASSERT_EQ(jam_fix()->history.size(), 70u);
  command("jam protocol");
  const auto resumed = jam_fix()->fit();
  EXPECT_EQ(jam_fix()->history.size(), states);
  EXPECT_NEAR(resumed.phi_j, uninterrupted.phi_j, 1e-8);
}

TEST_F(FixJamTest, ARestartWrittenInsideARelaxationIsNotStrainedAgain)
{
  // LAMMPS's restart command writes files inside the minimizations, when the box already has the
  // step's strain; the resumed step must relax that box, not strain it a second time
  random_cubes(8);
  command("restart 5 mid.*.restart");
  command("fix protocol all jam target 3.2e-5 strain -0.036 gamma 0.05 file mid");
  command("log uninterrupted.log");
  command("jam protocol steps 12");
  command("log none");
  EXPECT_THAT(file_text("uninterrupted.log"), Not(HasSubstr("resumed inside")));
  int checked = 0;
  for (int step = 5; step <= (int) lmp->update->ntimestep && checked < 3; step += 5) {
    start();
    if (!error_of(fmt::format("read_restart mid.{}.restart", step)).empty()) continue;
    command("fix protocol all jam target 3.2e-5 strain -0.036 gamma 0.05 file resumed");
    if (!jam_fix()->strained) continue;
    const double box = lmp->domain->xprd * lmp->domain->yprd * lmp->domain->zprd;
    const std::size_t before = jam_fix()->history.size();
    command("log resumed.log");
    command("jam protocol steps 1");
    command("log none");
    ASSERT_EQ(jam_fix()->history.size(), before + 1);
    EXPECT_NEAR(jam_fix()->history.back().phi, 8.0 / box, 1e-14) << "restart at timestep " << step;
    // the log says that the relaxation's iterations are those after the restart
    EXPECT_THAT(file_text("resumed.log"),
                HasSubstr(fmt::format("jam step {}: resumed inside its relaxation from a restart file; its "
                                      "iterations are counted from the restart ({})", jam_fix()->history.back().step,
                                      (long) jam_fix()->history.back().iterations)));
    checked++;
  }
  EXPECT_GE(checked, 1) << "no restart file was written inside a relaxation";
}

TEST_F(FixJamTest, APolyhedronCGRelaxationResumedInsideGoesOnWithItsSearch)
{
  // the paper's CG keeps its search in restart files written inside it; fix jam's resumed state uses it
  random_cubes(8);
  command("min_style polyhedron/cg");
  command("restart 5 cg.*.restart");
  command("fix protocol all jam target 3.2e-5 strain -0.036 gamma 0.05 file cg restart 1 after.restart");
  command("jam protocol steps 30");
  int checked = 0;
  for (int step = 5; step <= (int) lmp->update->ntimestep && checked < 2; step += 5) {
    start();
    if (!error_of(fmt::format("read_restart cg.{}.restart", step)).empty()) continue;
    command("min_style polyhedron/cg");
    command("fix protocol all jam target 3.2e-5 strain -0.036 gamma 0.05 file resumed");
    if (!jam_fix()->strained) continue;
    command("log resumed.log");
    command("jam protocol steps 1");
    command("log none");
    EXPECT_THAT(file_text("resumed.log"), HasSubstr("where the minimizer went on with the search the file kept"))
        << "restart at timestep " << step;
    checked++;
  }
  EXPECT_GE(checked, 1) << "no restart file was written inside a relaxation";

  // the file written after a state holds no search, and the resumed protocol strains the box
  // (change_box, which LAMMPS refuses after reading per-atom restart data)
  start();
  command("read_restart after.restart");
  command("min_style polyhedron/cg");
  command("fix protocol all jam target 3.2e-5 strain -0.036 gamma 0.05 file after");
  ASSERT_FALSE(jam_fix()->strained);
  const std::size_t before = jam_fix()->history.size();
  command("jam protocol steps 2");
  EXPECT_EQ(jam_fix()->history.size(), before + 2);
}

TEST_F(FixJamTest, ResumingWithOtherParametersIsRefusedNamingTheParameter)
{
  random_cubes(8);
  command("fix protocol all jam target 3.2e-5 strain -0.036 gamma 0.05 file first");
  command("jam protocol steps 3");
  command("write_restart jam.restart");
  start();
  command("read_restart jam.restart");
  EXPECT_THAT(error_of("fix protocol all jam target 3.2e-5 strain -0.036 gamma 0.1 file again"),
              HasSubstr("the restart file's protocol has gamma 0.05"));
  start();
  command("read_restart jam.restart");
  // defaults differ from the run's keywords too
  EXPECT_THAT(error_of("fix protocol all jam"), HasSubstr("has gamma 0.05"));
  start();
  command("read_restart jam.restart");
  command("fix protocol all jam target 3.2e-5 strain -0.036 gamma 0.05 file again");
  EXPECT_EQ(jam_fix()->history.size(), 3u);
  // the floor says only where the expansion ends: another one is taken, and said
  start();
  command("read_restart jam.restart");
  command("log floor.log");
  command("fix protocol all jam target 3.2e-5 strain -0.036 gamma 0.05 floor 1e-10 file again");
  command("log none");
  EXPECT_EQ(jam_fix()->history.size(), 3u);
  EXPECT_EQ(jam_fix()->protocol.parameters().floor, 1e-10);
  EXPECT_THAT(file_text("floor.log"), HasSubstr("resumed with floor 1e-10 (the run started with 1e-14)"));
}

TEST_F(FixJamTest, BadParametersAreClearErrors)
{
  random_cubes(8);
  EXPECT_THAT(error_of("fix p all jam target 0"), HasSubstr("target energy E_t must be > 0"));
  EXPECT_THAT(error_of("fix p all jam strain 0.036"), HasSubstr("consolidation strain must compress"));
  EXPECT_THAT(error_of("fix p all jam gamma -1"), HasSubstr("gamma must be > 0"));
  EXPECT_THAT(error_of("fix p all jam floor 1"), HasSubstr("floor energy must be below the target"));
  EXPECT_THAT(error_of("fix p all jam colour red"), HasSubstr("unknown keyword colour"));
  EXPECT_THAT(error_of("jam nosuchfix"), HasSubstr("no fix with ID nosuchfix"));
  command("group half id 1:4");
  EXPECT_THAT(error_of("fix p half jam"), HasSubstr("its group must be all, not half"));
  EXPECT_THAT(error_of("fix p all jam restart 5"), HasSubstr("restart needs N and a file name"));
  EXPECT_THAT(error_of("fix p all jam restart 0 jam.restart"), HasSubstr("restart N must be a positive integer"));
  EXPECT_THAT(error_of("fix p all jam modulus maybe"), HasSubstr("maybe"));
  EXPECT_THAT(error_of("fix p all jam unrelaxed -1"), HasSubstr("unrelaxed must be 0 (never) or a number of states, not -1"));
  command("fix sheared all jam modulus yes");
  command("min_style cg");
  EXPECT_THAT(error_of("jam sheared"), HasSubstr("modulus yes relaxes the sheared states to the relative residual"));
  command("unfix sheared");
  command("fix protocol all jam");
  EXPECT_THAT(error_of("jam protocol fits"), HasSubstr("unknown keyword fits (expected steps N or fit)"));
  EXPECT_THAT(error_of("jam protocol fit 3 4"), HasSubstr("expected fix-ID [steps N] or fix-ID fit"));
  command("pair_style none");
  EXPECT_THAT(error_of("jam protocol"), HasSubstr("requires pair_style polyhedron/overlap"));
}

TEST_F(FixJamTest, AnUnreachableTargetStopsWithAMessageNamingTheParameters)
{
  // with m = 20 the energy of any overlap is far below 3.2e-5 per particle
  random_cubes(8);
  command("pair_style polyhedron/overlap 20");
  command("pair_coeff * * 1.0");
  command("neighbor 0.3 bin");
  command("fix protocol all jam target 3.2e-5 strain -0.2 file unreachable");
  EXPECT_THAT(error_of("jam protocol"), HasSubstr("> 2 without reaching the target energy"));
}

TEST_F(FixJamTest, BackingOffGathersTheStatesThePapersProtocolCannot)
{
  // the same crystal and strain as below, with the default back-off: steps that drop E more than
  // 100-fold are undone and the strain halved until the expansion yields states to fit
  aligned_cube_crystal();
  command("fix protocol all jam target 3.2e-5 strain -0.01 gamma 5 floor 1e-12 file backoff");
  command("jam protocol");
  const auto fit = jam_fix()->fit();
  ASSERT_TRUE(fit.threshold.valid());
  EXPECT_GT(jam_fix()->protocol.backoffs(), 0);
  EXPECT_NEAR(fit.phi_j, 1.0, std::max(fit.phi_j_ci95, 1e-9));
  EXPECT_GT(fit.phi_j_ci95, 0.0);
  EXPECT_LT(fit.phi_j_ci95, 1e-2);
  EXPECT_TRUE(fit.energy.valid());
}

TEST_F(FixJamTest, ExpansionStatesThatCannotBeRelaxedEndTheExpansion)
{
  // 3 Newton iterations per relaxation: consolidation still lands in the target band (it asks
  // for energies only), but the states from the consolidated one on stop out of equilibrium, and
  // the second in a row ends the expansion; none of them is fitted
  random_cubes(8);
  command("log wall.log");
  command("fix protocol all jam target 3.2e-5 strain -0.036 gamma 0.05 floor 1e-10 maxiter 3 file wall");
  command("jam protocol");
  command("log none");
  const auto &history = jam_fix()->history;
  ASSERT_TRUE(jam_fix()->protocol.consolidated());
  ASSERT_EQ(jam_fix()->protocol.stage(), JamStage::DONE);
  std::vector<const LAMMPS_NS::JamRecord *> expanded;
  for (const auto &r : history)
    if (r.stage == (int) JamStage::EXPAND && !r.undone) expanded.push_back(&r);
  ASSERT_EQ(expanded.size(), 2u);
  for (const auto *r : expanded) {
    EXPECT_FALSE(jam_fix()->in_equilibrium(*r)) << "step " << r->step;
    EXPECT_GE(r->energy, 1e-10);
  }
  EXPECT_FALSE(jam_fix()->fit().threshold.valid());
  EXPECT_THAT(file_text("wall.log"), HasSubstr("the expansion ends: 2 states in a row out of equilibrium above the floor"));
  EXPECT_THAT(file_text("wall.json"), HasSubstr("\"unrelaxed\": 2"));
}

TEST_F(FixJamTest, TheStateHaltedBelowTheFloorIsNeverFittedEvenWithTheEnergyCriterionAlone)
{
  // ftol 1e10 leaves the paper's D_E alone to judge relaxations; the last state's relaxation is
  // cut off once the energy falls below the floor, so its residual is whatever the halt left
  random_cubes(8);
  command("fix protocol all jam target 3.2e-5 strain -0.036 gamma 0.05 floor 1e-10 ftol 1e10 file halted");
  command("jam protocol");
  const auto &history = jam_fix()->history;
  ASSERT_EQ(jam_fix()->protocol.stage(), JamStage::DONE);
  const auto &last = history.back();
  ASSERT_EQ(last.stage, (int) JamStage::EXPAND);
  ASSERT_LT(last.energy, 1e-10);
  EXPECT_STREQ(last.stop_name(), "halt");
  EXPECT_LT(last.residual, 1e10);    // what let it through before
  EXPECT_FALSE(jam_fix()->in_equilibrium(last));
  const auto fit = jam_fix()->fit();
  ASSERT_TRUE(fit.threshold.valid());
  EXPECT_GT(fit.phi_low, last.phi);    // the window ends above it
  for (const auto &r : history)
    if (r.stage == (int) JamStage::EXPAND && !r.undone && &r != &last) {
      EXPECT_TRUE(jam_fix()->in_equilibrium(r)) << "step " << r.step;
    }
  const std::string csv = file_text("halted.csv");
  EXPECT_THAT(csv.substr(csv.rfind('\n', csv.size() - 2) + 1), HasSubstr(",halt,0,"));
}

TEST_F(FixJamTest, AFitWithTooFewStatesIsUndefinedNotZero)
{
  // the paper's protocol (backoff 0) on the aligned crystal with a large expansion strain leaves
  // contacts after 1-2 states only
  aligned_cube_crystal();
  command("log few.log");
  command("fix protocol all jam target 3.2e-5 strain -0.01 gamma 5 floor 1e-12 backoff 0 file few");
  command("jam protocol");
  command("log none");
  ASSERT_FALSE(jam_fix()->fit().threshold.valid());
  const std::string logged = file_text("few.log");
  EXPECT_THAT(file_text("few.json"), HasSubstr("\"phi_J\": {\"value\": null, \"ci95\": null"));
  EXPECT_THAT(logged, HasSubstr("phi_J = undefined ("));
  EXPECT_THAT(logged, ::testing::Not(HasSubstr("+- 0.000000")));
}

TEST_F(FixJamTest, InterimFitsUseTheStatesSoFarAndLeaveTheProtocolAlone)
{
  random_cubes(8);
  command("fix protocol all jam target 3.2e-5 strain -0.036 gamma 0.05 floor 1e-10 file whole");
  command("jam protocol");
  const std::string whole_csv = file_text("whole.csv"), whole_json = file_text("whole.json");
  ASSERT_THAT(whole_json, HasSubstr("\"finished\": true"));

  start();
  random_cubes(8);
  command("fix protocol all jam target 3.2e-5 strain -0.036 gamma 0.05 floor 1e-10 file parts");
  command("log parts.log");
  command("jam protocol fit");    // nothing recorded yet: undefined, never a crash or a zero
  EXPECT_THAT(file_text("parts.json"), HasSubstr("\"phi_J\": {\"value\": null, \"ci95\": null, \"points\": 0}"));
  // on until 3 expansion states are in equilibrium, the fewest a fit with an interval takes
  auto fitted_so_far = [&]() {
    int n = 0;
    for (const auto &r : jam_fix()->history)
      n += r.stage == (int) JamStage::EXPAND && !r.undone && jam_fix()->in_equilibrium(r) ? 1 : 0;
    return n;
  };
  while (fitted_so_far() < 3 && jam_fix()->protocol.stage() != JamStage::DONE) command("jam protocol steps 1");
  ASSERT_NE(jam_fix()->protocol.stage(), JamStage::DONE);
  command("jam protocol fit");
  command("log none");
  const std::string interim = file_text("parts.json");
  EXPECT_THAT(interim, HasSubstr("\"finished\": false"));
  EXPECT_THAT(interim, HasSubstr("\"points\": 3}"));
  EXPECT_THAT(file_text("parts.log"), HasSubstr("the results below are interim"));
  EXPECT_THAT(file_text("parts.log"), HasSubstr("jam results: phi_J = "));
  EXPECT_NE(interim, whole_json);
  // the rest of the protocol as if no fit had been asked for: the same states and results, byte for byte
  command("jam protocol");
  EXPECT_EQ(file_text("parts.csv"), whole_csv);
  EXPECT_EQ(file_text("parts.json"), whole_json);
}

TEST_F(FixJamTest, ShearProbesMeasureGOfEachFittedStateAndLeaveTheProtocolAlone)
{
  random_cubes(8);
  command("fix protocol all jam target 3.2e-5 strain -0.036 gamma 0.05 floor 1e-10 file plain "
          "restart 1 plain.*.restart");
  command("jam protocol");
  const std::vector<LAMMPS_NS::JamRecord> plain = jam_fix()->history;
  command("clear");
  random_cubes(8);
  command("fix protocol all jam target 3.2e-5 strain -0.036 gamma 0.05 floor 1e-10 file probed modulus yes "
          "restart 1 probed.*.restart");
  command("jam protocol");
  const std::vector<LAMMPS_NS::JamRecord> probed = jam_fix()->history;
  int measured = 0, first = -1;
  for (std::size_t k = 0; k < probed.size(); k++) {
    const bool probe = probed[k].stage == (int) JamStage::EXPAND && !probed[k].undone &&
        jam_fix()->in_equilibrium(probed[k]);
    EXPECT_EQ(probed[k].shear_modulus != 0.0, probe) << "state " << k;
    if (probe && probed[k].shear_modulus > 0.0 && first < 0) first = (int) k;
    measured += probe ? 1 : 0;
  }
  EXPECT_GT(measured, 3);
  EXPECT_TRUE(jam_fix()->fit().modulus.valid());
  ASSERT_GE(first, 0);

  // Up to the first probe the two are one run, and the probes put that state back exactly: the
  // restart files written after it hold the same particles and box, bit for bit. (Past it the
  // runs part: the probes' relaxations rebuild the neighbor lists and sort the atoms, later sums
  // round otherwise, and a relaxation of these 8 cubes can then end in another minimum.)
  ASSERT_GT(plain.size(), (std::size_t) first);
  for (int k = 0; k <= first; k++) {
    EXPECT_EQ(probed[k].phi, plain[k].phi) << "state " << k;
    EXPECT_EQ(probed[k].energy, plain[k].energy) << "state " << k;
  }
  const auto particles_in = [&](const std::string &prefix) {
    command("clear");
    command(fmt::format("read_restart {}.{}.restart", prefix, probed[first].step));
    std::vector<double> state(8 * lmp->atom->natoms + 5);    // x, quat, image per particle; the box
    for (int i = 0; i < lmp->atom->nlocal; i++) {
      double *s = &state[8 * (lmp->atom->tag[i] - 1)];
      for (int d = 0; d < 3; d++) s[d] = lmp->atom->x[i][d];
      for (int d = 0; d < 4; d++) s[3 + d] = lmp->atom->quat[i][d];
      s[7] = (double) lmp->atom->image[i];
    }
    const double box[5] = {lmp->domain->boxlo[0], lmp->domain->boxhi[0], lmp->domain->boxhi[1],
                           lmp->domain->boxhi[2], (double) lmp->domain->triclinic};
    std::copy(box, box + 5, state.end() - 5);
    return state;
  };
  const std::vector<double> plain_state = particles_in("plain");
  const std::vector<double> probed_state = particles_in("probed");
  EXPECT_EQ(probed_state, plain_state);

  // the same state sheared by hand (doc/stability/in.shear's commands) gives the same G
  const double g = probed[first].shear_modulus;
  double sum = 0.0;
  for (const auto &[component, pressure] : {std::pair{"xy", 4}, {"xz", 5}, {"yz", 6}}) {
    double difference = 0.0;
    for (double sign : {1.0, -1.0}) {
      command("clear");
      command(fmt::format("read_restart probed.{}.restart", probed[first].step));
      command("min_style polyhedron/newton");
      command("compute p all pressure NULL virial");
      command(fmt::format("variable pc equal c_p[{}]", pressure));
      command("change_box all triclinic");
      const double length = std::string(component) == "xy" ? lmp->domain->yprd : lmp->domain->zprd;
      command(fmt::format("change_box all {} final {:.17g} remap", component, sign * 1e-6 * length));
      command("minimize 0 1e-10 1000000 10000000");    // fix jam's default ftol
      command("run 0 post no");
      difference += sign * lmp->input->variable->compute_equal("v_pc");
    }
    sum += -difference / 2e-6;
  }
  EXPECT_NEAR(sum / 3.0, g, 1e-3 * std::fabs(g));
}

TEST_F(FixJamTest, ARestartFileOfTheFormerFormatStillResumes)
{
  // bench/scale/tetra_400 keeps a format -2 restart (no modulus parameter, overshoot energy or G)
  // of the N = 400 run after state 88; its history must come back whole: the phi of every state
  // as in the run's CSV, which goes on to the last state, 89
  const std::string dir = std::string(POLYHEDRON_POTENTIALS_DIR) + "/../bench/scale/tetra_400/";
  command("read_restart " + dir + "jam_tetra_400.restart");
  command("fix protocol all jam target 3.2e-5 strain -0.036 gamma 0.3 floor 1e-11 file former");
  std::ifstream csv(dir + "jam_tetra_400.csv");
  std::string line;
  std::getline(csv, line);    // header
  std::vector<double> phi;
  while (std::getline(csv, line)) phi.push_back(std::stod(line.substr(line.find(',', line.find(',') + 1) + 1)));
  const auto &history = jam_fix()->history;
  ASSERT_EQ(history.size() + 1, phi.size());
  for (std::size_t k = 0; k < history.size(); k++) EXPECT_DOUBLE_EQ(history[k].phi, phi[k]) << "state " << k + 1;
  EXPECT_EQ(history.back().shear_modulus, 0.0);
  EXPECT_EQ(jam_fix()->protocol.stage(), JamStage::EXPAND);
}
