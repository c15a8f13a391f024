// The pairs one force evaluation meets near jamming, in their natural mix of separated and
// touching: every pair (periodic images included) of an example's final packing
// (examples/jam/data.jam_*, 25 particles) whose centres lie closer than the sum of the
// circumradii, where the kernel's first test lets them through. Used by bench_overlap and
// kernel_ab as the regime "packing", next to the random poses of the other regimes.
#ifndef POLYHEDRON_BENCH_PACKING_PAIRS_H
#define POLYHEDRON_BENCH_PACKING_PAIRS_H

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace PackingBench {

struct Pair {
  Eigen::Vector3d xa, xb;
  Eigen::Quaterniond qa, qb;
};

// the example data file of each solid, in the shape library's order
inline std::string data_file(const std::string &examples_dir, int solid)
{
  const char *names[] = {"tetra", "cube", "octa", "dodeca", "icosa"};
  return examples_dir + "/data.jam_" + names[solid];
}

// The pairs of the packing in a write_data file of atom style polyhedron (id type x y z qw qi qj
// qk ix iy iz, cubic periodic box).
inline std::vector<Pair> packing_pairs(const std::string &path, double cutoff)
{
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::string line;
  double lo = 0.0, hi = 0.0;
  std::vector<Eigen::Vector3d> x;
  std::vector<Eigen::Quaterniond> q;
  while (std::getline(in, line)) {
    if (line.find("xlo xhi") != std::string::npos) std::istringstream(line) >> lo >> hi;
    if (line.rfind("Atoms", 0) != 0) continue;
    std::getline(in, line);    // the blank line after the section header
    while (std::getline(in, line) && !line.empty()) {
      std::istringstream row(line);
      int id, type;
      double v[7];
      row >> id >> type;
      for (double &c : v) row >> c;
      x.emplace_back(v[0], v[1], v[2]);
      q.push_back(Eigen::Quaterniond(v[3], v[4], v[5], v[6]).normalized());
    }
  }
  if (x.empty() || !(hi > lo)) throw std::runtime_error("no atoms or no box in " + path);
  const double box = hi - lo;
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j)
      for (int a = -1; a <= 1; ++a)
        for (int b = -1; b <= 1; ++b)
          for (int c = -1; c <= 1; ++c) {
            const Eigen::Vector3d xb = x[j] + box * Eigen::Vector3d(a, b, c);
            if ((xb - x[i]).norm() < cutoff) pairs.push_back({x[i], xb, q[i], q[j]});
          }
  if (pairs.empty()) throw std::runtime_error("no pair within the cutoff in " + path);
  return pairs;
}

}    // namespace PackingBench

#endif
