/* ----------------------------------------------------------------------
   POLYHEDRON package for LAMMPS: soft frictionless rigid convex polyhedra.
   Analysis kernel (plain C++17 + Eigen, no LAMMPS types).
------------------------------------------------------------------------- */

#include "polyhedron_modes.h"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace PolyGeom {

std::vector<bool> find_rattlers(int n, const std::vector<std::pair<int, int>> &contacts, int min_contacts)
{
  std::vector<bool> rattler(n, false);
  for (bool pruned = true; pruned;) {
    std::vector<int> degree(n, 0);
    for (const auto &[a, b] : contacts)
      if (!rattler[a] && !rattler[b]) {
        degree[a]++;
        degree[b]++;
      }
    pruned = false;
    for (int i = 0; i < n; i++)
      if (!rattler[i] && degree[i] < min_contacts) {
        rattler[i] = true;
        pruned = true;
      }
  }
  return rattler;
}

Spectrum spectrum_of(const Eigen::MatrixXd &hessian, int per_particle, double zero_tolerance)
{
  Spectrum s;
  if (hessian.rows() == 0) return s;    // nothing left after the rattlers
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(hessian);
  s.eigenvalues = solver.eigenvalues();
  s.modes = solver.eigenvectors();
  const Eigen::Index dofs = s.eigenvalues.size(), particles = dofs / per_particle;
  s.participation.resize(dofs);
  s.translational.resize(dofs);
  for (Eigen::Index k = 0; k < dofs; k++) {
    double second = 0.0, fourth = 0.0, centroid = 0.0;
    for (Eigen::Index i = 0; i < particles; i++) {
      const double x = s.modes.col(k).segment<3>(per_particle * i).squaredNorm();
      const double w = s.modes.col(k).segment(per_particle * i, per_particle).squaredNorm();
      second += w;
      fourth += w * w;
      centroid += x;
    }
    s.participation[k] = fourth > 0.0 ? second * second / ((double) particles * fourth) : 0.0;
    s.translational[k] = second > 0.0 ? centroid / second : 0.0;
  }
  const double largest = dofs ? s.eigenvalues.cwiseAbs().maxCoeff() : 0.0;
  s.threshold = zero_tolerance * largest;
  for (Eigen::Index k = 0; k < dofs; k++) {
    if (std::fabs(s.eigenvalues[k]) <= s.threshold) s.zero++;
    if (s.eigenvalues[k] < -s.threshold) s.negative++;
  }
  return s;
}

}    // namespace PolyGeom
