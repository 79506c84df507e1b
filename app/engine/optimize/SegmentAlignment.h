#pragma once
// The local transform that aligns an animal segment a with a base segment b (Section 7.1:
// "local transformations ... completely determined by their segment pair, computed in
// advance for each possible segment pair"; the paper uses non-rigid ICP).
//
// Here: p ↦ s ⊙ (R (p − c) + c) + t in the base's (upright) frame, fitted by symmetric
// ICP. R, the rotation about the segment's centroid c, is the identity unless both
// segments are elongated and the animal segment is a limb (see `rotateLimbs`): then it
// is the smallest rotation that lays the limb's long axis along the base segment's, the
// end where the limb attaches to the body (its junction, SegmentPoints.h) towards the end
// where the base segment attaches to the rest of the base — a tentacle hangs down a
// chair's leg from the seat instead of lying across it. A segment that is not a limb (a
// torso: its junction is at its middle) keeps the identity, because turning it would tip
// the whole animal; the search turns the animal about the up axis only, and the ARAP
// fill-in bends the rest. Per-axis scales let a horse's leg become as long as a chair's
// leg. Start: bounding box onto bounding box (of the rotated points); then iterations of
// (closest points both ways → per-axis least squares for s_k, t_k). The anisotropy is
// limited (each s_k within a factor `maxAnisotropy` of the geometric mean) so that a
// segment is stretched, not flattened into a plane. A limb onto a stout part (a mug's body),
// which has no long axis to lay it along, is bent round it instead (LimbWrap.h; the search
// decides, CorrespondenceSearch.cpp).
#include "geometry/TriangleMesh.h"
#include "optimize/LimbWrap.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace zm {

struct AxisAffineMap {
    Vec3 scale = Vec3::Ones();
    Vec3 shift = Vec3::Zero();
    bool rotated = false;  ///< false: rotation is the identity (and pivot unused)
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Vec3 pivot = Vec3::Zero();
    /// Set: the limb is bent round a stout part (LimbWrap.h) and the map is wrap(p) + shift
    /// (scale and rotation unused). Shared: the search copies alignments per node.
    std::shared_ptr<const LimbWrap> wrap;
    /// The limb is fitted to the part's shape (laid along it or wrapped round it), not only
    /// moved and scaled onto it.
    bool fittedToPart() const { return rotated || wrap != nullptr; }
    Vec3 rotate(const Vec3& p) const { return rotated ? Vec3(rotation * (p - pivot) + pivot) : p; }
    Vec3 apply(const Vec3& p) const { return wrap ? Vec3(wrap->apply(p) + shift) : Vec3(scale.cwiseProduct(rotate(p)) + shift); }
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
    /// Lay an elongated limb along an elongated base segment (header comment). Elongated:
    /// the largest principal standard deviation at least `elongation` times the second. A
    /// limb: its junction lies at least `limbOffset` of that deviation from its centroid
    /// along the long axis.
    bool rotateLimbs = false;
    double elongation = 2.0;
    double limbOffset = 0.5;
};

/// Where each segment meets the rest of its shape (SegmentPoints::junction); null: unknown.
struct AlignmentAnchors {
    const Vec3* source = nullptr;
    const Vec3* target = nullptr;
};

/// Throws InputError when either cloud is empty.
SegmentAlignment alignSegment(const std::vector<Vec3>& source, const std::vector<Vec3>& target,
                              const AlignmentOptions& options = {}, const AlignmentAnchors& anchors = {});

}  // namespace zm
