// Trust-region step: the Newton step inside the region, the boundary solution -(H + mu I)^-1 g
// with |p| = radius otherwise, the hard case at a saddle, and global optimality of the model
// over the ball checked against dense random sampling.
#include "polyhedron_trust_region.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using PolyGeom::TrustRegionModel;
using PolyGeom::TrustRegionStep;

namespace {

constexpr double ZERO_MODE_SHIFT = 1.0e-12;

Eigen::SparseMatrix<double> sparse(const Eigen::MatrixXd &dense)
{
  return dense.sparseView();
}

double model_drop(const Eigen::MatrixXd &h, const Eigen::VectorXd &g, const Eigen::VectorXd &p)
{
  return -(g.dot(p) + 0.5 * p.dot(h * p));
}

// a symmetric matrix with the given eigenvalues in a random orthonormal basis
Eigen::MatrixXd with_spectrum(const Eigen::VectorXd &eigenvalues, unsigned seed)
{
  std::mt19937 generator(seed);
  std::normal_distribution<double> normal;
  const int n = (int) eigenvalues.size();
  Eigen::MatrixXd random(n, n);
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) random(i, j) = normal(generator);
  const Eigen::MatrixXd basis = Eigen::HouseholderQR<Eigen::MatrixXd>(random).householderQ();
  return basis * eigenvalues.asDiagonal() * basis.transpose();
}

// the largest model drop among many random points of the ball (the interior and its sphere)
double best_sampled_drop(const Eigen::MatrixXd &h, const Eigen::VectorXd &g, double radius, unsigned seed)
{
  std::mt19937 generator(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  double best = 0.0;
  for (int n = 0; n < 20000; n++) {
    Eigen::VectorXd p(g.size());
    for (Eigen::Index k = 0; k < p.size(); k++) p[k] = normal(generator);
    p *= radius * (n % 2 ? 1.0 : std::cbrt(uniform(generator))) / p.norm();
    best = std::max(best, model_drop(h, g, p));
  }
  return best;
}

// a ring of n unit springs shifted down by 0.1 (lowest eigenvalue -0.1), and a smooth gradient
Eigen::MatrixXd spring_ring(int n)
{
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; i++) {
    const int j = (i + 1) % n;
    h(i, i) += 1.0;
    h(j, j) += 1.0;
    h(i, j) -= 1.0;
    h(j, i) -= 1.0;
  }
  h.diagonal().array() -= 0.1;
  return h;
}

Eigen::VectorXd ring_gradient(int n)
{
  Eigen::VectorXd g(n);
  for (int i = 0; i < n; i++) g[i] = std::sin(0.05 * i) + 0.01 * std::cos(1.7 * i);
  return g;
}

// a boundary solution: radius <= |p| <= 1.25 radius and (H + shift I) p = -g to `tolerance` of |g|
void expect_boundary_solution(const Eigen::MatrixXd &h, const Eigen::VectorXd &g, const TrustRegionStep &step,
                              double radius, double tolerance)
{
  EXPECT_GE(step.p.norm(), radius * (1.0 - 1e-9)) << radius;
  EXPECT_LE(step.p.norm(), 1.25 * radius) << radius;
  const Eigen::MatrixXd shifted = h + step.shift * Eigen::MatrixXd::Identity(h.rows(), h.cols());
  EXPECT_LT((shifted * step.p + g).norm(), tolerance * g.norm()) << radius;
}

// the hard case: g has no component along the negative-curvature direction, so no shifted
// Newton step leaves the saddle; a damped Newton step would stay put
struct SaddleProblem {
  Eigen::MatrixXd h = Eigen::Vector4d(-2.0, 1.0, 3.0, 5.0).asDiagonal();
  Eigen::VectorXd g = Eigen::Vector4d(0.0, 1.0e-3, -2.0e-3, 0.0);
  Eigen::SparseMatrix<double> hs = h.sparseView();
};

