// What accuracy the overlap kernel delivers, and at what cost: relative error of V and |grad V|
// against closed forms for overlaps from 1e-15 V_p to the deepest the closed form allows, for the
// three contact topologies, with the time per call at each size, and the floor that the input
// sets: the relative change of V when B's centre moves by half an ulp (its rounding), power * u / h
// for V ~ h^power. Writes CSV to stdout:
//   topology,volume,rel_error_volume,rel_error_gradient,rel_pose_rounding,ns_per_call
// Plot: /usr/bin/python3 tools/plot_accuracy.py bench/accuracy.csv bench/accuracy.png
#include "polyhedron_overlap.h"
#include "../tests/kernel/shape_corpus.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

using namespace PolyGeom;

namespace {

struct Case {
  const char *topology;
  int power;                                     // V ~ h^power
  double max_volume;
  std::function<double(double)> depth_of;        // depth h for a target volume
  std::function<double(double)> volume_of;       // V(h)
  std::function<double(double)> gradient_of;     // |grad V|, side faces included
  std::function<Pose(double)> pose_of;           // pose of B for depth h (A: unit cube at the origin)
};

double time_per_call(const ConvexShape &cube, const Pose &pa, const Pose &pb)
{
  OverlapCalculator calc;
  Overlap out;
  const int reps = 20000;
  const auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < reps; ++r) calc.compute(cube, pa, cube, pb, out, WANT_GRADIENT | WANT_TORQUE);
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / reps;
}

}    // namespace

int main()
{
  const ConvexShape &cube = PolyTest::platonic("cube");
  const double s3 = std::sqrt(3.0), s2 = std::sqrt(2.0);
  const Quat corner = Quat::FromTwoVectors(Vec3(1, 1, 1).normalized(), Vec3(-1, 0, 0));
  const Quat diamond(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitZ()));
  const Case cases[] = {
      {"vertex-face", 3, 0.5 * s3 * std::pow(0.2, 3), [=](double v) { return std::cbrt(2 * v / s3); },
       [=](double h) { return 0.5 * s3 * h * h * h; }, [=](double h) { return 1.5 * s3 * h * h; },
       [=](double h) { return Pose{Vec3(0.5 + 0.5 * s3 - h, 0.1, 0.05), corner}; }},
      {"edge-edge (parallel)", 2, 0.35 * 2.0, [](double v) { return std::sqrt(v / 0.35); },
       [](double h) { return 0.35 * h * h; }, [](double h) { return std::hypot(0.7 * h, 0.5 * h * h); },
       [=](double h) { return Pose{Vec3(s2 - h, 0.0, 0.3), diamond}; }},
      {"face-face", 1, 0.56, [](double v) { return v / 0.56; }, [](double h) { return 0.56 * h; },
       [](double h) { return std::sqrt(0.56 * 0.56 + 1.13 * h * h); },
       [](double h) { return Pose{Vec3(1.0 - h, 0.3, 0.2), Quat::Identity()}; }},
  };
  std::printf("topology,volume,rel_error_volume,rel_error_gradient,rel_pose_rounding,ns_per_call\n");
  for (const Case &c : cases)
    for (double target = 1e-15; target <= c.max_volume * 1.0001; target *= std::pow(10.0, 0.25)) {
      const double h = c.depth_of(target);
      // the diamond pose rotates A too: both cubes turned 45 degrees about z
      const bool both_rotated = std::string(c.topology).rfind("edge", 0) == 0;
      const Pose pa{Vec3::Zero(), both_rotated ? diamond : Quat::Identity()};
      OverlapCalculator calc;
      Overlap out;
      calc.compute(cube, pa, cube, c.pose_of(h), out, WANT_GRADIENT);
      const double exact = c.volume_of(h), grad = c.gradient_of(h);
      const double ev = std::abs(out.volume - exact) / exact, eg = std::abs(out.grad_xA.norm() - grad) / grad;
      const double xb = c.pose_of(h).x.x(), half_ulp = 0.5 * (std::nextafter(xb, HUGE_VAL) - xb);
      const double ns = time_per_call(cube, pa, c.pose_of(h));
      std::printf("%s,%.6e,%.6e,%.6e,%.6e,%.1f\n", c.topology, exact, ev, eg, c.power * half_ulp / h, ns);
    }
  return 0;
}
