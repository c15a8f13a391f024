/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#ifdef MINIMIZE_CLASS
// clang-format off
MinimizeStyle(polyhedron/newton,MinPolyhedronNewton);
// clang-format on
#else

#ifndef LMP_MIN_POLYHEDRON_NEWTON_H
#define LMP_MIN_POLYHEDRON_NEWTON_H

#include "min_polyhedron.h"

#include <Eigen/SparseCore>

#include <vector>

namespace LAMMPS_NS {

// Damped Newton (Levenberg-Marquardt) steps on the sparse Hessian of centroids and
// orientations: pair blocks by differences of the exact pair gradients on every rank, the
// system gathered, factored (sparse LDL^T) and solved on rank 0, the step broadcast.
class MinPolyhedronNewton : public MinPolyhedron {
 public:
  MinPolyhedronNewton(class LAMMPS *);

  void init() override;
  void setup_style() override;
  void reset_vectors() override;
  int iterate(int) override;

 private:
  int ndof;                    // 6 per particle, by atom ID
  double damping, growth;      // Levenberg-Marquardt lambda (relative to the mean diagonal) and its growth
  bigint hessians;             // Hessians built in this minimization
  double stiffest;             // largest diagonal entry of the last Hessian
  std::vector<double> gradient, step, triplets;    // gradient, step: all dofs on rank 0 (step: everywhere)
  Eigen::SparseMatrix<double> hessian;               // rank 0

  int newton_iterations(int maxiter);
  void gather_gradient();
  void gather_hessian();
  bool solve_step(double &predicted);
  void move_by(double sign);
  double precision_floor();
};

}    // namespace LAMMPS_NS

#endif
#endif
