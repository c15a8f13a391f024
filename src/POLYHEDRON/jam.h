/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(jam,Jam);
// clang-format on
#else

#ifndef LMP_JAM_H
#define LMP_JAM_H

#include "command.h"

#include <initializer_list>
#include <string>
#include <vector>

namespace LAMMPS_NS {

// Drives fix jam: LAMMPS runs minimizations only from the input, so a command loops
// "strain, minimize, measure" and the fix keeps the state (and restarts it).
class Jam : public Command {
 public:
  Jam(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;

 private:
  class FixJam *fix = nullptr;
  std::string prefix;    // of the helper computes, variable and fix
  bool relative_ftol = false;    // the min style is one of POLYHEDRON's, which test fix jam's ftol

  void add_helpers();
  void remove_helpers();
  void apply_strain(double volumetric);
  void write_restart_file();
  void relax(double halt_energy, double etol);
  void note_resumed_relaxation(const struct JamRecord &record, bool went_on);
  struct JamRecord measure();
  void evaluate(std::initializer_list<const char *> tallied);
  double shear_modulus();
  std::vector<double> save_particles();
  void restore_particles(const std::vector<double> &saved);
  class Compute *helper(const std::string &name);
  double scalar_of(const std::string &id);
};

}    // namespace LAMMPS_NS

#endif
#endif
