#pragma once
// Bilateral symmetry between the segments of a shape, for the correspondence search's
// rule that only bilaterally symmetric correspondences are considered (Section 7.1).
//
// The mirror plane is taken perpendicular to one of the two horizontal axes (the shapes
// are upright, and designers model them facing along an axis), through the area-weighted
// centroid. Segment s mirrors to t when s's reflected centroid lies within `tolerance`
// (a fraction of the shape's bounding-box diagonal) of t's centroid, t is the nearest
// such segment and vice versa, and their areas differ by less than a factor 1.6. A
// segment mirroring to itself lies on the plane (a torso, a seat). The axis whose
// mirrored segments cover the most area wins; the shape counts as symmetric when at
// least `minCoverage` of its area has a mirror.
//
// Real animals are seldom modelled in a mirror-symmetric pose: a walking horse's legs
// swing apart, a head turns, a tentacle curls (issue 14, session 10: 5 of the suite's 16
// real animals fail the test above, among them a horse at coverage 0.68 and an octopus at
// 0.77). Without symmetry the search pairs every segment with every segment under all
// four turns, and its node budget runs out at the first level (4 of 240 nodes expanded),
// so no correspondence of more than one pair is ever reached. The pose-tolerant test
// (detectBilateralSymmetryOfPose) is tried when the strict one fails: the plane goes
// through the trunk (the largest segment) rather than the area-weighted centroid, which
// a turned head pulls aside; the tolerance is 2.5 times as wide (0.15 of the diagonal: a
// walking horse's front legs are 0.11–0.14 apart from mirrored); a limb near the plane takes a
// distinct partner within the tolerance before itself; and when the trunk is elongated
// (horizontal extents differing by more than 1.5×) only its short axis can be the mirror
// normal, so that a horse's front legs never mirror its hind legs. The axis whose
// distinct pairs cover the most area wins; it must cover 0.75 of the area with at least
// one distinct pair.
#include "optimize/SegmentPoints.h"

#include <map>

namespace zm {

struct BilateralSymmetry {
    int normalAxis = -1;     ///< world axis normal to the mirror plane; -1: not symmetric
    double planeOffset = 0;  ///< the plane's coordinate along normalAxis
    double coverage = 0;     ///< fraction of the area whose segment has a mirror
    bool poseTolerant = false;  ///< found by the pose-tolerant test (see above)
    std::map<int, int> mirror;  ///< segment id → mirrored segment id (only matched ones)

    bool symmetric() const { return normalAxis >= 0; }
    /// The mirror of a segment, or -1.
    int mirrorOf(int segment) const;
    /// −1, 0 or +1: which side of the plane the point lies on (0 within `band` of it).
    int side(const Vec3& p, double band) const;
};

BilateralSymmetry detectBilateralSymmetry(const std::vector<SegmentPoints>& segments, int upAxis, double diagonal,
                                          double tolerance = 0.06, double minCoverage = 0.8);

/// The strict test above, and when it fails the pose-tolerant one (see above); `mesh` is the
/// mesh the segments index (for the trunk's extents).
BilateralSymmetry detectBilateralSymmetryOfPose(const TriangleMesh& mesh, const std::vector<SegmentPoints>& segments,
                                                int upAxis, double diagonal);

}  // namespace zm
