/* -*- c++ -*- ----------------------------------------------------------
   POLYHEDRON package for LAMMPS: soft frictionless rigid convex polyhedra.
   Analysis kernel (plain C++17 + Eigen, no LAMMPS types).

   Least-squares fits of the jamming analysis (Smith, Alam & Fisher 2010,
   Appendix D): phi_J as the intercept of phi against contact depth d, the
   energy exponent beta of E ~ (phi - phi_J)^beta, and Z_J of
   Z = Z_J + a (phi - phi_J)^(1/2).
------------------------------------------------------------------------- */

#ifndef POLYHEDRON_FIT_H
#define POLYHEDRON_FIT_H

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
};

// Fits over the states of an expansion (phi, mean energy per particle, mean contact depth,
// contact number); states without contacts are left out.
JammingFit fit_jamming(const std::vector<double> &phi, const std::vector<double> &energy,
                       const std::vector<double> &depth, const std::vector<double> &z);

}    // namespace PolyGeom

#endif
