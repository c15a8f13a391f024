/* ----------------------------------------------------------------------
   POLYHEDRON package for LAMMPS: soft frictionless rigid convex polyhedra.
   Minimization kernel (plain C++17 + Eigen, no LAMMPS types).
------------------------------------------------------------------------- */

#include "polyhedron_trust_region.h"

#include <cmath>
#include <random>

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
    llt_.analyzePattern(h_);
  } else {
    ldlt_.analyzePattern(h_);
  }
}

bool ShiftedFactor::factor(double mu)
{
  mu_ = mu;
  if (!finite_) return false;
  if (supernodal_) {
    llt_.setShift(mu);
    llt_.factorize(h_);
    return llt_.info() == Eigen::Success;
  }
  ldlt_.factorize(h_ + mu * identity_);
  return ldlt_.info() == Eigen::Success && ldlt_.vectorD().minCoeff() > 0.0;
}

Eigen::VectorXd ShiftedFactor::solve(const Eigen::VectorXd &b) const
{
  if (supernodal_) return llt_.solve(b);
  return ldlt_.solve(b);
}

bool has_negative_curvature(const Sparse &hessian, double below)
{
  ShiftedFactor factor(hessian);
  return !factor.factor(below);
}

TrustRegionModel::TrustRegionModel(const Sparse &hessian, const Eigen::VectorXd &gradient, double zero_mode_shift,
                                   double shift_hint) :
    h_(hessian), g_(gradient), factor_(hessian)
{
  if (factor_.factor(zero_mode_shift)) {
    smallest_shift_ = zero_mode_shift;
  } else {
    double lower = 0.0, upper = 0.0;
    if (!bracket_lowest_shift(factor_, zero_mode_shift, shift_hint, lower, upper)) return;
    lowest_mode_ = lowest_mode(h_, factor_, lowest_);
    // the Rayleigh quotient puts -lambda_min just below -lowest: a shift barely above it is the
    // smallest admissible one (the bracket alone may be 2x off, and then a step inside the
    // region would be taken for the hard case)
    const double closest = std::max(lower, -lowest_) * (1.0 + CLOSEST_SHIFT_MARGIN);
    if (closest < upper && factor_.factor(closest))
      upper = closest;
    else if (!factor_.factor(upper))
      return;
    smallest_shift_ = upper;
  }
  solvable_ = true;
  smallest_step_ = factor_.solve(-g_);
}

double TrustRegionModel::model_drop(const Eigen::VectorXd &p) const
{
  return -(g_.dot(p) + 0.5 * p.dot(h_ * p));
}

// p on the boundary: Newton's iteration on 1/|p(mu)| - 1/radius, which from a mu with |p| > radius
// rises monotonically to the root (More and Sorensen)
void TrustRegionModel::shift_onto_boundary(double radius, TrustRegionStep &step)
{
  for (int n = 0; n < SECULAR_ITERATIONS && step.p.norm() > BOUNDARY_SLACK * radius; n++) {
    if (factor_.shift() != step.shift && !factor_.factor(step.shift)) break;
    const double length = step.p.norm();
    const Eigen::VectorXd q = factor_.solve(step.p);
    const double next = step.shift + (length * length / step.p.dot(q)) * (length - radius) / radius;
    if (!(next > step.shift) || !factor_.factor(next)) break;
    step.shift = next;
    step.p = factor_.solve(-g_);
  }
  step.boundary = true;
}

TrustRegionStep TrustRegionModel::step(double radius)
{
  TrustRegionStep step;
  step.shift = smallest_shift_;
  step.p = smallest_step_;
  if (step.p.norm() > radius) {
    // a boundary step of a larger radius has a smaller shift: still left of this radius' root
    if (last_radius_ >= radius) step = last_boundary_;
    shift_onto_boundary(radius, step);
    last_boundary_ = step;
    last_radius_ = radius;
  } else if (lowest_mode_.size()) {
    // the hard case: even with the smallest admissible shift the step stays inside, so go to the
    // boundary along the lowest mode, in whichever direction the model prefers
    const double along = step.p.dot(lowest_mode_);
    const double root = std::sqrt(along * along + radius * radius - step.p.squaredNorm());
    const Eigen::VectorXd forward = step.p + (-along + root) * lowest_mode_;
    const Eigen::VectorXd backward = step.p + (-along - root) * lowest_mode_;
    step.p = model_drop(forward) >= model_drop(backward) ? forward : backward;
    step.boundary = true;
  }
  step.predicted = model_drop(step.p);
  return step;
}

}    // namespace PolyGeom
