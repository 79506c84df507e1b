#pragma once
// The Labels dock's fill tool: the faces reachable from a clicked face across shared edges
// without leaving the clicked face's segment (the whole connected component when the
// shape is not segmented). One click paints that region, as one undo step.
#include <QVector>

#include <vector>

namespace zm {
struct TriangleMesh;
}

namespace zm::gui {

/// Faces of the region around `seed`, in ascending order; empty when `seed` is out of range.
/// `faceSegments` may be empty (no segmentation) or hold one id per face.
QVector<int> fillRegion(const TriangleMesh& mesh, const std::vector<int>& faceSegments, int seed);

}  // namespace zm::gui
