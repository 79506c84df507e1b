#pragma once
// The local transform that aligns an animal segment a with a base segment b (Section 7.1:
// "local transformations ... completely determined by their segment pair, computed in
// advance for each possible segment pair"; the paper uses non-rigid ICP).
//
// Here: an axis-aligned affine map p ↦ s ⊙ p + t in the base's (upright) frame, fitted by
// symmetric ICP. Rotations are not part of the map because the search already turns the
// whole animal about the up axis and the ARAP fill-in bends the rest; per-axis scales let
// a horse's leg become as long as a chair's leg. Start: bounding box onto bounding box;
// then iterations of (closest points both ways → per-axis least squares for s_k, t_k).
// The anisotropy is limited (each s_k within a factor `maxAnisotropy` of the geometric
// mean) so that a segment is stretched, not flattened into a plane.
#include "geometry/TriangleMesh.h"

#include <vector>

namespace zm {

struct AxisAffineMap {
    Vec3 scale = Vec3::Ones();
    Vec3 shift = Vec3::Zero();
    Vec3 apply(const Vec3& p) const { return scale.cwiseProduct(p) + shift; }
};

struct SegmentAlignment {
    AxisAffineMap map;
    double rms = 0;  ///< symmetric closest-point RMS distance after alignment
};

struct AlignmentOptions {
    int iterations = 12;
    int maxPoints = 200;         ///< subsample of each cloud used by ICP
    double maxAnisotropy = 2.0;
    double minScale = 0.0, maxScale = 1e300;  ///< limits of the geometric-mean scale
};

/// Throws InputError when either cloud is empty.
SegmentAlignment alignSegment(const std::vector<Vec3>& source, const std::vector<Vec3>& target,
                              const AlignmentOptions& options = {});

}  // namespace zm
