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

#include "polyhedron_trust_region.h"

#include <memory>
#include <string>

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
  int modify_param(int, char **) override;

 private:
  int ndof;                    // 6 per particle, by atom ID
  double radius;               // trust radius (2-norm over all dofs, weighted with trust diagonal)
  bigint hessians;             // Hessians built in this minimization
  bigint factorizations;       // of shifted Hessians, on rank 0
  bigint saddles;              // of them, indefinite ones
  bigint extensions;           // accepted steps stretched past the radius
  bigint saddles_left;         // states that met the criteria but were saddles
  bool indefinite;             // the last step's Hessian was
  bool hessian_current;        // gradient and Hessian are those of the current state
  bool saddle_found;           // at_saddle found the current state's Hessian indefinite
  bool factor_first;           // min_modify factor first: a Krylov model factors its Hessian at once
  enum { STRETCH_AUTO, STRETCH_RULE, STRETCH_LENGTH };
  int stretch;                 // min_modify stretch auto|rule|length
  double saddle_shift;         // rank 0: the shift of the last indefinite step, where the next search starts
  double stiffest;             // largest diagonal entry of the last Hessian
  std::vector<double> step, triplets;                // step: all dofs, everywhere
  Eigen::VectorXd gradient;                          // rank 0
  Eigen::SparseMatrix<double> hessian;               // rank 0
  double trust_floor;          // min_modify trust diagonal: no dof's weight below sqrt of it; 0: a sphere
  Eigen::VectorXd weight;                            // rank 0: each dof's weight in the trust region's norm
  Eigen::SparseMatrix<double> weighted_hessian;      // rank 0: H and g in the weighted coordinates
  Eigen::VectorXd weighted_gradient;
  bool krylov;                 // min_modify subproblem krylov: the model in a Krylov space of one factorization
  int stall_steps;             // min_modify stall: accepted steps in a row that must halve the residual or
  double stall_drop;           // lower the energy by stall_drop of itself (0 steps: never stalled)
  std::unique_ptr<PolyGeom::TrustRegionSubproblem> model;    // rank 0: the factored model of the last Hessian

  int newton_iterations(int maxiter);
  int keyword_choice(int narg, char **arg, const std::vector<std::string> &names, const char *what);
  bool next_radius_from_stretch() const;    // min_modify stretch, auto resolved for this ndof
  void gather_gradient();
  void gather_hessian();
  bool solve_step(double &predicted, double &length);
  void build_model();
  void update_radius(double rho, double length);
  void drop_model();
  void extend_step(double reach, double &residual);
  double smallest_radius() const;
  bool at_saddle();
  void move_by(double sign);
  double precision_floor();
};

}    // namespace LAMMPS_NS

#endif
#endif
