/* ----------------------------------------------------------------------
   POLYHEDRON package for LAMMPS: soft frictionless rigid convex polyhedra.
   Analysis kernel: least-squares fits of the jamming analysis.
------------------------------------------------------------------------- */

#include "polyhedron_fit.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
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

namespace {

  struct State {
    double phi, energy, depth, z, pressure, modulus;
  };

  // the states with d <= fraction d_0 (d_0: depth of the highest-phi state), or the `least`
  // shallowest ones if fewer
  std::vector<State> window(const std::vector<State> &states, double fraction, std::size_t least)
  {
    std::vector<State> chosen;
    for (const State &s : states)
      if (s.depth <= fraction * states.front().depth) chosen.push_back(s);
    if (chosen.size() >= least) return chosen;
    if (states.size() <= least) return states;
    std::vector<State> shallowest = states;
    std::sort(shallowest.begin(), shallowest.end(), [](const State &a, const State &b) { return a.depth < b.depth; });
    shallowest.resize(least);
    return shallowest;
  }

  LineFit threshold_fit(const std::vector<State> &w)
  {
    std::vector<double> d, p;
    for (const State &s : w) {
      d.push_back(s.depth);
      p.push_back(s.phi);
    }
    return fit_line(d, p);
  }

  // a line through (x(phi - phi_J), y(state)) over the states above phi_J
  template <class X, class Y> LineFit fit_above(const std::vector<State> &w, double phi_j, X x_of, Y y_of)
  {
    std::vector<double> x, y;
    for (const State &s : w)
      if (s.phi > phi_j) {
        x.push_back(x_of(s.phi - phi_j));
        y.push_back(y_of(s));
      }
    return fit_line(x, y);
  }

  // beta: log E against log(phi - phi_J)
  LineFit energy_fit(const std::vector<State> &w, double phi_j)
  {
    return fit_above(w, phi_j, [](double dphi) { return std::log(dphi); },
                     [](const State &s) { return std::log(s.energy); });
  }

  // an exponent a of y ~ (phi - phi_J)^a: log y against log(phi - phi_J), over the states with y > 0
  template <double State::*y> LineFit power_law_fit(const std::vector<State> &w, double phi_j)
  {
    std::vector<State> positive;
    for (const State &s : w)
      if (s.*y > 0.0) positive.push_back(s);
    return fit_above(positive, phi_j, [](double dphi) { return std::log(dphi); },
                     [](const State &s) { return std::log(s.*y); });
  }

  // the pressure and the shear-modulus exponents
  LineFit pressure_fit(const std::vector<State> &w, double phi_j) { return power_law_fit<&State::pressure>(w, phi_j); }
  LineFit modulus_fit(const std::vector<State> &w, double phi_j) { return power_law_fit<&State::modulus>(w, phi_j); }

  // Z_J: Z against (phi - phi_J)^(1/2)
  LineFit contact_fit(const std::vector<State> &w, double phi_j)
  {
    return fit_above(w, phi_j, [](double dphi) { return std::sqrt(dphi); }, [](const State &s) { return s.z; });
  }

  // half-width of the fit's own interval and of the shift when phi_J moves by +-dphi, combined
  template <class Fit, class Get>
  double propagated(const std::vector<State> &w, double phi_j, double dphi, double own, Fit fit, Get get)
  {
    const double centre = get(fit(w, phi_j));
    double shift = 0.0;
    for (double sign : {-1.0, 1.0}) {
      const LineFit moved = fit(w, phi_j + sign * dphi);
      if (moved.valid()) shift = std::max(shift, std::abs(get(moved) - centre));
    }
    return std::sqrt(own * own + shift * shift);
  }

}    // namespace

