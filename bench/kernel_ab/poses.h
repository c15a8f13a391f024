// What ab_bench.cpp and ab_diff.cpp share: the solids of the shape library, in its order, and
// uniformly random rotations.
#include <Eigen/Geometry>

#include <random>

namespace {

const char *SOLIDS[] = {"tetrahedron", "cube", "octahedron", "dodecahedron", "icosahedron"};

Eigen::Quaterniond random_rotation(std::mt19937_64 &rng)
{
  std::normal_distribution<double> normal;
  return Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
}

}    // namespace
