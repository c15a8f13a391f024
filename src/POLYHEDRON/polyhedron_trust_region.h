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

   Two ways to solve it: TrustRegionModel, exactly, by Newton's iteration
   on the shift (one factorization of H + mu I per try); KrylovTrustRegionModel,
   in the span of g, M^-1 g, M^-2 g, ... for a factored M = H + sigma I
   (a rational Krylov space: it holds the Newton step, the steepest descent
   and the soft modes that decide the boundary steps), where every radius is
   a small dense problem; it grows until the full residual of the step is
   below KRYLOV_TOLERANCE of |g|. Where the step's shift mu lies far from
   the pole sigma, powers of M^-1 resolve it slowly (near jamming, 40
   vectors left residuals of 0.2 |g|, and relaxations stalled that the
   exact solver finished); the pole then moves to mu, whose first vector,
   (H + mu I)^-1 of the residual, would alone make the step exact.
------------------------------------------------------------------------- */

#ifndef POLYHEDRON_TRUST_REGION_H
#define POLYHEDRON_TRUST_REGION_H

#include <Eigen/CholmodSupport>
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <memory>

namespace PolyGeom {

struct TrustRegionStep {
  Eigen::VectorXd p;           // the step
  double predicted = 0.0;      // -m(p), the energy drop the model predicts
  double shift = 0.0;          // mu of (H + mu I) p = -g
  bool boundary = false;       // radius <= |p| <= 1.25 radius (the radius is a heuristic: a few factorizations fewer)
  bool resolved = true;        // Krylov: |(H + mu I) p + g| met KRYLOV_TOLERANCE of |g|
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

// What the minimizer asks of a trust-region model of one Hessian and gradient.
class TrustRegionSubproblem {
 public:
  virtual ~TrustRegionSubproblem() = default;
  virtual bool solvable() const = 0;      // false: no positive-definite shift (H not finite)
  // H + zero_mode_shift I is not positive definite (an unfactored Krylov model: its space has
  // negative curvature)
  virtual bool indefinite() const = 0;
  // a positive-definite shift within 2x of the smallest, where known without more factorizations
  virtual bool smallest_shift_known() const = 0;
  virtual double smallest_shift() = 0;
  virtual long factorizations() const = 0;
  virtual TrustRegionStep step(double radius) = 0;    // needs solvable()
};

// One Hessian and gradient, factored once; steps for any number of radii.
// zero_mode_shift: a shift below which (H + mu I) counts as singular (exact zero modes, such as a
// rigid translation of a periodic packing, keep it from being positive definite at mu = 0);
// shift_hint: where to start looking for the smallest positive-definite shift of an indefinite H
// (the previous model's shift saves factorizations)
class TrustRegionModel : public TrustRegionSubproblem {
 public:
  TrustRegionModel(const Eigen::SparseMatrix<double> &hessian, const Eigen::VectorXd &gradient,
                   double zero_mode_shift, double shift_hint = 0.0);
  bool solvable() const override { return solvable_; }
  bool indefinite() const override { return indefinite_; }
  // estimate of H's lowest eigenvalue if indefinite, else 0, and the smallest shift making H + mu I
  // positive definite (within 2x): both found on first use (several factorizations)
  double lowest();
  double smallest_shift() override;
  bool smallest_shift_known() const override { return bracketed_ && smallest_step_.size(); }
  long factorizations() const override { return factor_.factorizations(); }
  TrustRegionStep step(double radius) override;