JammingFit fit_jamming(const std::vector<double> &phi, const std::vector<double> &energy,
                       const std::vector<double> &depth, const std::vector<double> &z,
                       const std::vector<double> &pressure, const std::vector<double> &modulus)
{
  constexpr double WINDOW = 0.25, WIDER = 0.5, NARROWER = 0.125;
  constexpr std::size_t LEAST = 4;
  JammingFit fit;
  std::vector<State> states;
  for (std::size_t k = 0; k < phi.size(); ++k)
    if (depth[k] > 0.0 && energy[k] > 0.0)
      states.push_back({phi[k], energy[k], depth[k], z[k], k < pressure.size() ? pressure[k] : 0.0,
                        k < modulus.size() ? modulus[k] : 0.0});
  if (states.empty()) return fit;
  std::sort(states.begin(), states.end(), [](const State &a, const State &b) { return a.phi > b.phi; });

  const std::vector<State> w = window(states, WINDOW, LEAST);
  fit.threshold = threshold_fit(w);
  if (!fit.threshold.valid()) return fit;
  const auto range = std::minmax_element(w.begin(), w.end(), [](const State &a, const State &b) { return a.phi < b.phi; });
  fit.phi_low = range.first->phi;
  fit.phi_high = range.second->phi;

  fit.phi_j = fit.threshold.intercept;
  for (double other : {WIDER, NARROWER}) {
    const std::vector<State> v = window(states, other, LEAST);
    const LineFit moved = threshold_fit(v);
    if (moved.valid()) fit.window_spread = std::max(fit.window_spread, std::abs(moved.intercept - fit.phi_j));
  }
  fit.phi_j_ci95 = std::max(fit.threshold.intercept_ci95, fit.window_spread);
  // every state here has contacts and E > 0 in equilibrium: jammed, so phi_J is not above it
  const double lowest = states.back().phi;
  if (fit.phi_j > lowest) {
    fit.phi_j = lowest;
    fit.bounded = true;
  }

  fit.energy = energy_fit(w, fit.phi_j);
  fit.contacts = contact_fit(w, fit.phi_j);
  if (fit.energy.valid()) {
    fit.beta = fit.energy.slope;
    fit.beta_ci95 = propagated(w, fit.phi_j, fit.phi_j_ci95, fit.energy.slope_ci95, energy_fit,
                               [](const LineFit &l) { return l.slope; });
  }
  const auto slope = [](const LineFit &l) { return l.slope; };
  fit.pressure = pressure_fit(w, fit.phi_j);
  if (fit.pressure.valid()) {
    fit.p_exponent = fit.pressure.slope;
    fit.p_exponent_ci95 = propagated(w, fit.phi_j, fit.phi_j_ci95, fit.pressure.slope_ci95, pressure_fit, slope);
  }
  fit.modulus = modulus_fit(w, fit.phi_j);
  if (fit.modulus.valid()) {
    fit.g_exponent = fit.modulus.slope;
    fit.g_exponent_ci95 = propagated(w, fit.phi_j, fit.phi_j_ci95, fit.modulus.slope_ci95, modulus_fit, slope);
  }
  if (fit.contacts.valid()) {
    fit.z_j = fit.contacts.intercept;
    fit.z_j_ci95 = propagated(w, fit.phi_j, fit.phi_j_ci95, fit.contacts.intercept_ci95, contact_fit,
                              [](const LineFit &l) { return l.intercept; });
  }
  return fit;
}

/* ---------------------------------------------------------------------- */

namespace {

  std::string shortest_exact(double v)
  {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", v);
    return text;
  }

  std::string fitted(const LineFit &l, double value, double ci)
  {
    if (!l.valid()) return "{\"value\": null, \"ci95\": null, \"points\": " + std::to_string(l.points) + "}";
    return "{\"value\": " + shortest_exact(value) + ", \"ci95\": " + shortest_exact(ci) +
           ", \"points\": " + std::to_string(l.points) + "}";
  }

}    // namespace

std::string jamming_fit_json(const JammingFit &f, const JammingFit &backbone)
{
  std::string out;
  auto line = [&](const char *key, const std::string &value) { out += "  \"" + std::string(key) + "\": " + value + ",\n"; };
  line("phi_J", fitted(f.threshold, f.phi_j, f.phi_j_ci95));
  line("phi_J_bounded", f.bounded ? "true" : "false");
  line("phi_J_window_spread", shortest_exact(f.window_spread));
  line("fit_phi_range", "[" + shortest_exact(f.phi_low) + ", " + shortest_exact(f.phi_high) + "]");
  line("beta", fitted(f.energy, f.beta, f.beta_ci95));
  line("Z_J", fitted(f.contacts, f.z_j, f.z_j_ci95));
  line("Z_J_no_rattlers", fitted(backbone.contacts, backbone.z_j, backbone.z_j_ci95));
  line("p_exponent", fitted(f.pressure, f.p_exponent, f.p_exponent_ci95));
  line("G_exponent", fitted(f.modulus, f.g_exponent, f.g_exponent_ci95));
  return out;
}

}    // namespace PolyGeom