template <class Model> void expect_step_off_the_saddle()
{
  const SaddleProblem saddle;
  const double radius = 0.25;
  Model model(saddle.hs, saddle.g, ZERO_MODE_SHIFT);
  ASSERT_TRUE(model.solvable());
  EXPECT_TRUE(model.indefinite());
  const TrustRegionStep step = model.step(radius);
  EXPECT_TRUE(step.boundary);
  EXPECT_NEAR(step.p.norm(), radius, 1.0e-9);
  EXPECT_GT(std::fabs(step.p[0]), 0.99 * radius);
  // the model drops by about |lambda_min| radius^2 / 2
  EXPECT_NEAR(step.predicted, 0.5 * 2.0 * radius * radius, 1.0e-3 * step.predicted);
  EXPECT_GE(step.predicted, best_sampled_drop(saddle.h, saddle.g, radius, 6));
}

}    // namespace

TEST(TrustRegionStep, InsideTheRegionItIsTheNewtonStep)
{
  Eigen::VectorXd spectrum(4);
  spectrum << 1.0, 2.0, 5.0, 40.0;
  const Eigen::MatrixXd h = with_spectrum(spectrum, 1);
  const Eigen::VectorXd g = Eigen::VectorXd::LinSpaced(4, -1.0, 1.0) * 1.0e-3;
  const Eigen::SparseMatrix<double> hs = sparse(h);
  TrustRegionModel model(hs, g, ZERO_MODE_SHIFT);
  ASSERT_TRUE(model.solvable());
  const TrustRegionStep step = model.step(1.0);
  EXPECT_FALSE(step.boundary);
  const Eigen::VectorXd newton = -h.ldlt().solve(g);
  EXPECT_LT((step.p - newton).norm(), 1.0e-9 * newton.norm());
  EXPECT_NEAR(step.predicted, 0.5 * g.dot(h.ldlt().solve(g)), 1.0e-12 * step.predicted);
  EXPECT_EQ(model.lowest(), 0.0);
}

TEST(TrustRegionStep, BeyondTheRegionItStopsOnTheBoundaryWithTheBestModelValue)
{
  Eigen::VectorXd spectrum(5);
  spectrum << 1.0e-4, 1.0e-2, 1.0, 3.0, 100.0;    // ill-conditioned, as near jamming
  const Eigen::MatrixXd h = with_spectrum(spectrum, 2);
  const Eigen::VectorXd g = Eigen::VectorXd::Ones(5);
  const double radius = 0.5;
  const Eigen::SparseMatrix<double> hs = sparse(h);
  TrustRegionModel model(hs, g, ZERO_MODE_SHIFT);
  ASSERT_TRUE(model.solvable());
  const TrustRegionStep step = model.step(radius);
  EXPECT_TRUE(step.boundary);
  EXPECT_GE(step.p.norm(), radius);
  EXPECT_LE(step.p.norm(), 1.25 * radius);
  // it is the shifted Newton step of its own shift
  const Eigen::MatrixXd shifted = h + step.shift * Eigen::MatrixXd::Identity(5, 5);
  EXPECT_LT((step.p + shifted.ldlt().solve(g)).norm(), 1.0e-9 * step.p.norm());
  // no point of the ball does better (the 25% slack of the length allows more drop)
  EXPECT_GE(step.predicted, best_sampled_drop(h, g, radius, 3));
}

TEST(TrustRegionStep, AnIndefiniteModelIsDescendedAlongItsNegativeCurvature)
{
  Eigen::VectorXd spectrum(6);
  spectrum << -0.3, -0.01, 0.0, 0.2, 1.0, 7.0;
  const Eigen::MatrixXd h = with_spectrum(spectrum, 4);
  Eigen::VectorXd g(6);
  g << 0.1, -0.2, 0.05, 0.0, 0.3, -0.1;
  const double radius = 0.8;
  const Eigen::SparseMatrix<double> hs = sparse(h);
  TrustRegionModel model(hs, g, ZERO_MODE_SHIFT);
  ASSERT_TRUE(model.solvable());
  const TrustRegionStep step = model.step(radius);
  EXPECT_TRUE(step.boundary);
  EXPECT_NEAR(model.lowest(), -0.3, 1.0e-3);
  EXPECT_GE(step.shift, 0.3);
  EXPECT_LE(step.p.norm(), 1.25 * radius);
  EXPECT_GE(step.predicted, best_sampled_drop(h, g, radius, 5));
}

