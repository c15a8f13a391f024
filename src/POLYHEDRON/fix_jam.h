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
  double pressure;
  double iterations;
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
  double etol;               // relative energy change that ends a relaxation (D_E)
  int maxiter, maxeval;      // limits of one relaxation
  std::string file;          // output prefix: <file>.csv history, <file>.json results
  int restart_every;         // write a restart file after every N-th relaxed state (0: never)
  std::string restart_file;  // its name; a '*' becomes the protocol step
  bool strained;             // the pending strain is already in the box (a restart written mid-relaxation)

  void write_history() const;
  std::string restart_name() const;
  void write_results() const;
  PolyGeom::JammingFit fit() const;
};

}    // namespace LAMMPS_NS

#endif
#endif
