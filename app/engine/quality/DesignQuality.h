#pragma once
// The design-quality figures of a finished design (issue 14): measured on the final merged
// mesh against the deformed inputs of the merge, independently of the energy that produced
// it. h is the merge's voxel size; every "within a voxel" below means a distance <= h.
//
//  animalKept   area fraction of the deformed animals' faces that are still on the result:
//               a face counts when its centroid is within h of the result's surface and is
//               not buried in the base, i.e. not deeper than h inside the deformed base with
//               its closest base face in a kept (not removed) segment — the same closest-face
//               rule by which the merge clears removed segments.
//  salientKept  the same over the salient animal faces (Shape::faceSalient); NaN when there
//               are none.
//  coincidence  area fraction of the deformed base's free-labelled faces (alpha = +1 under
//               faceLabels(), the labels the merge uses; removed segments included, they are
//               where the base was) whose centroid is within h of an animal's surface or
//               inside an animal: the "implicit correspondence" of Section 7.1.
//  intrusion    fraction of the result's vertices that are in a restricted zone of Eq. (1)
//               (ZoneField: the label of the closest base face and the signed distance
//               gamma) more than one voxel deep: restricted at the vertex v and at all of
//               v +- h g (g the unit gradient of the distance to the base: depth along
//               gamma), v +- h along each axis and v + h (+-1, +-1, +-1) / sqrt 3 — a sampled
//               ball of radius h. So the voxel copy of the base surface (|gamma| < h/2), a
//               cut that the merge made to within a voxel of a zone's boundary, and the
//               boundary between the zones of two differently labelled faces (where the
//               closest face changes) never count.
//  stands       the centre of mass of the result (uniform solid: signed-tetrahedron volume
//               integral) projected along the base's up axis lies inside the support polygon
//               — the convex hull of the vertices within `supportTolerance` of the lowest
//               point — by at least kStandMargin × the diagonal of the result's footprint
//               (its bounding box projected on the ground). standMargin is that signed
//               distance (> 0 inside) in model units, standMarginRelative divided by the
//               footprint diagonal. supportTolerance = max(h, 1 % of the height).
//  pieces, closed, manifold   geometry/MeshTopology (analyzeTopology), as the printability
//               report.
//  normalDeviationP90Degrees  90th percentile, over result faces away from the seam, of the
//               angle between the face's normal and the normal of the closest deformed-input
//               face (base or animal). Away from the seam: the face centroid is farther than
//               2h from the base surface or farther than 2h from every animal surface (the
//               seam is where both are near). Faces farther than 2h from every input surface
//               are new surface — cut caps of the VDR removals and scars of removed segments
//               — with no input normal to compare to: they are left out and counted in
//               newSurfaceFraction instead. NaN when no face qualifies.
//
// Cost: a BVH over the result, signed-distance fields over the base and each animal, and
// one closest-point query per animal face, base face and result face/vertex (parallel,
// TBB through vdr/MeshQuery): about a second for a 25k + 25k face design.
#include "geometry/TriangleMesh.h"
#include "merge/VolumetricMerge.h"
#include "shape/Shape.h"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace zm {

struct DesignQuality {
    static constexpr double kStandMargin = 0.01;  ///< of the footprint diagonal

    double animalKept = 0;
    double salientKept = std::numeric_limits<double>::quiet_NaN();
    double coincidence = 0;
    double intrusion = 0;
    bool stands = false;
    double standMargin = 0;          ///< model units, > 0 inside the support polygon
    double standMarginRelative = 0;  ///< standMargin / footprint diagonal
    int supportPoints = 0;           ///< vertices in the support band
    int pieces = 0;
    bool closed = false, manifold = false;
    double normalDeviationP90Degrees = std::numeric_limits<double>::quiet_NaN();
    double newSurfaceFraction = 0;   ///< result faces far from every input surface
    int normalDeviationFaces = 0;    ///< faces behind the percentile
    double voxelSize = 0;
    double seconds = 0;
};

struct QualityInputs {
    TriangleMesh base;                         ///< deformed base (closed, outward)
    std::vector<int> baseFaceSegments;         ///< per base face
    std::vector<VdrLabel> baseFaceLabels;      ///< per base face, as the merge used them
    std::vector<int> removedBaseSegments;      ///< segments the merge removed
    std::vector<TriangleMesh> animals;         ///< deformed full-resolution animals
    std::vector<std::vector<std::uint8_t>> animalSalient;  ///< per animal, per face (or empty)
    UpAxis up;                                 ///< the base's up axis
    double voxelSize = 0;                      ///< the merge's voxel size h (> 0)
};

/// Shape::faceSalient for every face (1 = salient), for QualityInputs::animalSalient.
std::vector<std::uint8_t> faceSalience(const Shape& animal);

/// The inputs from what the merge was given and what it reported.
QualityInputs qualityInputs(const MergeInputs& merged, const MergeStats& stats,
                            std::vector<std::vector<std::uint8_t>> animalSalient, const UpAxis& up);

/// Throws UsageError for an empty result, base or animal, a non-positive voxel size, or
/// per-face lists whose sizes do not match their meshes.
DesignQuality measureDesignQuality(const TriangleMesh& result, const QualityInputs& inputs);

/// One line for logs and the studio, e.g. "animal kept 0.62, salient kept 0.80, ...".
std::string qualitySummary(const DesignQuality& q);

}  // namespace zm
