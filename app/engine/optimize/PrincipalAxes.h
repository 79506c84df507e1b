#pragma once
// The principal axes of a point cloud (the eigenvectors of its covariance): how elongated,
// flat or stout a segment is, and along which direction. Used by the local transforms of the
// correspondence search (SegmentAlignment.h, LimbWrap.h).
#include "geometry/TriangleMesh.h"

#include <vector>

namespace zm {

struct PrincipalAxes {
    Vec3 centroid = Vec3::Zero();
    Vec3 axis = Vec3::UnitX();        ///< unit, the direction of largest variance
    double major = 0, second = 0, minor = 0;  ///< the principal standard deviations, descending
    bool elongated(double ratio) const { return major > ratio * second && major > 0; }
};

/// Throws nothing; an empty cloud gives the defaults.
PrincipalAxes principalAxes(const std::vector<Vec3>& points);

}  // namespace zm
