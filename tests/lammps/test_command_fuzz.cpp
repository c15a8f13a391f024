// Bounded command fuzz over the package's styles: random (often bad) keywords and values for the
// atom style, pair style, computes, min styles, fix jam and jam, three lines per fresh instance.
// Every line must either work or stop with a LAMMPS error that says something; never a crash,
// another kind of exception, or a hang (each case is small and capped).
#include "lammps_fixture.h"

#include <gmock/gmock.h>

#include <chrono>
#include <random>

namespace {

const std::vector<std::string> NUMBERS = {"1",   "2",    "0",     "-1",   "0.5",    "1e-5",  "-0.036", "nan",
                                          "inf", "1e300", "1e-300", "abc", "3.2e-5", "100", "-0.5", "7"};

std::string pick(std::mt19937_64 &rng, const std::vector<std::string> &from) { return from[rng() % from.size()]; }

std::string fuzz_line(std::mt19937_64 &rng)
{
  const std::string n = pick(rng, NUMBERS), n2 = pick(rng, NUMBERS);
  switch (rng() % 12) {
    case 0: return "pair_style polyhedron/overlap " + n + pick(rng, {"", " rotate yes", " rotate no", " rotate maybe", " rotmax " + n2, " bogus 1"});
    case 1: return "pair_coeff " + pick(rng, {"*", "1", "2", "3", "0"}) + " " + pick(rng, {"*", "1", "2", "9"}) + " " + n;
    case 2: return "compute c" + std::to_string(rng() % 3) + " all " + pick(rng, {"polyhedron/contacts", "polyhedron/fnorm", "polyhedron/phi", "polyhedron/contact/local"}) + pick(rng, {"", " relative", " junk"});
    case 3: return "min_style " + pick(rng, {"polyhedron/newton", "polyhedron/fire", "polyhedron/cg", "cg", "polyhedron/bogus"});
    case 4: return "min_modify " + pick(rng, {"integrator verlet", "norm max", "norm two", "dmax " + n, "line forcezero", "tmax " + n});
    case 5: return "minimize " + pick(rng, {"0", "1e-12", n}) + " " + pick(rng, {"0", "1e-10", n2}) + " 30 200";
    case 6: return "fix f all jam " + pick(rng, {"target", "strain", "gamma", "floor", "etol", "etol_consolidate", "etol_expand", "ftol", "backoff", "maxiter", "maxeval", "maxsteps", "file", "bogus"}) + " " + n;
    case 7: return "fix f all jam restart " + n + " " + pick(rng, {"r.*", "r", ""});
    case 8: return "jam " + pick(rng, {"f steps 1", "f steps 0", "f steps -3", "f", "nosuch steps 1", "f bogus 1"});
    case 9: return "orient_polyhedra all " + pick(rng, {"random " + n, "perturb " + n + " " + n2, "quat 1 0 0 0", "quat " + n + " 0 0 0", "bogus"});
    case 10: return "set atom " + pick(rng, {"1", "2", "*"}) + " quat " + n + " 0 0 " + n2;
    default: return pick(rng, {"write_shapes sh", "run 0 post no", "normal_modes m", "normal_modes m zero " + n,
                               "normal_modes m dump " + n2, "normal_modes m bogus 1", "neighbor " + n + " bin", "pair_modify mix " + pick(rng, {"arithmetic", "geometric", "sixthpower"})});
  }
}

}    // namespace

class CommandFuzz : public LammpsTest {};

TEST_F(CommandFuzz, EveryLineWorksOrStopsWithAnError)
{
  std::mt19937_64 rng(20261214);
  const auto start_time = std::chrono::steady_clock::now();
  int cases = 0, errors = 0, worked = 0;
  for (; cases < 1000 && std::chrono::steady_clock::now() - start_time < std::chrono::seconds(40); ++cases) {
    start();
    command("units lj");
    command("atom_style polyhedron " + library() + " cube tetrahedron");
    command("region box block 0 4 0 4 0 4");
    command("create_box 2 box");
    command("create_atoms 1 random 6 " + std::to_string(1 + cases) + " NULL");
    command("create_atoms 2 random 6 " + std::to_string(7 + cases) + " NULL");
    command("pair_style polyhedron/overlap 2.0");
    command("pair_coeff * * 1.0");
    for (int k = 0; k < 3; ++k) {
      const std::string line = fuzz_line(rng);
      try {
        command(line);
        ++worked;
      } catch (LAMMPS_NS::LAMMPSException &e) {
        ++errors;
        const std::string message = e.what();
        EXPECT_THAT(message, ::testing::HasSubstr("ERROR")) << "case " << cases << ": " << line;
        EXPECT_GT(message.size(), 20u) << "case " << cases << ": " << line;
        break;    // LAMMPS state after an error is not for further commands
      } catch (std::exception &e) {
        ADD_FAILURE() << "case " << cases << ": " << line << " threw a non-LAMMPS exception: " << e.what();
        break;
      }
    }
  }
  std::printf("command fuzz: %d cases, %d lines worked, %d clear errors\n", cases, worked, errors);
  EXPECT_GT(cases, 50);
  EXPECT_GT(errors, 10);
  EXPECT_GT(worked, 10);
}
