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

    /// New positions of the base vertices (same faces): refit.
    void updateVertices(const std::vector<Vec3>& vertices);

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

    SignedDistanceField field_;
    std::vector<VdrLabel> labels_;
    // Faces around each vertex (CSR), and whether they carry different labels.
    std::vector<int> vertexFaceStart_, vertexFaces_;
    std::vector<std::uint8_t> labelBorderVertex_;
};

}  // namespace zm
