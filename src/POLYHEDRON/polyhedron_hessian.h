/* -*- c++ -*- ----------------------------------------------------------
   POLYHEDRON package for LAMMPS: soft frictionless rigid convex polyhedra.
   Geometry kernel (plain C++17 + Eigen, no LAMMPS types).

   Gradient and Hessian of one pair's energy E = Y Vs (V/Vs)^m / m
   (Vs = V_A + V_B) in the 12 coordinates (x_A, theta_A, x_B, theta_B),
   theta a space-frame rotation applied as q <- exp(theta) q at the current
   orientation. The Hessian is central differences of the exact gradient;
   its symmetric part is the Hessian of E in that chart (the antisymmetric
   part of the difference quotient, (1/2)[dE/dtheta]x, comes from the chart
   moving with the orientation).
------------------------------------------------------------------------- */

#ifndef POLYHEDRON_HESSIAN_H
#define POLYHEDRON_HESSIAN_H

#include "polyhedron_overlap.h"

#include <Eigen/Core>

namespace PolyGeom {

using Vector12 = Eigen::Matrix<double, 12, 1>;
using Matrix12 = Eigen::Matrix<double, 12, 12>;

struct PairEnergyLaw {
  double modulus = 1.0;     // Y
  double exponent = 2.0;    // m
  double energy(double volume, double volume_sum) const;
  double derivative(double volume, double volume_sum) const;    // dE/dV
  double second_derivative(double volume, double volume_sum) const;    // d2E/dV2
};

class PairHessian {
 public:
  // dE/d(x_A, theta_A, x_B, theta_B) (without rotations the theta parts are zero); false (and
  // zero) when A and B do not overlap
  bool gradient(const ConvexShape &a, const Pose &pa, const ConvexShape &b, const Pose &pb,
                const PairEnergyLaw &law, Vector12 &g, bool rotations = true);

  // symmetric Hessian by central differences with a step of 1e-4 of the contact depth in x
  // (over the sum of circumradii in theta): 24 gradient calls, relative error about 1e-8 (forward
  // differences, half the calls, err by 1e-5, which near jamming, with condition numbers of 1e8,
  // spoils the soft directions of the Newton step); false when A and B do not overlap. Without
  // rotations only the centroid rows and columns are computed (the others are zero).
  bool hessian(const ConvexShape &a, const Pose &pa, const ConvexShape &b, const Pose &pb,
               const PairEnergyLaw &law, Matrix12 &hess, bool rotations = true);

  // the stiffness part of the Hessian, d2E/dV2 grad V grad V^T (exact: from the exact gradient);
  // the rest, dE/dV grad grad V, is the pre-stress term, which vanishes with the overlap
  bool stiffness(const ConvexShape &a, const Pose &pa, const ConvexShape &b, const Pose &pb,
                 const PairEnergyLaw &law, Matrix12 &stiff, bool rotations = true);

 private:
  OverlapCalculator calculator_;
  Overlap overlap_;
};

// p moved by s along coordinate k (0-2: x, 3-5: theta)
Pose perturbed(const Pose &p, int k, double s);

}    // namespace PolyGeom

#endif
