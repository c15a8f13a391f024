/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#ifdef MINIMIZE_CLASS
// clang-format off
MinimizeStyle(polyhedron/cg,MinPolyhedronCG);
// clang-format on
#else

#ifndef LMP_MIN_POLYHEDRON_CG_H
#define LMP_MIN_POLYHEDRON_CG_H

#include "min_polyhedron.h"

namespace LAMMPS_NS {

// The paper's scaled Polak-Ribiere conjugate gradients with its line search (Smith, Alam and
// Fisher 2010, Sec. III A and App. B) over centroids and orientations (criteria: MinPolyhedron).
class MinPolyhedronCG : public MinPolyhedron {
  friend class FixPolyhedronCGHistory;    // writes the search into restart files and reads it back

 public:
  MinPolyhedronCG(class LAMMPS *);
  ~MinPolyhedronCG() override;

  void init() override;
  void setup_style() override;
  void reset_vectors() override;
  int iterate(int) override;

 private:
  double *hx, *hu;     // search direction of the centroid and of u = D theta, 3 per atom (fix_minimize)
  double *fx, *fu;     // force and torque / D where the last line search ended
  double last_drop;    // E_(k-1) D_E^(k-1): the last iteration's energy drop (0: none yet)
  double along;        // force . direction at the start of the line search (> 0: downhill)

  struct Probe {
    double alpha, energy, slope;    // slope: f'(alpha) = -force . direction
  };
  enum class Search { FOUND, FAILED, OUT_OF_EVALUATIONS };
  Search line_search(double &at);
  Probe probe(double alpha, double &at);
  void move_along(double delta);
  double slope_here() const;
  double largest_direction_component() const;
  void steepest_descent();
  bool next_direction();
  int search(int maxiter, class FixPolyhedronCGHistory &kept);
  bool kept_force_is_the_force() const;
  class FixPolyhedronCGHistory *history() const;
};

}    // namespace LAMMPS_NS

#endif
#endif
