/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(jam,FixJam);
// clang-format on
#else

#ifndef LMP_FIX_JAM_H
#define LMP_FIX_JAM_H

#include "fix.h"
#include "polyhedron_fit.h"
#include "polyhedron_protocol.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

// one relaxed state of the protocol
struct JamRecord {
  int stage;    // EXPAND for the accepted consolidated state and the expansion states
  int step;
  double phi, energy, depth;
  double z[6];    // total, vertex-face, edge-edge, edge-face, face-face, other
  double z_backbone, rattlers;    // Z without rattlers and their number (compute polyhedron/contacts)
  double pressure;
  double iterations, evaluations;    // of the relaxation that ended in this state
  double residual;                   // force-and-torque residual over the mean contact force
  double residual_floor;             // the least residual double precision allows there (0: unknown)
  int stop;                          // why the relaxation ended: a Min::MAXITER ... value
  bool undone;                       // the expansion step to this state was undone (E fell too far)
  double shear_modulus;              // G from small simple shears (keyword modulus; 0: not measured)
  const char *stop_name() const;
};

// Parameters, state and history of the jamming protocol; the jam command drives it.
class FixJam : public Fix {
 public:
  FixJam(class LAMMPS *, int, char **);
  int setmask() override { return 0; }
  void write_restart(FILE *) override;
  void restart(char *) override;

  PolyGeom::JamProtocol protocol;
  std::vector<JamRecord> history;
  double etol_consolidate, etol_expand;    // D_E that ends a relaxation, as given (-1: the paper's)
  double ftol;                             // relative residual that ends one, as given (-1: default)
  int maxiter, maxeval;      // limits of one relaxation
  std::string file;          // output prefix: <file>.csv history, <file>.json results
  int restart_every;         // write a restart file after every N-th relaxed state (0: never)
  std::string restart_file;  // its name; a '*' becomes the protocol step
  bool strained;             // the pending strain is already in the box (a restart written mid-relaxation)
  bool modulus;              // measure G of every expansion state in equilibrium (keyword modulus)

  void write_history() const;
  std::string restart_name() const;
  void write_results() const;
  // D_E of a relaxation in this stage: as given, or the paper's value for this N
  double etol(PolyGeom::JamStage stage) const;
  // the relative residual the POLYHEDRON min styles relax to
  double relative_ftol() const;
  // residual below relative_ftol() (or below what double precision allows), or no force at all
  bool in_equilibrium(const JamRecord &r) const;
  // expansion states in a row, ending with r (not yet in the history), out of equilibrium above
  // the floor: what JamProtocol::observe ends the expansion on
  int unrelaxed_run(const JamRecord &r) const;
  // fits over the equilibrium expansion states; Z_J from Z without rattlers if backbone
  PolyGeom::JammingFit fit(bool backbone = false) const;

 private:
  std::vector<double> parameter_list() const;
};

}    // namespace LAMMPS_NS

#endif
#endif
