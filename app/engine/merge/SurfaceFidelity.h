#pragma once
// How faithfully a merge result keeps its inputs away from the seam (issue 14, point 8).
//
// Paper Section 7.3 changes the inputs only where they meet ("implicit smoothing ... at the
// locations where the base shape and animal shape intersect"); everywhere else the result
// should be the deformed base and animals themselves. For every result face, its centroid
// is matched to the closest face of every input; the closest input is the face's owner.
// A face is measured when
//   - every other input is farther than `seamVoxels` voxels (away from the seam), and
//   - its owner is within `onInputVoxels` voxels (faces farther from every input are cut
//     surfaces of the removals, which no input describes; they are counted, not measured).
// The figure is the angle between the face's normal and its owner face's normal, and the
// centroid's distance to the owner.
#include "geometry/TriangleMesh.h"

#include <vector>

namespace zm {

struct FidelityOptions {
    double voxelSize = 0;       ///< 0: the diagonal of the inputs' bounds / 256 (the merge's default)
    double seamVoxels = 2;      ///< faces this close to another input are the seam
    double onInputVoxels = 1;   ///< faces farther than this from every input are cuts
};

struct FidelityReport {
    int faces = 0;              ///< result faces
    int measured = 0;           ///< away from the seam and on an input
    int seam = 0, cut = 0;      ///< left out (see above)
    double angleP50 = 0, angleP90 = 0, angleP99 = 0, angleMax = 0;  ///< degrees
    double distanceP90 = 0, distanceMax = 0;                        ///< model units
    std::vector<int> measuredByInput;         ///< measured faces owned by each input
    std::vector<double> angleP90ByInput;      ///< degrees, per input (base first)
    double voxelSize = 0;
};

/// Throws UsageError for an empty result or no inputs.
FidelityReport surfaceFidelity(const TriangleMesh& result, const std::vector<TriangleMesh>& inputs,
                               const FidelityOptions& options = {});

}  // namespace zm