TEST(TrustRegionStep, AtASaddleItLeavesAlongTheLowestModeToTheBoundary)
{
  expect_step_off_the_saddle<TrustRegionModel>();
  const SaddleProblem saddle;
  TrustRegionModel model(saddle.hs, saddle.g, ZERO_MODE_SHIFT);
  EXPECT_NEAR(model.lowest(), -2.0, 1.0e-6);
}

TEST(TrustRegionStep, ExactZeroModesDoNotTurnRoundingIntoLongSteps)
{
  // a rigid translation: H has a zero eigenvalue and g a rounding-level component along it
  Eigen::MatrixXd h(2, 2);
  h << 1.0, -1.0, -1.0, 1.0;
  Eigen::VectorXd g(2);
  g << 1.0e-3 + 1.0e-17, -1.0e-3;
  const Eigen::SparseMatrix<double> hs = sparse(h);
  TrustRegionModel model(hs, g, 1.0e-10);
  ASSERT_TRUE(model.solvable());
  const TrustRegionStep step = model.step(10.0);
  EXPECT_NEAR(step.p[0] - step.p[1], -1.0e-3, 1.0e-9);
  EXPECT_LT(std::fabs(step.p[0] + step.p[1]), 1.0e-6);
}

TEST(TrustRegionStep, OneFactoredModelServesEveryRadius)
{
  // shrinking radii start from the last boundary solution, growing ones from its shift down:
  // each step must be as good as a fresh model's
  Eigen::VectorXd spectrum(6);
  spectrum << -0.05, 1.0e-3, 0.1, 1.0, 4.0, 30.0;
  const Eigen::MatrixXd h = with_spectrum(spectrum, 7);
  const Eigen::VectorXd g = Eigen::VectorXd::LinSpaced(6, 0.3, -0.2);
  const Eigen::SparseMatrix<double> hs = sparse(h);
  TrustRegionModel reused(hs, g, ZERO_MODE_SHIFT);
  ASSERT_TRUE(reused.solvable());
  for (double radius : {1.0, 0.3, 0.05, 0.01, 0.4, 3.0, 0.02}) {
    const TrustRegionStep step = reused.step(radius);
    TrustRegionModel fresh(hs, g, ZERO_MODE_SHIFT);
    const TrustRegionStep reference = fresh.step(radius);
    EXPECT_LE(step.p.norm(), 1.25 * radius) << radius;
    // both on the boundary within its slack (|p| up to 1.25 radius, so up to ~25% more drop)
    EXPECT_GE(step.predicted, 0.9 * reference.predicted) << radius;
    EXPECT_GE(step.predicted, best_sampled_drop(h, g, radius, 8)) << radius;
  }
}

TEST(TrustRegionStep, LargeHessiansTakeTheSupernodalPathToTheSameStep)
{
  // a ring of 360 springs shifted down by 0.1 (lowest eigenvalue -0.1), beyond the row count from
  // which CHOLMOD's supernodal factorization replaces the simplicial one
  const int n = 360;
  ASSERT_GE(n, PolyGeom::ShiftedFactor::SUPERNODAL_ROWS);
  const Eigen::MatrixXd h = spring_ring(n);
  const Eigen::VectorXd g = ring_gradient(n);
  const Eigen::SparseMatrix<double> hs = sparse(h);
  TrustRegionModel model(hs, g, ZERO_MODE_SHIFT);
  ASSERT_TRUE(model.solvable());
  // a Rayleigh quotient, never below lambda_min; the ring's lowest modes are nearly degenerate
  EXPECT_GE(model.lowest(), -0.1 - 1e-12);
  EXPECT_LT(model.lowest(), -0.09);
  for (double radius : {0.5, 5.0}) {
    const TrustRegionStep step = model.step(radius);
    expect_boundary_solution(h, g, step, radius, 1e-8);
    EXPECT_NEAR(step.predicted, model_drop(h, g, step.p), 1e-12 * step.predicted);
  }
}

