// Torques the way LAMMPS's force-style harness checks forces (it never checks torques): the scene
// of tests/force-styles/in.polyhedron, torques at step 0 and after a 4-step fix nve run, for newton
// on and off, after read_restart and after read_data, all against one reference file.
// POLYHEDRON_WRITE_REFERENCE=1 rewrites that file from the newton-on values.
#include "lammps_fixture.h"

#include "force.h"
#include "pair.h"

#include <gmock/gmock.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

namespace {

using Torques = std::map<int, std::array<double, 3>>;
const std::string INPUT_DIR = std::string(POLYHEDRON_SOURCE_DIR) + "/tests/force-styles";
const std::string REFERENCE = INPUT_DIR + "/torques-polyhedron_overlap.txt";
const double EPSILON = 5e-13;    // relative to the largest torque, as the harness's epsilon

struct Reference {
  Torques init, run;
};

Reference read_reference()
{
  Reference r;
  std::ifstream in(REFERENCE);
  std::string block;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    int tag;
    std::array<double, 3> t;
    if (line == "init_torques:" || line == "run_torques:") block = line;
    else if (words >> tag >> t[0] >> t[1] >> t[2]) (block == "init_torques:" ? r.init : r.run)[tag] = t;
  }
  return r;
}

void write_reference(const Reference &r)
{
  std::ofstream out(REFERENCE);
  out << "# pair_style polyhedron/overlap torques for tests/force-styles/in.polyhedron (newton on)\n";
  for (const auto &[name, block] : {std::pair{"init_torques:", &r.init}, std::pair{"run_torques:", &r.run}}) {
    out << name << "\n";
    for (const auto &[tag, t] : *block) out << fmt::format("{} {:.17e} {:.17e} {:.17e}\n", tag, t[0], t[1], t[2]);
  }
}

}    // namespace

class TorqueHarness : public LammpsTest {
 protected:
  void scene(const std::string &newton, const std::string &data_file = INPUT_DIR + "/data.polyhedron")
  {
    command("variable newton_pair index " + newton);
    command("variable input_dir index " + INPUT_DIR);
    command("variable data_file index " + data_file);
    lmp->input->file((INPUT_DIR + "/in.polyhedron").c_str());
    command("pair_coeff * * 1.0");
  }

  Torques torques()
  {
    Torques t;
    for (int i = 0; i < lmp->atom->nlocal; i++)
      for (int k = 0; k < 3; k++) t[lmp->atom->tag[i]][k] = lmp->atom->torque[i][k];
    return t;
  }

  void run4()
  {
    command("fix 1 all nve");
    command("run 4 post no");
  }

  static void expect_same(const Torques &got, const Torques &want, const std::string &what)
  {
    ASSERT_EQ(got.size(), want.size()) << what;
    double scale = 0.0;
    for (const auto &entry : want)
      for (double c : entry.second) scale = std::max(scale, std::abs(c));
    ASSERT_GT(scale, 0.0) << what << ": the scene has no torques";
    for (const auto &[tag, t] : want)
      for (int k = 0; k < 3; k++) EXPECT_NEAR(got.at(tag)[k], t[k], EPSILON * scale) << what << ", atom " << tag;
  }
};

TEST_F(TorqueHarness, TorquesMatchTheReferenceForNewtonOnOffRestartAndDataFile)
{
  scene("on");
  command("run 0 post no");
  Reference now;
  now.init = torques();
  command("write_restart harness.restart");
  command("write_data harness.data pair ii");
  run4();
  now.run = torques();
  if (std::getenv("POLYHEDRON_WRITE_REFERENCE")) write_reference(now);
  const Reference ref = read_reference();
  ASSERT_EQ(ref.init.size(), 10u) << "no reference in " << REFERENCE;
  expect_same(now.init, ref.init, "init (newton on)");
  expect_same(now.run, ref.run, "run (newton on)");

  start();
  scene("off");
  command("run 0 post no");
  expect_same(torques(), ref.init, "init (newton off)");
  run4();
  expect_same(torques(), ref.run, "run (newton off)");

  for (const char *newton : {"on", "off"}) {
    start();
    command(std::string("newton ") + newton);
    command("read_restart harness.restart");
    command("run 0 post no");
    expect_same(torques(), ref.init, std::string("after read_restart, newton ") + newton);
  }

  start();
  scene("on", "harness.data");
  command("run 0 post no");
  expect_same(torques(), ref.init, "after write_data/read_data");
}
