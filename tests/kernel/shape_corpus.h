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

// The convex hull of the points by qhull, as a shape (make_shape may refuse it, naming why).
ConvexShape hull_of(const std::vector<Vec3> &points, const std::string &name);
std::vector<Vec3> points_on_ellipsoid(std::mt19937_64 &rng, int npoints);
// a unit cube's corners and points on its faces, all shaken by up to `jitter`
std::vector<Vec3> points_near_cube(std::mt19937_64 &rng, int npoints, double jitter);
// a unit disc `thickness` thick (points near one plane) and one apex 0.3 above it
std::vector<Vec3> points_near_plane(std::mt19937_64 &rng, int npoints, double thickness);

PolyGeom::Quat random_rotation(std::mt19937_64 &rng);

// Intersection volume by an independent route: the vertices of A∩B (vertices of one inside the
// other, edges of one crossing faces of the other), then qhull's convex hull volume.
double oracle_volume(const ConvexShape &a, const Pose &pa, const ConvexShape &b, const Pose &pb);

}    // namespace PolyTest

#endif