TEST(TrustRegionStep, NonFiniteHessiansAreNotSolved)
{
  Eigen::MatrixXd h = Eigen::MatrixXd::Identity(3, 3);
  h(1, 1) = std::numeric_limits<double>::quiet_NaN();
  const Eigen::SparseMatrix<double> hs = sparse(h);
  const Eigen::VectorXd g = Eigen::VectorXd::Ones(3);
  TrustRegionModel model(hs, g, ZERO_MODE_SHIFT);
  EXPECT_FALSE(model.solvable());
}

TEST(TrustRegionStep, AnIndefiniteBoundaryStepNeedsNoBracketOfTheSmallestShift)
{
  // the common case in rearrangements: a radius small against the negative curvature. The shift
  // found from above (no smallest admissible shift, no lowest mode) gives the step the bracketed
  // path gives, in fewer factorizations
  Eigen::VectorXd spectrum(8);
  spectrum << -0.2, -1.0e-3, 1.0e-6, 0.05, 0.5, 2.0, 9.0, 60.0;
  const Eigen::MatrixXd h = with_spectrum(spectrum, 9);
  const Eigen::VectorXd g = Eigen::VectorXd::LinSpaced(8, -0.4, 0.5);
  const Eigen::SparseMatrix<double> hs = sparse(h);
  for (double radius : {1.0e-3, 0.05, 2.0}) {
    TrustRegionModel lazy(hs, g, ZERO_MODE_SHIFT);
    ASSERT_TRUE(lazy.indefinite());
    const TrustRegionStep step = lazy.step(radius);
    const long used = lazy.factorizations();
    EXPECT_FALSE(lazy.smallest_shift_known()) << radius;
    TrustRegionModel bracketed(hs, g, ZERO_MODE_SHIFT);
    EXPECT_NEAR(bracketed.lowest(), -0.2, 1.0e-3);
    const TrustRegionStep reference = bracketed.step(radius);
    EXPECT_LT(used, bracketed.factorizations()) << radius;
    EXPECT_TRUE(step.boundary);
    expect_boundary_solution(h, g, step, radius, 1e-9);
    EXPECT_GE(step.shift, 0.2) << radius;
    EXPECT_NEAR(step.predicted, reference.predicted, 0.1 * reference.predicted) << radius;
    EXPECT_GE(step.predicted, best_sampled_drop(h, g, radius, 10)) << radius;
  }
}

/* ---------------- the same subproblem in a Krylov space of one factorization ---------------- */

namespace {

// the global minimizer of the model over the ball is characterized by (H + mu I) p = -g with
// H + mu I positive semidefinite and mu (radius - |p|) = 0 (More and Sorensen)
void expect_global_solution(const Eigen::MatrixXd &h, const Eigen::VectorXd &g, double lowest,
                            const TrustRegionStep &step, double radius, double zero_mode_shift)
{
  EXPECT_LE(step.p.norm(), radius * (1.0 + 1e-9)) << radius;
  EXPECT_GE(step.shift, -lowest - 1e-9 * std::fabs(lowest)) << radius;
  const Eigen::MatrixXd shifted = h + step.shift * Eigen::MatrixXd::Identity(h.rows(), h.cols());
  EXPECT_LE((shifted * step.p + g).norm(), PolyGeom::KrylovTrustRegionModel::KRYLOV_TOLERANCE * g.norm() * 1.0001)
      << radius;
  if (step.shift > 10.0 * zero_mode_shift) EXPECT_NEAR(step.p.norm(), radius, 1e-9 * radius);
  EXPECT_NEAR(step.predicted, model_drop(h, g, step.p), 1e-12 * std::fabs(step.predicted));
}

}    // namespace

