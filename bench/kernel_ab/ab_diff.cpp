// How far the working tree's overlap kernel's answers are from another version's
// (DIFF=1 bench/kernel_ab.sh builds and runs it): per solid, 200000 random poses with B's centre
// within the bounding-sphere cutoff; the largest relative difference of V (above and below
// V = 1e-6), of grad V (relative to |grad V|) and of the torques (relative to |grad V| R), and the
// poses where only one of the two finds an overlap.
#include "adapter.h"
#include "poses.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

int main()
{
  current::load(SHAPE_LIBRARY);
  baseline::load(SHAPE_LIBRARY);
  std::printf("| pair | overlapping poses | V > 1e-6 | V < 1e-6 | grad V / abs(grad V) | torques / (abs(grad V) R) | "
              "V > 0 in one only |\n|---|---:|---:|---:|---:|---:|---:|\n");
  for (int solid = 0; solid < 5; solid++) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    const double radius = current::circumradius(solid);
    double large = 0.0, small = 0.0, grad = 0.0, torque = 0.0;
    int overlapping = 0, disagree = 0;
    for (int k = 0; k < 200000; k++) {
      const Eigen::Vector3d dir(uni(rng), uni(rng), uni(rng));
      if (dir.norm() > 1.0 || dir.norm() < 1e-3) continue;
      const Frame a{Eigen::Vector3d::Zero(), random_rotation(rng)};
      const Frame b{2.0 * radius * 0.5 * (uni(rng) + 1.0) * dir.normalized(), random_rotation(rng)};
      double now[10], before[10];
      current::fields(solid, a, b, now);
      baseline::fields(solid, a, b, before);
      if ((now[0] > 0.0) != (before[0] > 0.0)) disagree++;
      if (!(now[0] > 0.0 && before[0] > 0.0)) continue;
      overlapping++;
      const double dv = std::fabs(now[0] - before[0]) / before[0];
      (before[0] > 1e-6 ? large : small) = std::max(before[0] > 1e-6 ? large : small, dv);
      const double g = std::sqrt(before[1] * before[1] + before[2] * before[2] + before[3] * before[3]);
      for (int d = 1; d < 4; d++) grad = std::max(grad, std::fabs(now[d] - before[d]) / g);
      for (int d = 4; d < 10; d++) torque = std::max(torque, std::fabs(now[d] - before[d]) / (g * radius));
    }
    std::printf("| %s | %d | %.1e | %.1e | %.1e | %.1e | %d |\n", SOLIDS[solid], overlapping, large, small, grad, torque,
                disagree);
  }
}
