/* ----------------------------------------------------------------------
   POLYHEDRON package for LAMMPS: soft frictionless rigid convex polyhedra.
   Geometry kernel: a pair's energy gradient and Hessian (see the header).
------------------------------------------------------------------------- */

#include "polyhedron_hessian.h"

#include "polyhedron_rotation.h"

#include <algorithm>
#include <cmath>

namespace PolyGeom {

double PairEnergyLaw::energy(double volume, double volume_sum) const
{
  return modulus * volume_sum * std::pow(volume / volume_sum, exponent) / exponent;
}

double PairEnergyLaw::derivative(double volume, double volume_sum) const
{
  return modulus * std::pow(volume / volume_sum, exponent - 1.0);
}

double PairEnergyLaw::second_derivative(double volume, double volume_sum) const
{
  return modulus * (exponent - 1.0) / volume_sum * std::pow(volume / volume_sum, exponent - 2.0);
}

Pose perturbed(const Pose &p, int k, double s)
{
  Pose moved = p;
  if (k < 3) moved.x[k] += s;
  else {
    Vec3 theta = Vec3::Zero();
    theta[k - 3] = s;
    moved.q = (rotation_exp(theta) * p.q).normalized();
  }
  return moved;
}

bool PairHessian::gradient(const ConvexShape &a, const Pose &pa, const ConvexShape &b, const Pose &pb,
                           const PairEnergyLaw &law, Vector12 &g, bool rotations)
{
  g.setZero();
  if (!calculator_.compute(a, pa, b, pb, overlap_, WANT_GRADIENT | (rotations ? WANT_TORQUE : 0u))) return false;
  const double de_dv = law.derivative(overlap_.volume, a.volume + b.volume);
  g.segment<3>(0) = de_dv * overlap_.grad_xA;
  g.segment<3>(6) = -de_dv * overlap_.grad_xA;
  if (rotations) {
    g.segment<3>(3) = de_dv * overlap_.grad_rotA;
    g.segment<3>(9) = de_dv * overlap_.grad_rotB;
  }
  return true;
}

bool PairHessian::stiffness(const ConvexShape &a, const Pose &pa, const ConvexShape &b, const Pose &pb,
                            const PairEnergyLaw &law, Matrix12 &stiff, bool rotations)
{
  Vector12 g;
  stiff.setZero();
  if (!gradient(a, pa, b, pb, law, g, rotations)) return false;
  const double vsum = a.volume + b.volume;
  const double de_dv = law.derivative(overlap_.volume, vsum);
  if (de_dv <= 0.0) return false;
  const Vector12 grad_v = g / de_dv;
  stiff = law.second_derivative(overlap_.volume, vsum) * grad_v * grad_v.transpose();
  return true;
}

bool PairHessian::hessian(const ConvexShape &a, const Pose &pa, const ConvexShape &b, const Pose &pb,
                          const PairEnergyLaw &law, Matrix12 &hess, bool rotations)
{
  hess.setZero();
  if (!calculator_.compute(a, pa, b, pb, overlap_, WANT_CONTACT)) return false;
  const double reach = a.circumradius + b.circumradius;
  // the gradient changes on the scale of the depth; far smaller steps only add rounding
  const double h = std::max(1.0e-4 * overlap_.depth, 1.0e-10 * reach);
  Vector12 plus, minus;
  for (int k = 0; k < 12; ++k) {
    const int dof = k % 6;
    if (dof >= 3 && !rotations) continue;
    const double s = dof < 3 ? h : h / reach;
    const bool first = k < 6;
    gradient(a, first ? perturbed(pa, dof, s) : pa, b, first ? pb : perturbed(pb, dof, s), law, plus, rotations);
    gradient(a, first ? perturbed(pa, dof, -s) : pa, b, first ? pb : perturbed(pb, dof, -s), law, minus, rotations);
    hess.col(k) = (plus - minus) / (2.0 * s);
  }
  hess = (0.5 * (hess + hess.transpose())).eval();
  return true;
}

}    // namespace PolyGeom
