// Rotation chart of the minimizer: exp/log round trip and the left Jacobian against finite
// differences, including the small-angle series and angles near pi.
#include "polyhedron_rotation.h"

#include <gtest/gtest.h>

using namespace PolyGeom;

namespace {

// rotation vector of exp(b) exp(a)^-1, the space-frame rotation taking exp(a) to exp(b)
Eigen::Vector3d relative(const Eigen::Vector3d &a, const Eigen::Vector3d &b)
{
  return rotation_log(rotation_exp(b) * rotation_exp(a).conjugate());
}

}    // namespace

TEST(PolyhedronRotation, LogInvertsExpUpToPi)
{
  for (double angle : {0.0, 1e-12, 1e-7, 1e-3, 0.5, 2.0, 3.1})
    for (const Eigen::Vector3d axis : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0.3, -0.4, 0.866).normalized()}) {
      const Eigen::Vector3d phi = angle * axis;
      EXPECT_NEAR((rotation_log(rotation_exp(phi)) - phi).norm(), 0.0, 1e-14 + 1e-15 * angle) << angle;
      EXPECT_NEAR(rotation_exp(phi).norm(), 1.0, 1e-15);
    }
  // q and -q are the same rotation
  const Eigen::Quaterniond q = rotation_exp(Eigen::Vector3d(0.1, 0.2, 0.3));
  const Eigen::Quaterniond minus(-q.w(), -q.x(), -q.y(), -q.z());
  EXPECT_NEAR((rotation_log(q) - rotation_log(minus)).norm(), 0.0, 1e-15);
}

TEST(PolyhedronRotation, LeftJacobianMatchesFiniteDifferences)
{
  const double h = 1e-6;
  for (double angle : {0.0, 1e-4, 2e-3, 0.7, 2.5, 3.1}) {
    const Eigen::Vector3d phi = angle * Eigen::Vector3d(0.2, 1.0, -0.5).normalized();
    const Eigen::Matrix3d j = rotation_left_jacobian(phi);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(k);
      const Eigen::Vector3d fd = (relative(phi, phi + h * e) - relative(phi, phi - h * e)) / (2 * h);
      EXPECT_NEAR((fd - j.col(k)).norm(), 0.0, 1e-8) << "angle " << angle << " column " << k;
    }
  }
}
