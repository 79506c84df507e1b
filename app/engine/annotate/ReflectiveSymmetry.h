#pragma once
// How mirror-symmetric a mesh is about each of the three coordinate planes through its
// area centroid: a cue for the upright (UprightEstimate.h). Man-made objects and animals
// are nearly always bilaterally symmetric and their up direction lies *in* the symmetry
// plane (Fu et al. 2008, "Upright orientation of man-made objects", use the same cue), so
// the normal of the best plane is an unlikely up axis — a lying horse or fish rests on
// its symmetric flank.
//
// Measure: n surface points sampled uniformly by area (fixed seed: deterministic) are
// reflected across the plane x_a = c_a; for each reflected point the distance to the
// nearest sample is found on a uniform grid; the mean distance divided by the bounding-box
// diagonal is the asymmetry of axis a (0 = a perfect mirror; about 0.005–0.01 for a
// symmetric real scan at n = 2000, 0.05 and up for a clearly asymmetric pose).
// Input: a mesh with positive area. Output: asymmetry per axis (x, y, z).
#include "geometry/TriangleMesh.h"

#include <array>
#include <vector>

namespace zm {

/// `count` points uniformly distributed over the surface by area (deterministic for a
/// given seed). Empty for a mesh without area.
std::vector<Vec3> sampleSurface(const TriangleMesh& mesh, int count, unsigned seed = 1);

/// Mean nearest-neighbour distance of the reflected samples, / diagonal, per axis.
std::array<double, 3> axisPlaneAsymmetry(const TriangleMesh& mesh, int samples = 2000);

}  // namespace zm
