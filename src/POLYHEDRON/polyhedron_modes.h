/* -*- c++ -*- ----------------------------------------------------------
   POLYHEDRON package for LAMMPS: soft frictionless rigid convex polyhedra.
   Analysis kernel (plain C++17 + Eigen, no LAMMPS types).

   Mechanical stability of a packing from its Hessian in 6 coordinates per
   particle (x, u = D theta): rattlers (particles left with fewer than 4
   contacts when such particles are removed one after another), the
   eigenvalues and participation ratios of the full Hessian H and of its
   stiffness part K = sum over contacts of E''(V) grad V grad V^T (H - K is
   the pre-stress term E'(V) grad grad V, which vanishes at jamming), both
   restricted to the non-rattlers ("backbone"), and the counts a rigidity
   argument compares: zero modes of K against the constraint deficit
   6 N_b - C_b - 3 (C_b contacts among N_b backbone particles; 3 global
   translations of the periodic box).
------------------------------------------------------------------------- */

#ifndef POLYHEDRON_MODES_H
#define POLYHEDRON_MODES_H

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace PolyGeom {

// true for each of the n particles (indices 0..n-1) that is a rattler: particles with fewer than
// min_contacts contacts are removed one after another, counting only contacts among those left;
// particles without contacts are rattlers
std::vector<bool> find_rattlers(int n, const std::vector<std::pair<int, int>> &contacts, int min_contacts = 4);

struct Spectrum {
  Eigen::VectorXd eigenvalues;         // ascending
  Eigen::MatrixXd modes;               // unit eigenvectors, one per column
  Eigen::VectorXd participation;       // (sum_i |v_i|^2)^2 / (n sum_i |v_i|^4), per mode, i over particles
  Eigen::VectorXd translational;       // fraction of |v|^2 in the centroid coordinates, per mode
  int zero = 0, negative = 0;          // |lambda| <= threshold, lambda < -threshold
  double threshold = 0.0;              // zero_tolerance times the largest |eigenvalue|
};

// the spectrum of a symmetric matrix with per_particle coordinates per particle (3 centroid
// coordinates first, then, with 6, 3 rotation coordinates)
Spectrum spectrum_of(const Eigen::MatrixXd &hessian, int per_particle, double zero_tolerance);

}    // namespace PolyGeom

#endif
