/* -*- c++ -*- ----------------------------------------------------------
   POLYHEDRON package for LAMMPS: soft frictionless rigid convex polyhedra.
   Analysis kernel (plain C++17 + Eigen, no LAMMPS types).

   Least-squares fits of the jamming analysis (Smith, Alam & Fisher 2010,
   Appendix D): phi_J as the intercept of phi against contact depth d, the
   energy exponent beta of E ~ (phi - phi_J)^beta, and Z_J of
   Z = Z_J + a (phi - phi_J)^(1/2), over the near-jamming states only:

   - window: the states with contact depth d <= d_0 / 4 (d_0: depth of the
     highest-phi state, the accepted consolidated one; d falls linearly to
     0 at phi_J whatever beta is), or the 4 shallowest states if fewer;
   - phi_J: intercept of phi = phi_J + s d over the window; its interval is
     the larger of Student's t interval and the change of phi_J when the
     window is d <= d_0 / 2 or d <= d_0 / 8 instead (curvature of phi(d)
     shows up there); phi_J never exceeds the lowest phi given (every
     state given has contacts and E > 0 in equilibrium, so it is jammed):
     a fit above it is set to it and marked bounded;
   - beta, Z_J, the pressure exponent a of p ~ (phi - phi_J)^a and the
     shear-modulus exponent b of G ~ (phi - phi_J)^b: fits with that phi_J; their intervals add (in
     quadrature) the change of the estimate when phi_J moves by its own
     interval.
------------------------------------------------------------------------- */

#ifndef POLYHEDRON_FIT_H
#define POLYHEDRON_FIT_H

#include <string>
#include <vector>

namespace PolyGeom {

struct LineFit {
  int points = 0;
  double intercept = 0.0, slope = 0.0;
  double intercept_ci95 = 0.0, slope_ci95 = 0.0;    // half-widths of the 95% confidence intervals
  bool valid() const { return points >= 3; }
};

// y = intercept + slope x by least squares (Eigen QR); intervals from Student's t with n-2 dof.
LineFit fit_line(const std::vector<double> &x, const std::vector<double> &y);

// Quantile of Student's t distribution with `dof` degrees of freedom, 0 < p < 1.
double student_t_quantile(double p, int dof);

struct JammingFit {
  LineFit threshold;    // phi = phi_J + a d: intercept is phi_J
  LineFit energy;       // log E = log c + beta log(phi - phi_J): slope is beta
  LineFit contacts;     // Z = Z_J + a (phi - phi_J)^(1/2): intercept is Z_J
  LineFit pressure;     // log p = log c + a log(phi - phi_J): slope is the pressure exponent
  LineFit modulus;      // log G = log c + b log(phi - phi_J): slope is the shear-modulus exponent
  // the estimates and their total 95% half-widths (see the header)
  double phi_j = 0.0, phi_j_ci95 = 0.0, beta = 0.0, beta_ci95 = 0.0, z_j = 0.0, z_j_ci95 = 0.0;
  double p_exponent = 0.0, p_exponent_ci95 = 0.0, g_exponent = 0.0, g_exponent_ci95 = 0.0;
  double window_spread = 0.0;       // largest change of phi_J under the other window thresholds
  double phi_low = 0.0, phi_high = 0.0;    // phi range of the window
  bool bounded = false;             // phi_J was above the lowest phi given and was set to it
};

// Fits over the equilibrium states of an expansion (phi, mean energy per particle, mean contact
// depth, contact number, pressure and shear modulus: none given, no such fit); states without
// contacts or energy are left out, and from the pressure (modulus) fit those without positive p (G).
JammingFit fit_jamming(const std::vector<double> &phi, const std::vector<double> &energy,
                       const std::vector<double> &depth, const std::vector<double> &z,
                       const std::vector<double> &pressure = {}, const std::vector<double> &modulus = {});

// The fits as lines of a JSON object (two-space indent, each ending ",\n"): phi_J, phi_J_bounded,
// phi_J_window_spread, fit_phi_range, beta, Z_J, Z_J_no_rattlers (from `backbone`), p_exponent and
// G_exponent; a line through fewer than 3 states is {"value": null, "ci95": null, "points": n}.
std::string jamming_fit_json(const JammingFit &fit, const JammingFit &backbone);

}    // namespace PolyGeom

#endif
