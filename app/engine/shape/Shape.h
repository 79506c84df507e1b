#pragma once
// A shape: a triangle mesh, its per-face segmentation, and its annotations.
#include "geometry/TriangleMesh.h"
#include "shape/Annotations.h"

#include <string>
#include <vector>

namespace zm {

struct Shape {
    std::string name;
    TriangleMesh mesh;
    std::vector<int> faceSegments;  ///< one segment id per face; empty = unsegmented
    ShapeAnnotations annotations;

    bool segmented() const { return !faceSegments.empty(); }
    /// Sorted distinct segment ids present in faceSegments.
    std::vector<int> segmentIds() const;
    /// VDR label of face f: per-face override, else its segment's label, else free/∞.
    VdrLabel faceLabel(int f) const;
    /// Salience of face f: per-face override, else its segment's flag.
    bool faceSalient(int f) const;
};

}  // namespace zm
