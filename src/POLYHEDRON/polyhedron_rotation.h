/* -*- c++ -*- ----------------------------------------------------------
   POLYHEDRON package for LAMMPS: soft frictionless rigid convex polyhedra.
   Geometry kernel (plain C++17 + Eigen, no LAMMPS types).

   The rotation-vector chart used to let the minimizer move orientations:
   q = exp(phi), phi = log(q) with the rotation angle |phi| in [0, pi], and
   the left Jacobian J_l(phi), exp(phi + d) = exp(J_l(phi) d) exp(phi) to
   first order, so that dE/dphi = J_l(phi)^T dE/dtheta (theta: space-frame
   rotation).
------------------------------------------------------------------------- */

#ifndef POLYHEDRON_ROTATION_H
#define POLYHEDRON_ROTATION_H

#include <Eigen/Geometry>

#include <cmath>

namespace PolyGeom {

using Quat = Eigen::Quaterniond;

// Rotation vector (angle times unit axis) of a unit quaternion; q and -q give the same.
inline Eigen::Vector3d rotation_log(const Eigen::Quaterniond &q)
{
  const double sign = q.w() < 0.0 ? -1.0 : 1.0;
  const Eigen::Vector3d v = sign * q.vec();
  const double s = v.norm(), c = sign * q.w();
  if (s < 1e-8) return (2.0 / c) * (1.0 - s * s / (3.0 * c * c)) * v;    // atan2(s,c)/s series
  return (2.0 * std::atan2(s, c) / s) * v;
}

inline Eigen::Quaterniond rotation_exp(const Eigen::Vector3d &phi)
{
  const double t = phi.norm();
  const double half_sinc = t < 1e-6 ? 0.5 - t * t / 48.0 : std::sin(0.5 * t) / t;
  Eigen::Quaterniond q(std::cos(0.5 * t), half_sinc * phi.x(), half_sinc * phi.y(), half_sinc * phi.z());
  return q.normalized();
}

inline Eigen::Matrix3d rotation_left_jacobian(const Eigen::Vector3d &phi)
{
  const double t2 = phi.squaredNorm(), t = std::sqrt(t2);
  double a, b;    // (1 - cos t)/t^2 and (t - sin t)/t^3
  if (t < 1e-3) {
    a = 0.5 - t2 / 24.0 + t2 * t2 / 720.0;
    b = 1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0;
  } else {
    a = (1.0 - std::cos(t)) / t2;
    b = (t - std::sin(t)) / (t2 * t);
  }
  Eigen::Matrix3d k;
  k << 0.0, -phi.z(), phi.y(), phi.z(), 0.0, -phi.x(), -phi.y(), phi.x(), 0.0;
  return Eigen::Matrix3d::Identity() + a * k + b * k * k;
}

}    // namespace PolyGeom

#endif
