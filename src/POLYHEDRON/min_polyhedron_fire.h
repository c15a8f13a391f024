/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#ifdef MINIMIZE_CLASS
// clang-format off
MinimizeStyle(polyhedron/fire,MinPolyhedronFire);
// clang-format on
#else

#ifndef LMP_MIN_POLYHEDRON_FIRE_H
#define LMP_MIN_POLYHEDRON_FIRE_H

#include "min_polyhedron.h"

namespace LAMMPS_NS {

// FIRE 2.0 over centroids and orientations of rigid polyhedra (criteria: MinPolyhedron).
class MinPolyhedronFire : public MinPolyhedron {
 public:
  MinPolyhedronFire(class LAMMPS *);

  void init() override;
  void setup_style() override;
  void reset_vectors() override;
  int iterate(int) override;

 private:
  double dt, dtmax, dtmin, alpha;
  bigint last_negative, ntimestep_start;
  int uphill_steps;       // consecutive steps with P = F.v <= 0
  bool fresh;             // velocities still to be zeroed (set up, not yet iterated)
  double *v, *w;          // velocity of the centroid and of u = D theta, 3 per atom (fix_minimize)
  double sums[5];         // global F.v, v.v, F.F, sum |F_ij|, touching pairs of the current state

  void reduce_state();
  double residual() const;
  void step_back_half();
  void zero_velocities();
  double largest_speed() const;
  void advance(double step, double dtv, bool mix, double scale_v, double scale_f);
};

}    // namespace LAMMPS_NS

#endif
#endif