TEST(KrylovTrustRegionStep, MeetsTheGlobalOptimalityConditionsOnEveryKindOfModel)
{
  // positive definite and ill-conditioned, indefinite, singular: for each, radii from far inside
  // the Newton step to far beyond it
  std::vector<Eigen::VectorXd> spectra(3, Eigen::VectorXd(8));
  spectra[0] << 1.0e-4, 1.0e-3, 1.0e-2, 0.1, 1.0, 3.0, 30.0, 100.0;
  spectra[1] << -0.2, -1.0e-3, 1.0e-6, 0.05, 0.5, 2.0, 9.0, 60.0;
  spectra[2] << 0.0, 1.0e-5, 0.02, 0.3, 1.0, 1.0, 8.0, 50.0;
  for (std::size_t c = 0; c < spectra.size(); c++) {
    const Eigen::MatrixXd h = with_spectrum(spectra[c], 20 + (unsigned) c);
    const Eigen::VectorXd g = Eigen::VectorXd::LinSpaced(8, -0.4, 0.5);
    const Eigen::SparseMatrix<double> hs = sparse(h);
    PolyGeom::KrylovTrustRegionModel model(hs, g, ZERO_MODE_SHIFT);
    ASSERT_TRUE(model.solvable()) << c;
    if (c < 2) EXPECT_EQ(model.indefinite(), c == 1) << c;
    for (double radius : {1.0e-3, 0.05, 0.5, 3.0, 100.0, 0.01}) {
      const TrustRegionStep step = model.step(radius);
      expect_global_solution(h, g, spectra[c].minCoeff(), step, radius, ZERO_MODE_SHIFT);
      EXPECT_GE(step.predicted, best_sampled_drop(h, g, radius, 30 + (unsigned) c)) << c << " " << radius;
    }
  }
}

TEST(KrylovTrustRegionStep, APositiveDefiniteModelIsFactoredOnceForAllRadii)
{
  Eigen::VectorXd spectrum(6);
  spectrum << 1.0e-3, 0.01, 0.1, 1.0, 4.0, 30.0;
  const Eigen::MatrixXd h = with_spectrum(spectrum, 7);
  const Eigen::VectorXd g = Eigen::VectorXd::LinSpaced(6, 0.3, -0.2);
  const Eigen::SparseMatrix<double> hs = sparse(h);
  PolyGeom::KrylovTrustRegionModel krylov(hs, g, ZERO_MODE_SHIFT);
  TrustRegionModel exact(hs, g, ZERO_MODE_SHIFT);
  for (double radius : {1.0, 0.3, 0.05, 0.01, 0.4, 3.0, 0.02, 1.0e3}) {
    const TrustRegionStep step = krylov.step(radius), reference = exact.step(radius);
    // the exact model's boundary steps may be up to 25% longer than the radius
    EXPECT_GE(step.predicted, 0.999 * model_drop(h, g, reference.p * std::min(1.0, radius / reference.p.norm())))
        << radius;
  }
  EXPECT_EQ(krylov.factorizations(), 1);
  EXPECT_GT(exact.factorizations(), 5);
  // the Newton step of a far radius is exact
  const Eigen::VectorXd newton = -h.ldlt().solve(g);
  EXPECT_LT((krylov.step(1.0e3).p - newton).norm(), 1e-9 * newton.norm());
}

TEST(KrylovTrustRegionStep, AtASaddleItLeavesAlongTheLowestModeToTheBoundary)
{
  expect_step_off_the_saddle<PolyGeom::KrylovTrustRegionModel>();
}

