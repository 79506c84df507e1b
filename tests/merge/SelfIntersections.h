#pragma once
// Test helper: pairs of faces of a mesh that intersect other than along their shared
// edge or vertex (CGAL's exact predicates). Kept in its own file: CGAL is slow to compile.
#include "geometry/TriangleMesh.h"

namespace zm::test {
long long selfIntersectingPairs(const TriangleMesh& mesh);
}