 private:
  const Eigen::SparseMatrix<double> &h_;
  const Eigen::VectorXd &g_;
  ShiftedFactor factor_;
  double zero_mode_shift_, shift_hint_;
  double scale_ = 1.0;                      // H's mean positive diagonal entry
  int products_ = 0;                        // vectors of the space from products by H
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
};

// The same subproblem in a rational Krylov space of factored H + sigma I: first sigma = mu_0 (the
// zero-mode shift, or for an indefinite H the first positive-definite one up in decades from the
// last Hessian's), with H's lowest mode (inverse iteration) added where H is indefinite; after
// POLE_PATIENCE vectors of one pole that leave a step unresolved, the step's shift (at most
// MAX_POLES poles in all). H is factored only when a step needs it: the space starts as the
// polynomial Krylov space of g (products by H, no factorization), which resolves the short steps
// of a small radius, whose shift mu makes H + mu I well conditioned (near jamming most steps);
// a step whose shift is below PRODUCT_SHIFT of H's mean diagonal, or that PRODUCT_PATIENCE
// products leave unresolved, has the first pole factored. Later, products also grow the space
// first for a step whose shift is above both that bound and the pole.
class KrylovTrustRegionModel : public TrustRegionSubproblem {
 public:
  // the step's residual |(H + mu I) p + g| this far below |g| ends the space's growth
  static constexpr double KRYLOV_TOLERANCE = 1.0e-3;
  static constexpr int KRYLOV_MAX = 80;    // largest space
  static constexpr int POLE_PATIENCE = 8;
  static constexpr int MAX_POLES = 4;
  // products by H: at most PRODUCT_PATIENCE per step and PRODUCT_MAX per space, for steps whose
  // shift is at least PRODUCT_SHIFT of H's mean diagonal (measured at N = 2000 near jamming: from
  // 0.05 on resolved within 42 products, at 0.026 not within 60) once PRODUCT_PROBE of them have
  // estimated it
  static constexpr int PRODUCT_PATIENCE = 24;
  static constexpr int PRODUCT_MAX = 40;
  static constexpr int PRODUCT_PROBE = 3;
  static constexpr double PRODUCT_SHIFT = 0.05;
  // factor_first: factor H at once, and every step meets the global optimality conditions to
  // the tolerance; otherwise products first (a step the polynomial space resolves may miss
  // negative curvature that g has no component along, as at a saddle: there factor first)
  KrylovTrustRegionModel(const Eigen::SparseMatrix<double> &hessian, const Eigen::VectorXd &gradient,
                         double zero_mode_shift, double shift_hint = 0.0, bool factor_first = true);
  bool solvable() const override { return solvable_; }
  // where H was not factored: the space's own negative curvature
  bool indefinite() const override;
  bool smallest_shift_known() const override { return factored(); }
  double smallest_shift() override { return shift_; }
  long factorizations() const override { return factor_ ? factor_->factorizations() : 0; }
  TrustRegionStep step(double radius) override;
  int dimension() const { return dimension_; }

 private:
  const Eigen::SparseMatrix<double> &h_;
  const Eigen::VectorXd &g_;
  std::unique_ptr<ShiftedFactor> factor_;    // made at the first pole
  double zero_mode_shift_, shift_hint_;
  double scale_ = 0.0;                      // H's mean positive diagonal entry
  int products_ = 0;                        // vectors of the space from products by H
  bool solvable_ = false, indefinite_ = false, exhausted_ = false;
  bool unfactorable_ = false;               // no shift made H + mu I positive definite
  double shift_ = 0.0;                      // mu_0
  double pole_ = 0.0;                       // sigma, the shift of factor_ now
  int dimension_ = 0, poles_ = 1, pole_vectors_ = 0;    // vectors from the present pole
  Eigen::MatrixXd basis_, h_basis_;         // orthonormal columns Q and H Q, KRYLOV_MAX wide
  Eigen::VectorXd newest_;                  // the last vector of g's Krylov sequence
  Eigen::MatrixXd projected_;               // Q^T H Q in its top left dimension_ x dimension_ block
  Eigen::VectorXd projected_gradient_;      // Q^T g in its first dimension_ entries
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen_;

  void orthogonalize(Eigen::VectorXd &v) const;
  void add_direction(const Eigen::VectorXd &unit);
  bool extend_with(Eigen::VectorXd v);
  bool factored() const { return factor_ && !unfactorable_; }
  bool space_curved() const;
  bool factor_first_pole();
  bool grow();
  bool grow_by_product();
  bool move_pole(double mu, const Eigen::VectorXd &residual);
  Eigen::VectorXd subspace_step(double radius, double &mu, bool &boundary) const;
};

// the mean of H's positive diagonal entries (1 where there are none): its scale
double mean_positive_diagonal(const Eigen::SparseMatrix<double> &hessian);

// -m(p) = -(g.p + p.H.p / 2): the energy drop the quadratic model predicts for step p
double model_drop(const Eigen::SparseMatrix<double> &hessian, const Eigen::VectorXd &gradient,
                  const Eigen::VectorXd &p);

bool has_negative_curvature(const Eigen::SparseMatrix<double> &hessian, double below);

}    // namespace PolyGeom

#endif
