#include "annotate/SkeletonEnds.h"

namespace zm {

std::vector<int> skeletonEndJoints(const Skeleton& skeleton) {
    std::vector<int> degree(skeleton.joints.size(), 0);
    for (const Bone& b : skeleton.bones) {
        if (b.parent >= 0 && b.parent < skeleton.jointCount()) ++degree[b.parent];
        if (b.child >= 0 && b.child < skeleton.jointCount()) ++degree[b.child];
    }
    std::vector<int> out;
    for (int j = 0; j < skeleton.jointCount(); ++j)
        if (degree[j] == 1) out.push_back(j);
    return out;
}

std::vector<Vec3> skeletonEndPoints(const Skeleton& skeleton) {
    std::vector<Vec3> out;
    for (int j : skeletonEndJoints(skeleton)) out.push_back(skeleton.joints[j]);
    return out;
}

}  // namespace zm
