// Shared test corpus: the five Platonic solids from potentials/platonic.poly, random convex
// hulls (built with qhull, independent of our code), and random poses with a printed seed.
#ifndef POLYHEDRON_TEST_SHAPE_CORPUS_H
#define POLYHEDRON_TEST_SHAPE_CORPUS_H

#include "polyhedron_overlap.h"

#include <random>
#include <string>
#include <vector>

namespace PolyTest {

using PolyGeom::ConvexShape;
using PolyGeom::Pose;
using PolyGeom::Vec3;

const std::vector<ConvexShape> &platonic_solids();
const ConvexShape &platonic(const std::string &name);

// Convex hull of `npoints` random points on an ellipsoid with semi-axes (1, 0.7, 0.5),
// faces triangulated by qhull and merged where coplanar by make_shape.
ConvexShape random_hull(std::mt19937_64 &rng, int npoints, const std::string &name);

PolyGeom::Quat random_rotation(std::mt19937_64 &rng);

// Intersection volume by an independent route: the vertices of A∩B (vertices of one inside the
// other, edges of one crossing faces of the other), then qhull's convex hull volume.
double oracle_volume(const ConvexShape &a, const Pose &pa, const ConvexShape &b, const Pose &pb);

}    // namespace PolyTest

#endif
