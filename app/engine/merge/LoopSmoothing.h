#pragma once
// Optional smoothing of a result (issue: `zoomorph design --smooth`): Loop subdivision
// through OpenSubdiv (Far::TopologyRefiner, SCHEME_LOOP, uniform refinement), `levels`
// times; each level quadruples the faces and moves every vertex towards the Loop limit
// surface, rounding the voxel-scale facets of the volumetric merge. Creases and
// boundaries are not tagged (the result is closed). Only this .cpp includes OpenSubdiv.
#include "geometry/TriangleMesh.h"

namespace zm {

/// Throws UsageError for levels outside [1, 3] or an empty mesh; InputError when
/// OpenSubdiv refuses the topology.
TriangleMesh loopSubdivide(const TriangleMesh& mesh, int levels = 1);

}  // namespace zm
