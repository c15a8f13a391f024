/* ----------------------------------------------------------------------
   POLYHEDRON package for LAMMPS: soft frictionless rigid convex polyhedra.
   Analysis kernel: least-squares fits of the jamming analysis.
------------------------------------------------------------------------- */

#include "polyhedron_fit.h"

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>

namespace PolyGeom {

namespace {

  // Regularized incomplete beta function I_x(a, b) by Lentz's continued fraction.
  double incomplete_beta(double a, double b, double x)
  {
    if (x <= 0.0) return 0.0;
    if (x >= 1.0) return 1.0;
    if (x > (a + 1.0) / (a + b + 2.0)) return 1.0 - incomplete_beta(b, a, 1.0 - x);
    const double tiny = 1e-300;
    const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) +
                                  b * std::log1p(-x)) / a;
    double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
    d = 1.0 / (std::abs(d) < tiny ? tiny : d);
    double f = d;
    for (int m = 1; m <= 300; ++m) {
      for (int half = 0; half < 2; ++half) {
        const double num = half == 0 ? m * (b - m) * x / ((a + 2.0 * m - 1.0) * (a + 2.0 * m))
                                     : -(a + m) * (a + b + m) * x / ((a + 2.0 * m) * (a + 2.0 * m + 1.0));
        d = 1.0 + num * d;
        d = 1.0 / (std::abs(d) < tiny ? tiny : d);
        c = 1.0 + num / c;
        if (std::abs(c) < tiny) c = tiny;
        f *= c * d;
      }
      if (std::abs(c * d - 1.0) < 1e-15) break;
    }
    return front * f;
  }

  double student_t_cdf(double t, int dof)
  {
    const double tail = 0.5 * incomplete_beta(0.5 * dof, 0.5, dof / (dof + t * t));
    return t >= 0.0 ? 1.0 - tail : tail;
  }

}    // namespace

double student_t_quantile(double p, int dof)
{
  if (!(p > 0.0 && p < 1.0) || dof < 1) throw std::invalid_argument("student_t_quantile: need 0 < p < 1, dof >= 1");
  double lo = -1e6, hi = 1e6;
  for (int it = 0; it < 200 && hi - lo > 1e-13 * (1.0 + std::abs(hi)); ++it) {
    const double mid = 0.5 * (lo + hi);
    (student_t_cdf(mid, dof) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

LineFit fit_line(const std::vector<double> &x, const std::vector<double> &y)
{
  LineFit fit;
  const int n = (int) x.size();
  fit.points = n;
  if (n < 2 || y.size() != x.size()) return fit;
  Eigen::MatrixXd design(n, 2);
  Eigen::VectorXd rhs(n);
  for (int i = 0; i < n; ++i) {
    design(i, 0) = 1.0;
    design(i, 1) = x[i];
    rhs(i) = y[i];
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(design);
  const Eigen::Vector2d coef = qr.solve(rhs);
  fit.intercept = coef(0);
  fit.slope = coef(1);
  if (n < 3) return fit;
  const double residual2 = (design * coef - rhs).squaredNorm();
  const Eigen::Matrix2d covariance = (design.transpose() * design).inverse() * (residual2 / (n - 2));
  const double t = student_t_quantile(0.975, n - 2);
  fit.intercept_ci95 = t * std::sqrt(covariance(0, 0));
  fit.slope_ci95 = t * std::sqrt(covariance(1, 1));
  return fit;
}

JammingFit fit_jamming(const std::vector<double> &phi, const std::vector<double> &energy,
                       const std::vector<double> &depth, const std::vector<double> &z)
{
  JammingFit fit;
  std::vector<double> d, p;
  for (std::size_t k = 0; k < phi.size(); ++k)
    if (depth[k] > 0.0) {
      d.push_back(depth[k]);
      p.push_back(phi[k]);
    }
  fit.threshold = fit_line(d, p);
  if (!fit.threshold.valid()) return fit;

  const double phi_j = fit.threshold.intercept;
  std::vector<double> log_dphi, log_e, sqrt_dphi, zs;
  for (std::size_t k = 0; k < phi.size(); ++k) {
    if (depth[k] <= 0.0 || phi[k] <= phi_j) continue;
    sqrt_dphi.push_back(std::sqrt(phi[k] - phi_j));
    zs.push_back(z[k]);
    if (energy[k] > 0.0) {
      log_dphi.push_back(std::log(phi[k] - phi_j));
      log_e.push_back(std::log(energy[k]));
    }
  }
  fit.energy = fit_line(log_dphi, log_e);
  fit.contacts = fit_line(sqrt_dphi, zs);
  return fit;
}

}    // namespace PolyGeom
