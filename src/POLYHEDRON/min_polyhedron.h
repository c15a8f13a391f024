/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#ifndef LMP_MIN_POLYHEDRON_H
#define LMP_MIN_POLYHEDRON_H

#include "min.h"

namespace LAMMPS_NS {

// What the POLYHEDRON minimizers share: they move centroids and orientations themselves
// (q <- exp(theta) q at the current orientation, u = D theta as the coordinate, D the
// bounding-sphere diameter, torque / D its force), measure forces with torques, and stop when
// every criterion given holds: the paper's relative energy change D_E = |E_k - E_(k-1)| / E_(k-1)
// below etol (if etol > 0) and the force-and-torque residual relative to the mean contact force
// below ftol (if ftol > 0). LAMMPS's own styles stop at the first criterion that holds.
class MinPolyhedron : public Min {
 public:
  MinPolyhedron(class LAMMPS *);
  void init() override;
  double fnorm_sqr() override;
  double fnorm_inf() override;
  double fnorm_max() override;
  // the relative residual that double-precision coordinates allow at the final state (0: not estimated)
  double residual_floor() const { return floor_estimate; }
  // the last minimization went on with a search that a restart file kept (not started afresh)
  bool search_resumed() const { return resumed_search; }

 protected:
  // energy changes this small relative to the energy are rounding, not a trend (near jamming the
  // overlap volumes' rounding reaches a few 1e-12 of the energy)
  static constexpr double ENERGY_RESOLUTION = 1.0e-11;

  class PairPolyhedronOverlap *pair;
  double floor_estimate;
  bool resumed_search = false;

  void rotate_by(int i, const double *rate, double step);
  // global sums of |gradient|^2 and of the contact forces, and the relative residual from them
  double relative_residual();
  // the stopping test after a step that went from energy `before` to `after`; a residual below
  // `floor` (what the coordinates' precision allows) counts as below ftol, a relative energy change
  // below `energy_resolution` (what the energy's rounding allows) as below etol
  bool converged(double before, double after, double residual, double floor = 0.0,
                 double energy_resolution = 0.0) const;
  int converged_code() const;
  // every overlap V / (V_i + V_j) is below DBL_EPSILON: the energy is zero to precision
  bool overlaps_below_precision();
  // after a step that did not converge: ZEROFORCE, MAXEVAL or KEEP_GOING, and thermo/dump output
  static constexpr int KEEP_GOING = -1;
  int finish_step(bigint ntimestep);
};

}    // namespace LAMMPS_NS

#endif
