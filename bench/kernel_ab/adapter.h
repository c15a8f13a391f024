// The functions adapter.cpp defines, once per kernel version (namespaces current and baseline).
#include <Eigen/Geometry>

#include <string>

struct Frame {
  Eigen::Vector3d x;
  Eigen::Quaterniond q;
};

#define KERNEL_FUNCTIONS                                                              \
  void load(const std::string &library);                                              \
  double circumradius(int shape);                                                     \
  /* V, plus grad V and the torques when asked (their first components are added in) */ \
  double overlap(int shape, const Frame &a, const Frame &b, bool gradients);         \
  /* V, grad_xA, grad_rotA, grad_rotB into out[0..9] */                               \
  void fields(int shape, const Frame &a, const Frame &b, double *out);

namespace current {
KERNEL_FUNCTIONS
}
namespace baseline {
KERNEL_FUNCTIONS
}
