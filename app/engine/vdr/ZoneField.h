#pragma once
// The volumetric design restriction of a (deforming) base shape: the zone r(p) of
// Eq. (1) at any point, with the by-products the energy terms read (EvaluationContext:
// zones, inside flags, distances and distance gradients of the animal vertices).
//
// Usage per energy evaluation: updateVertices(deformed base vertices) -- a BVH refit --
// then evaluate(animal vertices, result).
//
// Eq. (1) takes the label of "the" closest face. Outside a convex edge or corner the closest
// point is on the edge, shared by several faces; where they carry different labels (a table
// top's restricted upper face and its free side), the face whose plane p lies most in front
// of (largest n·(p - c)) gives the label: above the edge the top's, beside it the side's.
// Without this rule the lowest face index decided, and a decimated proxy of the same base
// decided differently from the full mesh: the energy saw a bird's head above a table top as
// free (and visible) while the merge of the full mesh carved it away.
//
// The ground (an extension of Eq. 1 for the merge): with setGround(up), the design stands
// on the plane through the deformed base's lowest point along `up`, and everything below it
// is restricted, with the zone kGroundZone (-2) -- nothing of a printed design can stand in
// the floor, so the merge cuts what pokes through it there. The merge tells the two kinds
// of restricted apart: the cut on the floor is the design's sole, so removing a base leg
// never "reveals" it. Without it, a teddy pushed through a table's floor left a stub 2
// voxels below the table's feet at a zone boundary, and the result rocked on the stub
// (table-147 + teddy-165, session 14). The energy's ZoneField has no ground (measured in
// session 14: with it, 36 of the 70 suite pairs changed and the median coincidence fell
// 0.17 -> 0.16, default pairs 0.23 -> 0.19: without the stand-on-your-buried-feet reading
// of an animal below the floor, the energy preferred animals beside rocking chairs and under
// lamps), so its standing term still stands a design on animal parts below the base.
//
// Preconditions: one label per base face, each beta > 0 or +inf (not NaN), otherwise
// UsageError; the base mesh as SignedDistanceField.h requires (non-empty, indices in
// range, finite, outward). Thread safety: const queries are concurrent;
// updateVertices() is exclusive.
#include "shape/Shape.h"
#include "vdr/SignedDistanceField.h"
#include "vdr/ZoneFunction.h"

#include <cstdint>
#include <vector>

namespace zm {

/// Per point, structure of arrays (what EvaluationContext hands out as ArrayViews).
struct ZoneQueryResult {
    std::vector<std::int8_t> zone;     ///< r(p): +1 free, -1 restricted
    std::vector<std::uint8_t> inside;  ///< 1 where gamma <= 0 (inside or on the base)
    std::vector<double> distance;      ///< unsigned distance d(p) to the base
    std::vector<int> face;             ///< the closest base face f^
    std::vector<Vec3> gradient;        ///< unit gradient of d: from the closest point to p

    std::size_t size() const { return zone.size(); }
    void resize(std::size_t n);
};

/// The zone of a point below the ground plane (setGround): restricted.
inline constexpr int kGroundZone = -2;

struct ZoneSample {
    int zone = 1;
    DistanceSample distance;
};

class ZoneField {
public:
    ZoneField(const TriangleMesh& base, std::vector<VdrLabel> faceLabels,
              const SignedDistanceOptions& options = {});
    /// Labels from the shape's segments and per-face overrides (Shape::faceLabel).
    explicit ZoneField(const Shape& base, const SignedDistanceOptions& options = {});

    /// New positions of the base vertices (same faces): refit (and move the ground with
    /// the base's lowest point).
    void updateVertices(const std::vector<Vec3>& vertices);
    /// Make the half-space below the base's lowest point along `up` (unit) restricted
    /// (kGroundZone), from a hair (1e-4 of the base's diagonal) below that point.
    void setGround(const Vec3& up);
    bool hasGround() const { return hasGround_; }
    /// Whether p is below the ground (then zone(p) is kGroundZone), without a distance query.
    bool belowGround(const Vec3& p) const { return hasGround_ && up_.dot(p) < groundLevel_ - groundTolerance_; }
    /// The ground plane's height along the up vector (valid when hasGround()).
    double groundLevel() const { return groundLevel_; }

    int zone(const Vec3& p) const { return query(p).zone; }
    ZoneSample query(const Vec3& p, int hintFace = -1) const;
    /// query() for every point, in parallel. With `reuseFaces`, out.face from the previous
    /// call (same number of points, moved a little) seeds the closest-point searches:
    /// faster for coherent evaluations, identical results.
    void evaluate(const std::vector<Vec3>& points, ZoneQueryResult& out, bool reuseFaces = false) const;

    const std::vector<VdrLabel>& labels() const { return labels_; }
    const SignedDistanceField& distanceField() const { return field_; }

private:
    int labelledFace(const DistanceSample& d) const;
    void placeGround(const std::vector<Vec3>& vertices);

    SignedDistanceField field_;
    std::vector<VdrLabel> labels_;
    // Faces around each vertex (CSR), and whether they carry different labels.
    std::vector<int> vertexFaceStart_, vertexFaces_;
    std::vector<std::uint8_t> labelBorderVertex_;
    bool hasGround_ = false;
    Vec3 up_ = Vec3::Zero();
    double groundLevel_ = 0, groundTolerance_ = 0;
};

}  // namespace zm
