#pragma once
// Bilateral symmetry between the segments of a shape, for the correspondence search's
// rule that only bilaterally symmetric correspondences are considered (Section 7.1).
//
// The mirror plane is taken perpendicular to one of the two horizontal axes (the shapes
// are upright, and designers model them facing along an axis), through the area-weighted
// centroid. Segment s mirrors to t when s's reflected junction (SegmentPoints.h: where it
// meets the rest of the shape) lies within `tolerance` (a fraction of the shape's
// bounding-box diagonal) of t's junction, t is the nearest such segment and vice versa,
// and their areas differ by less than a factor 1.6 (equal junctions — two segments that
// meet only each other — are told apart by their reflected centroids). Junctions, not centroids, because a
// real animal is posed: a walking horse's left legs swing forward and its right legs back,
// so their centroids are far from mirror images while their hips are not. A segment
// mirroring to itself lies on the plane (a torso, a seat). The shape counts as symmetric
// about an axis when at least `minCoverage` of its area has a mirror; of the axes that
// qualify, the one whose distinct mirror pairs cover the most area wins (a sitting teddy is
// also thin front to back, so every part lies within tolerance of that plane and mirrors
// itself: a plane that pairs nothing is the weaker reading), then the one covering most.
#include "optimize/SegmentPoints.h"

#include <map>

namespace zm {

struct BilateralSymmetry {
    int normalAxis = -1;     ///< world axis normal to the mirror plane; -1: not symmetric
    double planeOffset = 0;  ///< the plane's coordinate along normalAxis
    double coverage = 0;     ///< fraction of the area whose segment has a mirror
    std::map<int, int> mirror;  ///< segment id → mirrored segment id (only matched ones)

    bool symmetric() const { return normalAxis >= 0; }
    /// The mirror of a segment, or -1.
    int mirrorOf(int segment) const;
    /// −1, 0 or +1: which side of the plane the point lies on (0 within `band` of it).
    int side(const Vec3& p, double band) const;
};

/// Which side of the mirror plane a mirrored segment is on: −1 or +1, opposite for the two
/// segments of a mirror pair; 0 for a segment without a distinct mirror. Decided within the
/// pair (its junction against its mirror's, then its centroid against its mirror's), not by
/// the plane alone: a posed animal's crossed legs (a walking horse's front legs both right of
/// the plane) would otherwise both count as right, and the search would pair both onto the
/// same side of the base.
int sideOfMirrorPair(const BilateralSymmetry& symmetry, const std::vector<SegmentPoints>& segments, const SegmentPoints& segment);

BilateralSymmetry detectBilateralSymmetry(const std::vector<SegmentPoints>& segments, int upAxis, double diagonal,
                                          double tolerance = 0.06, double minCoverage = 0.8);

}  // namespace zm
