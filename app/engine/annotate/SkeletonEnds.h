#pragma once
// The end joints of a skeleton tree (joints with exactly one bone): an animal's feet, head
// and tail tips, a chair's feet. Used by the upright's legs cue (UprightEstimate.h) and by
// segment naming (SegmentNaming.h).
// Input: any skeleton (bones as joint pairs). Output: joint indices in increasing order.
#include "shape/Skeleton.h"

#include <vector>

namespace zm {

std::vector<int> skeletonEndJoints(const Skeleton& skeleton);

/// Positions of skeletonEndJoints.
std::vector<Vec3> skeletonEndPoints(const Skeleton& skeleton);

}  // namespace zm
