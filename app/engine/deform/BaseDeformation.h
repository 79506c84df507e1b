#pragma once
// The base shape's deformation model (paper Section 6.2, Fig. 8c): every part is scaled
// about its own centre and translated; translations follow from the scales so that
// adjacent parts stay attached.
//
//  - A *part* is a segment, or a group of segments that must share one transform
//    (constraints.sharedTransform, e.g. a chair's four legs in one cuboid).
//  - The parameters φ_b are the free scale variables: one per (part, axis), merged where
//    constraints.equalScale ties axes together (e.g. a wheel's x and y scales).
//  - Translations: for each contact c between parts P and Q, the two transforms must map
//    c to the same point: t_P − t_Q = T_Q(c) − T_P(c) (without translation). This
//    least-squares system (weighted by contact length, with a small pull of every t
//    towards 0 so it is well posed) is a graph Laplacian per axis, factorised once.
//    Afterwards a common shift keeps the lowest point on the ground and the horizontal
//    centre where it was, so a chair whose legs grow stands taller instead of sinking.
//  - A vertex shared by faces of several parts is moved by the mean of their transforms,
//    so the mesh stays closed.
//  - The floor counts as one more part: a part that stands on the ground at rest (its
//    lowest point within 1 % of the diagonal of the lowest point of the base: a chair's
//    legs, a lamp's foot, a tricycle's wheels) is attached to it, and adjacencyGap /
//    adjacencyMismatch include how far the scales lift it off the ground — a table whose
//    one leg the fit shortened stands on three and tips (the shift above grounds the
//    lowest point only). Grounded parts of one height share their up-axis scale
//    (BaseModelOptions), so scaling them never lifts one of them alone.
#include "deform/SegmentAdjacency.h"
#include "shape/Shape.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <memory>
#include <vector>

namespace zm {

/// p' = scale ⊙ (p − origin) + origin + translation
struct PartTransform {
    Vec3 scale = Vec3::Ones();
    Vec3 origin = Vec3::Zero();
    Vec3 translation = Vec3::Zero();
    Vec3 apply(const Vec3& p) const { return scale.cwiseProduct(p - origin) + origin + translation; }
};

struct BaseModelOptions {
    /// Grounded parts of one height (within 3 %) share their up-axis scale variable, as if
    /// the annotations tied them (the legs of a chair keep equal lengths and stay on the floor).
    bool groundedPartsShareHeight = true;
    /// Further equal-scale constraints, as if in the annotations: a proxy's model takes the
    /// ties its full-resolution model derived (derivedEqualScales), so both have the same
    /// variables whatever the proxy's tessellation does to heights and feet.
    std::vector<EqualScaleConstraint> extraEqualScales;
};

class BaseDeformationModel {
public:
    /// Precondition: the shape is segmented. Throws InputError (naming the shape) when a
    /// constraint names a segment that has no faces.
    explicit BaseDeformationModel(const Shape& base, const BaseModelOptions& options = {});
    ~BaseDeformationModel();
    BaseDeformationModel(const BaseDeformationModel&) = delete;
    BaseDeformationModel& operator=(const BaseDeformationModel&) = delete;

    int parameterCount() const { return variableCount_; }
    std::vector<double> restParameters() const { return std::vector<double>(variableCount_, 1.0); }
    int segmentCount() const { return segmentation_.count(); }
    int partCount() const { return static_cast<int>(parts_.size()); }
    const DenseSegmentation& segmentation() const { return segmentation_; }
    int partOfSegment(int denseSegment) const { return partOfSegment_[denseSegment]; }
    /// Human-readable name of variable k, e.g. "legs.y" (for reports and the GUI).
    std::string variableName(int k) const;

