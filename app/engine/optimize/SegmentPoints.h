#pragma once
// The vertices of each segment of a segmented mesh, with the area-weighted centroid, the
// area and the junction (where the segment meets the others): the raw material of segment
// symmetry (SegmentSymmetry.h) and segment alignment (SegmentAlignment.h) in the
// correspondence search (Section 7.1).
#include "geometry/TriangleMesh.h"

#include <vector>

namespace zm {

struct SegmentPoints {
    int id = 0;                 ///< segment id as in faceSegments
    std::vector<int> vertices;  ///< vertex indices touched by the segment's faces, ascending
    Vec3 centroid = Vec3::Zero();
    double area = 0;
    /// The length-weighted mean of the midpoints of the edges the segment shares with other
    /// segments: where a limb attaches to the body. Unlike the centroid it hardly moves when
    /// the limb is posed (a walking horse's legs swing about their hips), which is why the
    /// symmetry test compares junctions. Equal to the centroid when the segment shares no
    /// edge (a separate component, the only segment).
    Vec3 junction = Vec3::Zero();
    bool hasJunction = false;
};

/// One entry per segment id present in faceSegments, ascending by id. Throws InputError
/// (naming `shapeName`) when faceSegments does not have one entry per face.
std::vector<SegmentPoints> segmentPoints(const TriangleMesh& mesh, const std::vector<int>& faceSegments,
                                         const std::string& shapeName);

/// At most `count` of the segment's vertices, evenly spaced in index order (deterministic).
std::vector<int> evenSubset(const std::vector<int>& vertices, int count);

}  // namespace zm
