// A LAMMPS instance with hidden output for style tests; commands that fail throw with the
// LAMMPS error message (LAMMPS_EXCEPTIONS).
#ifndef POLYHEDRON_TEST_LAMMPS_FIXTURE_H
#define POLYHEDRON_TEST_LAMMPS_FIXTURE_H

#include "atom.h"
#include "atom_vec_polyhedron.h"
#include "exceptions.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "pair.h"

#include <gtest/gtest.h>
#include <mpi.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

class LammpsTest : public ::testing::Test {
 protected:
  LAMMPS_NS::LAMMPS *lmp = nullptr;
  std::string home;    // working directory before the test

  // each test works in a folder of its own: ctest -j runs tests as parallel processes
  void SetUp() override
  {
    char cwd[4096];
    ASSERT_NE(getcwd(cwd, sizeof(cwd)), nullptr);
    home = cwd;
    std::string dir = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    for (char &c : dir)
      if (c == '/') c = '_';    // parameterized tests are named Test/Param
    mkdir(dir.c_str(), 0755);
    ASSERT_EQ(chdir(dir.c_str()), 0);
    start();
  }
  void TearDown() override
  {
    delete lmp;
    EXPECT_EQ(chdir(home.c_str()), 0);
  }

  void start()
  {
    delete lmp;
    const char *args[] = {"polyhedron_test", "-log", "none", "-echo", "none", "-screen", "none", nullptr};
    lmp = new LAMMPS_NS::LAMMPS(7, (char **) args, MPI_COMM_WORLD);
  }

  void command(const std::string &line) { lmp->input->one(line); }

  // the pair energy of the current state, summed over ranks (one zero-step run)
  double energy()
  {
    command("run 0 post no");
    double e = lmp->force->pair->eng_vdwl, total = 0.0;
    MPI_Allreduce(&e, &total, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return total;
  }

  // Runs the command and returns the LAMMPS error message, or "" when it succeeds.
  std::string error_of(const std::string &line)
  {
    try {
      command(line);
    } catch (LAMMPS_NS::LAMMPSException &e) {    // also the per-rank LAMMPSAbortException
      return e.what();
    }
    return "";
  }

  LAMMPS_NS::AtomVecPolyhedron *avec()
  {
    return dynamic_cast<LAMMPS_NS::AtomVecPolyhedron *>(lmp->atom->style_match("polyhedron"));
  }
};

inline std::string library() { return std::string(POLYHEDRON_POTENTIALS_DIR) + "/platonic.poly"; }

// the whole text of a file the test wrote ("" when it is missing)
inline std::string file_text(const std::string &path)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

#endif
