// One overlap kernel behind plain functions in namespace KERNEL_NS, so that two versions of the
// kernel (each compiled with -DPolyGeom=<its own namespace>) can be timed in one process.
#include "polyhedron_overlap.h"

#include "adapter.h"

#include <fstream>

using namespace PolyGeom;

namespace {
std::vector<ConvexShape> shapes;
OverlapCalculator calculator;
}    // namespace

namespace KERNEL_NS {

void load(const std::string &library)
{
  std::ifstream in(library);
  shapes = read_shape_library(in, library);
}

double circumradius(int shape) { return shapes[shape].circumradius; }

double overlap(int shape, const Frame &a, const Frame &b, bool gradients)
{
  Overlap out;
  calculator.compute(shapes[shape], Pose{a.x, a.q}, shapes[shape], Pose{b.x, b.q}, out,
                     gradients ? WANT_GRADIENT | WANT_TORQUE : WANT_VOLUME);
  return out.volume + out.grad_xA[0] + out.grad_rotA[0];
}

void fields(int shape, const Frame &a, const Frame &b, double *out)
{
  Overlap o;
  calculator.compute(shapes[shape], Pose{a.x, a.q}, shapes[shape], Pose{b.x, b.q}, o, WANT_GRADIENT | WANT_TORQUE);
  out[0] = o.volume;
  for (int d = 0; d < 3; d++) {
    out[1 + d] = o.grad_xA[d];
    out[4 + d] = o.grad_rotA[d];
    out[7 + d] = o.grad_rotB[d];
  }
}

}    // namespace KERNEL_NS