TEST(KrylovTrustRegionStep, LargeHessiansTakeTheSupernodalPathToTheSameStep)
{
  // the ring of 360 springs shifted down by 0.1 of the exact model's test
  const int n = 360;
  const Eigen::MatrixXd h = spring_ring(n);
  const Eigen::VectorXd g = ring_gradient(n);
  const Eigen::SparseMatrix<double> hs = sparse(h);
  PolyGeom::KrylovTrustRegionModel model(hs, g, ZERO_MODE_SHIFT);
  TrustRegionModel exact(hs, g, ZERO_MODE_SHIFT);
  ASSERT_TRUE(model.solvable());
  const long factored = model.factorizations();
  for (double radius : {0.5, 5.0, 0.05}) {
    const TrustRegionStep step = model.step(radius), reference = exact.step(radius);
    expect_global_solution(h, g, -0.1, step, radius, ZERO_MODE_SHIFT);
    EXPECT_GE(step.predicted, 0.99 * model_drop(h, g, reference.p * std::min(1.0, radius / reference.p.norm())));
  }
  // the shift's search in decades (from no hint), then no factorization for any radius
  EXPECT_LE(factored, 14);
  EXPECT_EQ(model.factorizations(), factored);
  // with the last Hessian's shift as the hint: one, since g's own negative curvature already
  // rules out the zero-mode shift
  ASSERT_LT(g.dot(h * g), 0.0);
  PolyGeom::KrylovTrustRegionModel hinted(hs, g, ZERO_MODE_SHIFT, model.smallest_shift());
  EXPECT_EQ(hinted.factorizations(), 1);
}

TEST(KrylovTrustRegionStep, NonFiniteHessiansAreNotSolved)
{
  Eigen::MatrixXd h = Eigen::MatrixXd::Identity(3, 3);
  h(1, 1) = std::numeric_limits<double>::quiet_NaN();
  const Eigen::SparseMatrix<double> hs = sparse(h);
  const Eigen::VectorXd g = Eigen::VectorXd::Ones(3);
  PolyGeom::KrylovTrustRegionModel model(hs, g, ZERO_MODE_SHIFT);
  EXPECT_FALSE(model.solvable());
}

TEST(KrylovTrustRegionStep, AStepFarFromThePoleMovesThePoleUntilItIsResolved)
{
  // 400 eigenvalues over ten decades and one negative one, like a Hessian near jamming; the hint
  // starts the pole at 1, far above the shifts of the boundary steps (1e-4 to 1e-2 here), where
  // powers of (H + I)^-1 resolve the soft modes only after many more vectors than the space holds
  const int n = 400;
  Eigen::VectorXd spectrum(n);
  for (int i = 0; i < n; i++) spectrum[i] = std::pow(10.0, -8.0 + 10.0 * i / (n - 1));
  spectrum[0] = -1.0e-5;
  const Eigen::MatrixXd h = with_spectrum(spectrum, 41);
  const Eigen::VectorXd g = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0) * 1.0e-3;
  const Eigen::SparseMatrix<double> hs = sparse(h);
  PolyGeom::KrylovTrustRegionModel model(hs, g, ZERO_MODE_SHIFT, 1.0);
  TrustRegionModel exact(hs, g, ZERO_MODE_SHIFT);
  ASSERT_TRUE(model.solvable());
  EXPECT_TRUE(model.indefinite());
  const long first = model.factorizations();
  for (double radius : {0.3, 1.0, 0.1}) {
    const TrustRegionStep step = model.step(radius), reference = exact.step(radius);
    EXPECT_TRUE(step.resolved) << radius;
    expect_global_solution(h, g, -1.0e-5, step, radius, ZERO_MODE_SHIFT);
    EXPECT_GE(step.predicted, 0.999 * model_drop(h, g, reference.p * std::min(1.0, radius / reference.p.norm())))
        << radius;
  }
  // the pole moved (one factorization per move, and any doublings up from a shift the projection
  // underestimated), within the bound on poles
  EXPECT_GT(model.factorizations(), first);
  EXPECT_LE(model.dimension(), PolyGeom::KrylovTrustRegionModel::KRYLOV_MAX);
}

