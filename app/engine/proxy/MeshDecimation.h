#pragma once
// Decimated proxies. The optimiser evaluates the configuration energy thousands of times;
// it works on proxies of a few thousand faces, and only the output uses full resolution.
//
// decimateMesh: edge collapse (CGAL Surface_mesh_simplification, Lindstrom–Turk cost and
// placement, which preserves volume and boundaries) down to about `targetFaces`. The
// result keeps the input's topology (closed stays closed, one component stays one) and
// orientation. A mesh already at or below the target is returned unchanged.
// Precondition: the mesh passes validateMesh without errors.
//
// With `faceClasses` (one value per face), every edge between two faces of different
// classes is kept, with its end points where they are: each proxy face then lies inside one
// class region. The base proxy passes its segments and VDR labels, because a proxy face
// that cuts across a label border (a table top's restricted upper face and its free side)
// takes one label for both and moves the border of the zone function, Eq. (1): measured on
// table + bird, the energy saw the bird's head above the top as free and visible
// (E_vs -0.97) while the full-resolution merge carved all of it away (E_vs 0.00).
#include "geometry/TriangleMesh.h"

#include <vector>

namespace zm {

TriangleMesh decimateMesh(const TriangleMesh& mesh, int targetFaces, const std::vector<int>& faceClasses = {});

}  // namespace zm
