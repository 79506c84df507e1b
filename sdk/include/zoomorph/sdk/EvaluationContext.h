#pragma once
// What an energy term reads. The host implements this interface; every quantity is
// computed lazily, at most once per evaluation, and shared by all terms that ask for it
// (deformed proxies, zones, inside flags, distances, visibility). Terms must not keep
// views beyond the evaluate() call.
#include "zoomorph/sdk/MeshView.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace zm::sdk {

/// Compressed adjacency: neighbours of vertex v are indices[offsets[v] .. offsets[v+1]).
struct Adjacency {
    ArrayView<int> offsets;
    ArrayView<int> indices;
};

/// Visible salient area per camera view (Eq. 6).
struct SalientVisibility {
    double salientArea = 0;                 ///< A(V_vs): total area of salient animal faces
    std::vector<double> visibleAreaPerView; ///< A(V_vs^ω) for each camera ω
};

class EvaluationContext {
public:
    virtual ~EvaluationContext() = default;

    // ---- the animal shape (proxy), rest and deformed by the current configuration
    virtual MeshView animalRest() = 0;
    virtual MeshView animalDeformed() = 0;
    virtual ArrayView<Eigen::Vector3d> animalVertexNormals() = 0;  ///< of the deformed proxy
    virtual Adjacency animalVertexNeighbours() = 0;
    virtual ArrayView<std::uint8_t> animalFaceSalient() = 0;        ///< 1 = salient
    virtual ArrayView<Eigen::Vector3d> animalRestHandles() = 0;
    virtual ArrayView<Eigen::Vector3d> animalHandles() = 0;         ///< φ_a
    virtual bool animalDeformationValid() = 0;                      ///< C(φ_a) == 0
    /// K_g of Eq. (7): the largest geodesic distance between two animal vertices (rest).
    virtual double animalGeodesicDiameter() = 0;
    /// D_m of Eq. (3): the median deformation energy seen in the correspondence search
    /// (1 until a search has established it).
    virtual double deformationNormalizer() = 0;

    // ---- the base shape (proxy), rest and deformed
    virtual MeshView baseRest() = 0;
    virtual MeshView baseDeformed() = 0;
    /// φ_b: per base segment (dense index 0..k-1) scale along x, y, z.
    virtual ArrayView<Eigen::Vector3d> baseSegmentScales() = 0;

    // ---- relations between the two, per deformed animal vertex
    /// r(p) of Eq. (1) at each animal vertex: +1 free, -1 restricted.
    virtual ArrayView<std::int8_t> animalVertexZones() = 0;
    /// 1 where the vertex lies inside the deformed base.
    virtual ArrayView<std::uint8_t> animalVertexInsideBase() = 0;
    /// Unsigned distance d(v) to the deformed base surface.
    virtual ArrayView<double> animalDistanceToBase() = 0;
    /// Unit gradient (∇d)_v of the distance field: from the closest base point to v.
    virtual ArrayView<Eigen::Vector3d> animalDistanceGradient() = 0;
    /// V_r of Eq. (5): indices of uniformly sampled animal vertices.
    virtual ArrayView<int> registrationSamples() = 0;
    /// Diagonal of the bounding box enclosing both deformed shapes.
    virtual double sceneDiagonal() = 0;
    /// Eq. (6) inputs: eight cameras on a horizontal ring; animal geometry in restricted
    /// zones is not rendered.
    virtual const SalientVisibility& salientVisibility() = 0;

    // --- SDK 1.1 (appended: plugins built against 1.0 keep their vtable layout) ---
    /// The base's up direction (its annotations' up axis and sign): unit, axis-aligned. The
    /// ground is the plane below both shapes orthogonal to it.
    virtual Eigen::Vector3d up() = 0;

    // --- SDK 1.2 (appended, with a default: 1.0 and 1.1 plugins and mock contexts unchanged) ---
    /// Eq. (6)'s inputs for the animal by itself: its rest proxy with every face drawn and
    /// no base, under the same eight views. What the animal shows of its salient parts when
    /// nothing hides them (its own body hides the far side: Eq. 6 is about 0.3 for a horse's
    /// head). The same for every configuration of a problem. Empty (salientArea 0) when the
    /// host does not provide it.
    virtual const SalientVisibility& salientVisibilityAlone() {
        static const SalientVisibility none;
        return none;
    }

    // --- SDK 1.4 (appended: a plugin built against 1.0–1.3 reads only the functions above).
    /// The VDR sign of each face of the base proxy (baseDeformed().faces, same order): +1
    /// where the face's label is free (α ≥ 0 in Eq. 1: the animal may cover it), −1 where it
    /// is restricted (a seat's sitting side, a mug's inside). The same for every
    /// configuration of a problem. Empty when the host does not provide it.
    virtual ArrayView<std::int8_t> baseFaceZones() { return {}; }

    // --- SDK 1.5 (appended: a plugin built against 1.0–1.4 reads only the functions above).
    /// How far the configuration's base scales pull adjacent base parts apart (Section 6.2
    /// constrains the translations to preserve segment adjacencies, which least squares can
    /// do only when adjacent scales agree): the largest distance, over the vertices two parts
    /// share, between where the two parts' transforms take the vertex, over the rest base's
    /// bounding-box diagonal. 0 at rest; 0 when the host does not provide it. Since SDK 1.6
    /// the floor counts as a part: a part that stood on the ground at rest and is lifted off
    /// it (a table leg the scales shortened, which leaves the table on three legs) is a gap
    /// of its lift.
    virtual double baseAdjacencyGap() { return 0; }

    // --- SDK 1.6 (appended: a plugin built against 1.0–1.5 reads only the functions above).
    /// The segment id of each face of the base proxy (baseDeformed().faces, same order), as
    /// in the base's segmentation: which of the base's parts (a seat, a leg, a mug's handle)
    /// the face belongs to. The same for every configuration of a problem. Empty when the
    /// host does not provide it.
    virtual ArrayView<int> baseFaceSegments() { return {}; }
};

}  // namespace zm::sdk