    /// Scale (x, y, z) of every dense segment for the given parameters.
    std::vector<Vec3> segmentScales(const std::vector<double>& params) const;
    /// One transform per part, translations solved for attachment and grounding.
    std::vector<PartTransform> partTransforms(const std::vector<double>& params) const;
    /// Transform of a dense segment (its part's).
    static const PartTransform& segmentTransform(const std::vector<PartTransform>& parts,
                                                 const BaseDeformationModel& model, int denseSegment) {
        return parts[model.partOfSegment_[denseSegment]];
    }
    /// How far the transforms pull adjacent parts apart: the largest distance, over the
    /// vertices shared by faces of two parts, between where the two parts' transforms take
    /// the vertex (0 at rest). Section 6.2 constrains the translations to preserve segment
    /// adjacencies; the least-squares translations do so only when the scales agree (a
    /// seat narrowed between two armrests that follow the back cannot reach both). The
    /// mesh stays closed (a shared vertex takes the mean), so a gap shows as faces
    /// stretched across it: slivers where the part was joined.
    double adjacencyGap(const std::vector<PartTransform>& transforms) const;
    /// How far the transforms lift the parts that stood on the ground off it: the largest
    /// height, over those parts, of a part's lowest point above the lowest point of all
    /// parts (0 at rest, and when fewer than two parts stand on the ground). Included in
    /// adjacencyGap.
    double groundGap(const std::vector<PartTransform>& transforms) const;
    /// The parts that stand on the ground at rest.
    std::vector<int> groundedParts() const;
    /// The up-axis ties of grounded parts of one height (BaseModelOptions), as equal-scale
    /// constraints on segment ids; empty without groundedPartsShareHeight.
    const std::vector<EqualScaleConstraint>& derivedEqualScales() const { return derivedEqualScales_; }
    /// The same mismatch as vectors, T_P(v) − T_Q(v), at a few shared vertices of every pair
    /// of adjacent parts (the extremes of their shared vertices along each axis: where a
    /// seam's ends part first), for fits that keep the parts attached (BaseFit.h); then, for
    /// each grounded part, its lift off the ground (groundGap) as a vector along up.
    std::vector<Vec3> adjacencyMismatch(const std::vector<PartTransform>& transforms) const;
    /// Deformed vertex positions of the base mesh.
    void deform(const std::vector<double>& params, std::vector<Vec3>& out) const;
    void deform(const std::vector<PartTransform>& transforms, std::vector<Vec3>& out) const;

private:
    struct Part {
        std::vector<int> segments;
        Vec3 origin = Vec3::Zero();
        std::string name;
    };
    void applyTransforms(const std::vector<PartTransform>& transforms, std::vector<Vec3>& out) const;
    /// Per grounded part, the height of its lowest point above the lowest point of all parts.
    std::vector<double> groundLifts(const std::vector<PartTransform>& transforms) const;

    const TriangleMesh& mesh_;
    Eigen::AlignedBox3d restBox_;  // mesh_'s bounds, kept: the grounding of every solve needs them
    DenseSegmentation segmentation_;
    std::vector<Part> parts_;
    std::vector<int> partOfSegment_;
    std::vector<SegmentContact> contacts_;    // between different parts, part indices in a/b
    std::vector<int> variableOf_;             // (part*3 + axis) -> variable
    int variableCount_ = 0;
    std::vector<std::vector<int>> vertexParts_;  // parts touching each vertex
    struct SharedSample {
        int vertex, partA, partB;
    };
    std::vector<SharedSample> sharedSamples_;  // adjacencyMismatch's vertices
    std::vector<int> sharedVertices_;          // vertices of two or more parts (adjacencyGap's)
    std::vector<int> lowestVertex_;            // per part, its lowest vertex along up (kept by its own transform)
    std::vector<int> grounded_;                // parts standing on the ground at rest (two or more, or none)
    std::vector<double> restLifts_;            // their groundLifts at rest (subtracted)
    std::vector<EqualScaleConstraint> derivedEqualScales_;
    int upAxis_ = 1;
    std::unique_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>> solver_;
};

/// E_df^b of Eq. (4) for these scales (see zoomorph/sdk/math/BaseScaleEnergy.h).
double baseDeformationEnergy(const std::vector<Vec3>& segmentScales);

}  // namespace zm
