#pragma once
// Optional smoothing of a result (issue: `zoomorph design --smooth`): Loop subdivision
// through OpenSubdiv (Far::TopologyRefiner, SCHEME_LOOP, uniform refinement), `levels`
// times; each level quadruples the faces and moves every vertex towards the Loop limit
// surface, rounding the voxel-scale facets of the volumetric merge. Creases and
// boundaries are not tagged (the result is closed). Only this .cpp includes OpenSubdiv.
#include "geometry/TriangleMesh.h"

#include <atomic>

namespace zm {

/// Throws UsageError for levels outside [1, 3] or an empty mesh; InputError when
/// OpenSubdiv refuses the topology; CancelledError when *cancel turns true (checked
/// between levels — each level is refined from the previous one, which is the same
/// surface as refining all levels at once — and while copying the result).
TriangleMesh loopSubdivide(const TriangleMesh& mesh, int levels = 1, const std::atomic<bool>* cancel = nullptr);

}  // namespace zm
