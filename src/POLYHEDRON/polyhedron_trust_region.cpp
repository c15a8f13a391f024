/* ----------------------------------------------------------------------
   POLYHEDRON package for LAMMPS: soft frictionless rigid convex polyhedra.
   Minimization kernel (plain C++17 + Eigen, no LAMMPS types).
------------------------------------------------------------------------- */

#include "polyhedron_trust_region.h"

#include <cfloat>
#include <cmath>
#include <random>
#ifdef _OPENMP
#include <omp.h>
#endif

namespace PolyGeom {

namespace {

using Sparse = Eigen::SparseMatrix<double>;

// shifts are tried in decades up to this many times the zero-mode shift
constexpr int SHIFT_DECADES = 40;
// the bracket on -lambda_min is narrowed to this ratio before inverse iteration
constexpr double BRACKET_RATIO = 2.0;
constexpr int INVERSE_ITERATIONS = 16;
constexpr int SECULAR_ITERATIONS = 30;
// how far above -lowest (the Rayleigh quotient of the lowest mode) the smallest shift is tried
constexpr double CLOSEST_SHIFT_MARGIN = 1.0e-6;
// a boundary step may be this much longer than the radius
constexpr double BOUNDARY_SLACK = 1.25;
// a Krylov vector that keeps less than this of its length after orthogonalization adds nothing
constexpr double INVARIANT_RATIO = 1.0e-12;
constexpr int BISECTIONS = 200;
// a pole within this fraction of the present one is the same pole
constexpr double POLE_RESOLUTION = 0.1;

// CHOLMOD (SuiteSparse 5) runs the scatter loops of its supernodal factorization on a hard-coded 4
// OpenMP threads whatever OMP_NUM_THREADS says; beside other MPI ranks on the same cores that is
// contention, not speed (measured: a 600-dof relaxation 2x slower). While one lives, parallel
// regions run on the calling thread alone.
class SerialOpenMP {
 public:
#ifdef _OPENMP
  SerialOpenMP() : levels_(omp_get_max_active_levels()) { omp_set_max_active_levels(0); }
  ~SerialOpenMP() { omp_set_max_active_levels(levels_); }

