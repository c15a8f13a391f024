/* -*- c++ -*- ----------------------------------------------------------
   POLYHEDRON package for LAMMPS: soft frictionless rigid convex polyhedra.
   Minimization kernel (plain C++17 + Eigen, no LAMMPS types).

   The trust-region step of a quadratic model m(p) = g.p + p.H.p / 2 with a
   sparse symmetric H that may be indefinite: the minimizer of m over
   |p| <= radius (More and Sorensen 1983). Inside the region it is the
   Newton step; on its boundary it is -(H + mu I)^-1 g with the mu >= -lambda_min
   that makes |p| = radius; where g has (almost) no component along the
   lowest eigenvector (a saddle), that eigenvector is added, so a stationary
   point that is not a minimum is left along its negative curvature in a
   few steps, not by the slow growth of a damped Newton step.
------------------------------------------------------------------------- */

#ifndef POLYHEDRON_TRUST_REGION_H
#define POLYHEDRON_TRUST_REGION_H

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

namespace PolyGeom {

struct TrustRegionStep {
  Eigen::VectorXd p;           // the step
  double predicted = 0.0;      // -m(p), the energy drop the model predicts
  double shift = 0.0;          // mu of (H + mu I) p = -g
  bool boundary = false;       // radius <= |p| <= 1.25 radius (the radius is a heuristic: a few factorizations fewer)
};

// Factor of H + mu I for varying mu on one symbolic analysis; a factorization fails exactly when
// H + mu I is not positive definite. Near jamming the contact network's factor is nearly dense:
// from SUPERNODAL_ROWS rows on, CHOLMOD's supernodal Cholesky (dense BLAS blocks; Eigen's
// simplicial LDL^T took 80% of a relaxation at N = 100, 600 rows), below it Eigen's simplicial
// LDL^T (at N = 25, 150 rows, CHOLMOD's overhead made relaxations 1.9 times slower)
class ShiftedFactor {
 public:
  static constexpr Eigen::Index SUPERNODAL_ROWS = 300;
  explicit ShiftedFactor(const Eigen::SparseMatrix<double> &h);
  bool factor(double mu);    // true when H + mu I is positive definite
  double shift() const { return mu_; }
  long factorizations() const { return factorizations_; }
  bool finite() const { return finite_; }
  Eigen::VectorXd solve(const Eigen::VectorXd &b) const;

 private:
  Eigen::SparseMatrix<double> h_, identity_;    // H with its whole diagonal stored (the shift's pattern)
  bool finite_ = true, supernodal_ = false;
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> llt_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
  double mu_ = 0.0;
  long factorizations_ = 0;
};

// One Hessian and gradient, factored once; steps for any number of radii.
// zero_mode_shift: a shift below which (H + mu I) counts as singular (exact zero modes, such as a
// rigid translation of a periodic packing, keep it from being positive definite at mu = 0);
// shift_hint: where to start looking for the smallest positive-definite shift of an indefinite H
// (the previous model's shift saves factorizations)
class TrustRegionModel {
 public:
  TrustRegionModel(const Eigen::SparseMatrix<double> &hessian, const Eigen::VectorXd &gradient,
                   double zero_mode_shift, double shift_hint = 0.0);
  bool solvable() const { return solvable_; }        // false: no positive-definite shift (H not finite)
  bool indefinite() const { return indefinite_; }    // H + zero_mode_shift I is not positive definite
  // estimate of H's lowest eigenvalue if indefinite, else 0, and the smallest shift making H + mu I
  // positive definite (within 2x): both found on first use (several factorizations)
  double lowest();
  double smallest_shift();
  bool smallest_shift_known() const { return bracketed_ && smallest_step_.size(); }
  long factorizations() const { return factor_.factorizations(); }
  TrustRegionStep step(double radius);           // needs solvable()

 private:
  const Eigen::SparseMatrix<double> &h_;
  const Eigen::VectorXd &g_;
  ShiftedFactor factor_;
  double zero_mode_shift_, shift_hint_;
  bool solvable_ = false, indefinite_ = false, bracketed_ = false;
  double lowest_ = 0.0, smallest_shift_ = 0.0;
  double not_definite_ = 0.0;        // the largest shift known to leave H + mu I indefinite
  Eigen::VectorXd lowest_mode_;      // indefinite H only
  Eigen::VectorXd smallest_step_;    // -(H + smallest shift I)^-1 g
  TrustRegionStep last_boundary_;    // the last boundary step and its radius: a start for smaller ones
  double last_radius_ = 0.0;

  bool bracket_smallest_shift();
  bool boundary_from_above(double radius, double lower, TrustRegionStep &step);
  void shift_onto_boundary(double radius, TrustRegionStep &step);
  void remember_boundary(double radius, TrustRegionStep &step);
  double model_drop(const Eigen::VectorXd &p) const;
};

bool has_negative_curvature(const Eigen::SparseMatrix<double> &hessian, double below);

}    // namespace PolyGeom

#endif