TEST(KrylovTrustRegionStep, AShortStepIsResolvedByProductsWithoutAFactorization)
{
  // 200 eigenvalues over six decades (the mean, the scale of H + mu I, about 1.3); a radius a
  // thousandth of |g| / mean needs a shift far above the mean, where g's polynomial space resolves
  // the step; the Newton step of a far radius needs the factorization
  const int n = 200;
  Eigen::VectorXd spectrum(n);
  for (int i = 0; i < n; i++) spectrum[i] = std::pow(10.0, -4.0 + 5.0 * i / (n - 1));
  const Eigen::MatrixXd h = with_spectrum(spectrum, 51);
  const Eigen::VectorXd g = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
  const Eigen::SparseMatrix<double> hs = sparse(h);
  PolyGeom::KrylovTrustRegionModel model(hs, g, ZERO_MODE_SHIFT, 0.0, false);
  TrustRegionModel exact(hs, g, ZERO_MODE_SHIFT);
  const double mean = h.diagonal().mean();
  for (double radius : {1.0e-3 * g.norm() / mean, 1.0e-2 * g.norm() / mean}) {
    const TrustRegionStep step = model.step(radius), reference = exact.step(radius);
    EXPECT_TRUE(step.resolved) << radius;
    expect_global_solution(h, g, spectrum.minCoeff(), step, radius, ZERO_MODE_SHIFT);
    EXPECT_GE(step.predicted, 0.999 * model_drop(h, g, reference.p * std::min(1.0, radius / reference.p.norm())));
  }
  EXPECT_EQ(model.factorizations(), 0);
  EXPECT_FALSE(model.indefinite());
  const Eigen::VectorXd newton = -h.ldlt().solve(g);
  const TrustRegionStep far = model.step(1.0e3 * newton.norm());
  EXPECT_GE(model.factorizations(), 1);
  EXPECT_LT((far.p - newton).norm(), 1e-7 * newton.norm());
}

TEST(KrylovTrustRegionStep, UnfactoredStepsDescendAtLeastToTheCauchyPoint)
{
  // where the space starts from products, every step still drops the model at least as far as
  // the best point along -g within the radius (what the trust region's convergence rests on), and
  // the space's negative curvature says the model is indefinite
  Eigen::VectorXd spectrum(40);
  for (int i = 0; i < 40; i++) spectrum[i] = std::pow(10.0, -3.0 + 4.0 * i / 39.0);
  spectrum[0] = -0.2;
  const Eigen::MatrixXd h = with_spectrum(spectrum, 52);
  const Eigen::VectorXd g = Eigen::VectorXd::LinSpaced(40, -0.4, 0.5);
  const Eigen::SparseMatrix<double> hs = sparse(h);
  PolyGeom::KrylovTrustRegionModel model(hs, g, ZERO_MODE_SHIFT, 0.0, false);
  for (double radius : {1.0e-4, 1.0e-2, 0.3, 3.0, 1.0e-3}) {
    const TrustRegionStep step = model.step(radius);
    EXPECT_LE(step.p.norm(), radius * (1.0 + 1e-9)) << radius;
    const Eigen::VectorXd down = -g.normalized();
    const double curvature = down.dot(h * down);
    const double along = curvature > 0.0 ? std::min(radius, g.norm() / curvature) : radius;
    EXPECT_GE(step.predicted, (1.0 - 1e-12) * model_drop(h, g, along * down)) << radius;
    EXPECT_NEAR(step.predicted, model_drop(h, g, step.p), 1e-12 * std::fabs(step.predicted)) << radius;
  }
  EXPECT_TRUE(model.indefinite());
}