 private:
  int levels_;
#endif
};

// the smallest shift (within BRACKET_RATIO) that makes H + mu I positive definite, factored, and a
// lower bound on it; the search starts in decades from hint (the last step's shift, which near a
// saddle changes little); false when no shift below SHIFT_DECADES decades above zero_mode_shift works
bool bracket_lowest_shift(ShiftedFactor &factor, double zero_mode_shift, double hint, double &lower, double &upper)
{
  const double largest = zero_mode_shift * std::pow(10.0, SHIFT_DECADES);
  upper = std::min(std::max(hint, 10.0 * zero_mode_shift), largest);
  if (factor.factor(upper)) {
    lower = upper / 10.0;
    while (lower > zero_mode_shift && factor.factor(lower)) {
      upper = lower;
      lower /= 10.0;
    }
    lower = std::max(lower, zero_mode_shift);
  } else {
    do {
      lower = upper;
      upper *= 10.0;
      if (upper > largest) return false;
    } while (!factor.factor(upper));
  }
  while (upper > BRACKET_RATIO * lower) {
    const double middle = std::sqrt(lower * upper);
    if (factor.factor(middle))
      upper = middle;
    else
      lower = middle;
  }
  return factor.factor(upper);
}

// Newton's step on 1/|p(mu)| - 1/radius from the shift mu with step p, q = (H + mu I)^-1 p
double secular_newton(double mu, const Eigen::VectorXd &p, const Eigen::VectorXd &q, double radius)
{
  const double length = p.norm();
  return mu + (length * length / p.dot(q)) * (length - radius) / radius;
}

// the shift that splits a bracket: geometric while it spans more than 4x, else the middle
double split(double lower, double upper)
{
  return upper > 4.0 * lower ? std::sqrt(lower * upper) : 0.5 * (lower + upper);
}

// lowest eigenvector of H by inverse iteration on the factored H + upper I (upper just above
// -lambda_min, so the lowest mode dominates after a few solves); its Rayleigh quotient in lowest
Eigen::VectorXd lowest_mode(const Sparse &h, const ShiftedFactor &factor, double &lowest)
{
  // fixed seed: the same step on every run and rank count
  std::mt19937 generator(12345);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::VectorXd v(h.rows());
  for (Eigen::Index k = 0; k < v.size(); k++) v[k] = uniform(generator);
  v.normalize();
  for (int n = 0; n < INVERSE_ITERATIONS; n++) v = factor.solve(v).normalized();
  lowest = v.dot(h * v);
  return v;
}

}    // namespace

ShiftedFactor::ShiftedFactor(const Sparse &h) : identity_(h.rows(), h.cols())
{
  identity_.setIdentity();
  // an explicit zero diagonal: a particle without contacts has an empty row, which the shift fills
  h_ = h + 0.0 * identity_;
  finite_ = h_.coeffs().allFinite();
  supernodal_ = h.rows() >= SUPERNODAL_ROWS;
  if (supernodal_) {
    // a failed factorization is an answer here (not positive definite), not a warning to print
    llt_.cholmod().print = 0;
    SerialOpenMP serial;
    llt_.analyzePattern(h_);
  } else {
    ldlt_.analyzePattern(h_);
  }
}

bool ShiftedFactor::factor(double mu)
{
  mu_ = mu;
  if (!finite_) return false;
  factorizations_++;
  if (supernodal_) {
    SerialOpenMP serial;
    llt_.setShift(mu);
    llt_.factorize(h_);
    return llt_.info() == Eigen::Success;
  }
  ldlt_.factorize(h_ + mu * identity_);
  return ldlt_.info() == Eigen::Success && ldlt_.vectorD().minCoeff() > 0.0;
}

Eigen::VectorXd ShiftedFactor::solve(const Eigen::VectorXd &b) const
{
  if (supernodal_) {
    SerialOpenMP serial;
    return llt_.solve(b);
  }
  return ldlt_.solve(b);
}

double mean_positive_diagonal(const Sparse &hessian)
{
  const Eigen::VectorXd diagonal = hessian.diagonal();
  const Eigen::Index positive = (diagonal.array() > 0.0).count();
  return positive ? diagonal.cwiseMax(0.0).sum() / (double) positive : 1.0;
}

double model_drop(const Sparse &hessian, const Eigen::VectorXd &gradient, const Eigen::VectorXd &p)
{
  return -(gradient.dot(p) + 0.5 * p.dot(hessian * p));
}

bool has_negative_curvature(const Sparse &hessian, double below)
{
  ShiftedFactor factor(hessian);
  return !factor.factor(below);
}

TrustRegionModel::TrustRegionModel(const Sparse &hessian, const Eigen::VectorXd &gradient, double zero_mode_shift,
                                   double shift_hint) :
    h_(hessian), g_(gradient), factor_(hessian), zero_mode_shift_(zero_mode_shift), shift_hint_(shift_hint)
{
  if (factor_.factor(zero_mode_shift)) {
    smallest_shift_ = zero_mode_shift;
    smallest_step_ = factor_.solve(-g_);
    bracketed_ = true;
    solvable_ = true;
  } else {
    indefinite_ = true;
    not_definite_ = zero_mode_shift;
    // the smallest admissible shift waits until a step needs it (bracket_smallest_shift)
    solvable_ = factor_.finite();
  }
}

// the smallest shift that makes H + mu I positive definite, the lowest mode and the step of that
// shift: several factorizations, which only the hard case (and radii so large that the boundary
// shift comes close to -lambda_min) need
bool TrustRegionModel::bracket_smallest_shift()
{
  if (bracketed_) return smallest_step_.size() > 0;
  bracketed_ = true;
  double lower = 0.0, upper = 0.0;
  if (!bracket_lowest_shift(factor_, zero_mode_shift_, shift_hint_, lower, upper)) return false;
  lowest_mode_ = lowest_mode(h_, factor_, lowest_);
  // the Rayleigh quotient puts -lambda_min just below -lowest: a shift barely above it is the
  // smallest admissible one (the bracket alone may be 2x off, and then a step inside the
  // region would be taken for the hard case)
  const double closest = std::max(lower, -lowest_) * (1.0 + CLOSEST_SHIFT_MARGIN);
  if (closest < upper && factor_.factor(closest))
    upper = closest;
  else if (!factor_.factor(upper))
    return false;
  smallest_shift_ = upper;
  smallest_step_ = factor_.solve(-g_);
  return true;
}

double TrustRegionModel::lowest()
{
  if (indefinite_) bracket_smallest_shift();
  return lowest_;
}

double TrustRegionModel::smallest_shift()
{
  bracket_smallest_shift();
  return smallest_shift_;
}

// p on the boundary: Newton's iteration on 1/|p(mu)| - 1/radius, which from a mu with |p| > radius
// rises monotonically to the root (More and Sorensen)
void TrustRegionModel::shift_onto_boundary(double radius, TrustRegionStep &step)
{
  for (int n = 0; n < SECULAR_ITERATIONS && step.p.norm() > BOUNDARY_SLACK * radius; n++) {
    if (factor_.shift() != step.shift && !factor_.factor(step.shift)) break;
    const double next = secular_newton(step.shift, step.p, factor_.solve(step.p), radius);
    if (!(next > step.shift) || !factor_.factor(next)) break;
    step.shift = next;
    step.p = factor_.solve(-g_);
  }
  step.boundary = true;
}

// p on the boundary from a shift above the root, none below `lower` (a shift known not to be
// positive definite, or the smallest admissible one): |g| / radius would be the root for H = 0,
// and a smaller radius' boundary shift lies right of this radius' root. A shift right of the root
// has |p| < radius; Newton's iteration from there overshoots to the left, into the region the
// monotone iteration finishes from, unless it passes lower or -lambda_min (the factorization
// fails), where the bracket is split. False where the bracket closes without a root (the hard
// case, or rounding): the caller then starts from the smallest admissible shift.
bool TrustRegionModel::boundary_from_above(double radius, double lower, TrustRegionStep &step)
{
  double upper = HUGE_VAL;
  double mu = last_boundary_.p.size() ? last_boundary_.shift : std::max(g_.norm() / radius, 2.0 * lower);
  for (int n = 0; n < SECULAR_ITERATIONS && upper > (1.0 + CLOSEST_SHIFT_MARGIN) * lower; n++) {
    if (!factor_.factor(mu)) {
      lower = std::max(lower, mu);
      if (indefinite_) not_definite_ = std::max(not_definite_, mu);
      mu = std::isfinite(upper) ? split(lower, upper) : 10.0 * mu;
      continue;
    }
    step.shift = mu;
    step.p = factor_.solve(-g_);
    if (step.p.norm() >= radius) {
      shift_onto_boundary(radius, step);
      return step.p.norm() <= BOUNDARY_SLACK * radius;
    }
    upper = mu;
    const double next = secular_newton(mu, step.p, factor_.solve(step.p), radius);
    mu = next > lower ? next : split(lower, upper);
  }
  return false;
}

TrustRegionStep TrustRegionModel::step(double radius)
{
  TrustRegionStep step;
  if (last_boundary_.p.size() && last_radius_ >= radius) {
    // a boundary step of a larger radius has a smaller shift: still left of this radius' root
    step = last_boundary_;
    shift_onto_boundary(radius, step);
    remember_boundary(radius, step);
    return step;
  }
  if (!bracketed_) {
    if (boundary_from_above(radius, not_definite_, step)) {
      remember_boundary(radius, step);
      return step;
    }
    step = TrustRegionStep();
  }
  if (!bracket_smallest_shift()) {
    step.p = Eigen::VectorXd::Zero(g_.size());
    return step;
  }
  step.shift = smallest_shift_;
  step.p = smallest_step_;
  if (step.p.norm() > radius) {
    // a growing radius: from the last (smaller) radius' shift down, else up from the smallest
    if (!(last_boundary_.p.size() && boundary_from_above(radius, smallest_shift_, step))) {
      step.shift = smallest_shift_;
      step.p = smallest_step_;
      shift_onto_boundary(radius, step);
    }
    remember_boundary(radius, step);
    return step;
  }
  if (lowest_mode_.size()) {
    // the hard case: even with the smallest admissible shift the step stays inside, so go to the
    // boundary along the lowest mode, in whichever direction the model prefers
    const double along = step.p.dot(lowest_mode_);
    const double root = std::sqrt(along * along + radius * radius - step.p.squaredNorm());
    const Eigen::VectorXd forward = step.p + (-along + root) * lowest_mode_;
    const Eigen::VectorXd backward = step.p + (-along - root) * lowest_mode_;
    step.p = model_drop(h_, g_, forward) >= model_drop(h_, g_, backward) ? forward : backward;
    step.boundary = true;
  }
  step.predicted = model_drop(h_, g_, step.p);
  return step;
}

void TrustRegionModel::remember_boundary(double radius, TrustRegionStep &step)
{
  step.predicted = model_drop(h_, g_, step.p);
  last_boundary_ = step;
  last_radius_ = radius;
}

/* ---------------------------------------------------------------------- */

KrylovTrustRegionModel::KrylovTrustRegionModel(const Sparse &hessian, const Eigen::VectorXd &gradient,
                                               double zero_mode_shift, double shift_hint, bool factor_first) :
    h_(hessian), g_(gradient), zero_mode_shift_(zero_mode_shift), shift_hint_(shift_hint)
{
  if (!hessian.coeffs().allFinite()) return;
  solvable_ = true;
  scale_ = mean_positive_diagonal(hessian);
  const Eigen::Index n = g_.size();
  basis_.resize(n, KRYLOV_MAX);
  h_basis_.resize(n, KRYLOV_MAX);
  projected_.setZero(KRYLOV_MAX, KRYLOV_MAX);
  projected_gradient_.setZero(KRYLOV_MAX);
  const double length = g_.norm();
  if (!(length > 0.0)) return;
  add_direction(g_ / length);
  newest_ = basis_.col(0);
  if (factor_first) factor_first_pole();
}

bool KrylovTrustRegionModel::indefinite() const
{
  return factored() ? indefinite_ : space_curved();
}

// negative curvature in the space, which says that H + mu_0 I is not positive definite (a Ritz
// value is never below H's lowest eigenvalue)
bool KrylovTrustRegionModel::space_curved() const
{
  return dimension_ > 0 && eigen_.eigenvalues()[0] < -zero_mode_shift_;
}

// the first pole sigma = mu_0 factored, M^-1 g and (H indefinite) H's lowest mode added; false
// where no shift up to SHIFT_DECADES decades makes H + mu I positive definite
bool KrylovTrustRegionModel::factor_first_pole()
{
  factor_ = std::make_unique<ShiftedFactor>(h_);
  shift_ = zero_mode_shift_;
  if (space_curved() || !factor_->factor(shift_)) {
    // any positive-definite shift will do: up in decades from the last Hessian's
    indefinite_ = true;
    const double largest = zero_mode_shift_ * std::pow(10.0, SHIFT_DECADES);
    for (shift_ = std::max(shift_hint_, 10.0 * zero_mode_shift_); !factor_->factor(shift_); shift_ *= 10.0)
      if (shift_ > largest) {
        unfactorable_ = true;
        return false;
      }
  }
  pole_ = shift_;
  pole_vectors_ = 0;
  grow();    // M^-1 g: the Newton step of a positive-definite H
  // a gradient with no component along the negative curvature (a saddle) never brings it into
  // the space: inverse iteration on the factored M supplies it
  if (indefinite_ && dimension_ < KRYLOV_MAX) {
    double lowest = 0.0;
    Eigen::VectorXd mode = lowest_mode(h_, *factor_, lowest);
    orthogonalize(mode);
    const double left = mode.norm();
    if (left > INVARIANT_RATIO) add_direction(mode / left);
  }
  return true;
}

// v minus its projection on the basis, twice (classical Gram-Schmidt, reorthogonalized)
void KrylovTrustRegionModel::orthogonalize(Eigen::VectorXd &v) const
{
  const auto q = basis_.leftCols(dimension_);
  for (int pass = 0; pass < 2; pass++) v -= q * (q.transpose() * v);
}

// a unit vector orthogonal to the basis joins it: one new row and column of Q^T H Q (rebuilding
// the whole projection at every size cost O(n d^3) per model, a third of a 2400-dof step)
void KrylovTrustRegionModel::add_direction(const Eigen::VectorXd &unit)
{
  const int d = dimension_;
  basis_.col(d) = unit;
  h_basis_.col(d) = h_ * unit;
  const Eigen::VectorXd column = basis_.leftCols(d + 1).transpose() * h_basis_.col(d);
  projected_.col(d).head(d + 1) = column;
  projected_.row(d).head(d + 1) = column.transpose();
  projected_gradient_[d] = unit.dot(g_);
  dimension_ = d + 1;
  eigen_.compute(projected_.topLeftCorner(dimension_, dimension_));
}

// v, orthogonalized against the basis, joins it as the newest vector of the sequence; false where
// it keeps (almost) nothing of its length
bool KrylovTrustRegionModel::extend_with(Eigen::VectorXd v)
{
  const double before = v.norm();
  orthogonalize(v);
  const double after = v.norm();
  if (!(after > INVARIANT_RATIO * before)) return false;
  newest_ = v / after;
  add_direction(newest_);
  pole_vectors_++;
  return true;
}

// the next vector of g's sequence, M^-1 times the last one; false when the space is full or
// invariant (then its steps are exact)
bool KrylovTrustRegionModel::grow()
{
  if (exhausted_ || dimension_ == 0 || dimension_ == KRYLOV_MAX) return false;
  if (extend_with(factor_->solve(newest_))) return true;
  exhausted_ = true;
  return false;
}

// H times the space's last vector, orthogonalized, joins it (a polynomial Krylov vector); false
// when the space is full or invariant
bool KrylovTrustRegionModel::grow_by_product()
{
  if (dimension_ == 0 || dimension_ == KRYLOV_MAX || products_ == PRODUCT_MAX) return false;
  Eigen::VectorXd v = h_basis_.col(dimension_ - 1);
  const double before = v.norm();
  orthogonalize(v);
  const double after = v.norm();
  if (!(after > INVARIANT_RATIO * before)) return false;
  add_direction(v / after);
  products_++;
  return true;
}

// the pole moves to the shift mu of an unresolved step (where H + mu I is not positive definite,
// the projection having missed some of H's negative curvature: up in doublings until it is, at
// most to the present pole) and (H + mu I)^-1 of the step's residual joins the space; false where
// no pole is left, the space is full, or the pole would not move
bool KrylovTrustRegionModel::move_pole(double mu, const Eigen::VectorXd &residual)
{
  if (poles_ == MAX_POLES || dimension_ == KRYLOV_MAX) return false;
  double sigma = std::max(mu, zero_mode_shift_);
  if (std::fabs(sigma - pole_) <= POLE_RESOLUTION * pole_) return false;
  while (!factor_->factor(sigma)) {
    sigma *= 2.0;
    if (sigma >= pole_) {
      factor_->factor(pole_);    // positive definite: the pole it was
      poles_ = MAX_POLES;
      return false;
    }
  }
  pole_ = sigma;
  poles_++;
  pole_vectors_ = 0;
  if (!extend_with(factor_->solve(residual))) return false;
  exhausted_ = false;
  return true;
}

// the trust-region step of the projected model, in basis coordinates, and its shift: interior
// where the projection plus the zero-mode shift is positive definite and its Newton step fits,
// else on the boundary, where |h(mu)| falls monotonically in mu above the lowest eigenvalue's
// negative (bisection: every evaluation is a sum over the basis)
Eigen::VectorXd KrylovTrustRegionModel::subspace_step(double radius, double &mu, bool &boundary) const
{
  const Eigen::VectorXd &lambda = eigen_.eigenvalues();    // ascending
  const Eigen::MatrixXd &v = eigen_.eigenvectors();
  const Eigen::VectorXd c = v.transpose() * projected_gradient_.head(dimension_);
  const int d = (int) lambda.size();
  // coordinates of -(T + m I)^-1 b along the eigenvectors (none where lambda + m is not positive)
  auto coordinates = [&](double m) {
    Eigen::VectorXd w = Eigen::VectorXd::Zero(d);
    for (int i = 0; i < d; i++)
      if (lambda[i] + m > 0.0) w[i] = -c[i] / (lambda[i] + m);
    return w;
  };
  const double lowest_shift = std::max(zero_mode_shift_, -lambda[0]);
  boundary = false;
  mu = lowest_shift;
  if (lambda[0] + zero_mode_shift_ > 0.0) {
    const Eigen::VectorXd w = coordinates(mu);
    if (w.norm() <= radius) return v * w;    // the Newton step
  } else {
    // still inside at the smallest shift distinguishable from -lambda_min: the (nearly) hard
    // case, to the boundary along the lowest mode, whichever way the model prefers
    Eigen::VectorXd w = coordinates(lowest_shift * (1.0 + 4.0 * DBL_EPSILON));
    if (w.norm() <= radius) {
      const double reach = std::sqrt(radius * radius - w.squaredNorm());
      auto drop = [&](const Eigen::VectorXd &x) { return -(c.dot(x) + 0.5 * x.dot(lambda.cwiseProduct(x))); };
      Eigen::VectorXd forward = w, backward = w;
      forward[0] += reach;
      backward[0] -= reach;
      boundary = true;
      return v * (drop(forward) >= drop(backward) ? forward : backward);
    }
  }
  double lower = lowest_shift, upper = lowest_shift + c.norm() / radius;
  for (int n = 0; n < BISECTIONS && upper - lower > DBL_EPSILON * upper; n++) {
    const double middle = 0.5 * (lower + upper);
    (coordinates(middle).norm() <= radius ? upper : lower) = middle;
  }
  mu = upper;
  boundary = true;
  return v * coordinates(upper);
}

TrustRegionStep KrylovTrustRegionModel::step(double radius)
{
  TrustRegionStep step;
  step.p = Eigen::VectorXd::Zero(g_.size());
  if (dimension_ == 0) return step;
  const double tolerance = KRYLOV_TOLERANCE * g_.norm();
  int products = 0;
  for (;;) {
    const Eigen::VectorXd h = subspace_step(radius, step.shift, step.boundary);
    const auto q = basis_.leftCols(dimension_);
    step.p = q * h;
    const Eigen::VectorXd residual = h_basis_.leftCols(dimension_) * h + step.shift * step.p + g_;
    step.resolved = residual.norm() <= tolerance;
    if (step.resolved) break;
    const bool well_conditioned = step.shift >= PRODUCT_SHIFT * scale_;
    if (!factor_) {
      // a few products first estimate the step's shift
      if ((well_conditioned || products_ < PRODUCT_PROBE) && products < PRODUCT_PATIENCE && grow_by_product()) {
        products++;
        continue;
      }
      products = 0;
      if (factor_first_pole()) continue;
    }
    if (unfactorable_) {
      if (grow_by_product()) continue;
      break;
    }
    if (well_conditioned && step.shift > pole_ && products < PRODUCT_PATIENCE && grow_by_product()) {
      products++;
      continue;
    }
    const bool patient = pole_vectors_ < POLE_PATIENCE;
    if (patient && grow()) continue;
    if (move_pole(step.shift, residual)) continue;
    if (!patient && grow()) continue;
    break;
  }
  step.predicted = model_drop(h_, g_, step.p);
  return step;
}

}    // namespace PolyGeom
