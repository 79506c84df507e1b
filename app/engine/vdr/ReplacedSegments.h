#pragma once
// The VDR of a base whose paired parts the animal replaces (issue 14).
//
// A Finite Free label (Section 6.1: a chair's legs) keeps *added* geometry close to the
// part — "we still want the leg to be roughly cylindrical; we do not want animal geometry
// that juts far out from the leg". When the animal segment paired with that part in the
// correspondence really lies along it (most of its vertices inside the base or within the
// part's free shell), it replaces the part (Section 7.3, removal condition 2: a horse's
// leg replacing a chair's leg): the part's look is the animal's, and its finite shell has
// nothing left to protect — it would cut the very leg that replaces it and the body above
// it (measured on chair + horse with legs → legs: three quarters of the gash length came
// from the chair legs' 5 cm shells). Such a part is treated as Infinite Free. A pair that
// is claimed but not realised (the segment stands beside the part) relaxes nothing.
// Restricted labels (a seat's sitting space, a wheel's clearance, a container's inside)
// are functional and never relaxed.
//
// The energy (EnergyEvaluator) and the merge's animal removals and quality figures
// (VolumetricMerge::effectiveBaseLabels) use the same rule, so what the energy scores is
// what is merged.
#include "vdr/ZoneField.h"

#include <utility>
#include <vector>

namespace zm {

/// The segment of every vertex (that of the first face using it; -1 for none).
std::vector<int> vertexSegments(std::size_t vertexCount, const std::vector<Tri>& faces, const std::vector<int>& faceSegments);

/// The two shapes as the rule reads them: positions and per-vertex segments, and the zone
/// query of the animal's vertices against the base's labels.
struct ReplacementInputs {
    const std::vector<Vec3>& animalVertices;
    const std::vector<int>& animalVertexSegments;
    const ZoneQueryResult& animalZones;
    const std::vector<Vec3>& baseVertices;
    const std::vector<Tri>& baseFaces;
    const std::vector<int>& baseFaceSegments;
    const std::vector<VdrLabel>& labels;
};

/// The Finite Free base segments of `pairs` (animal id, base id) that the animal replaces:
/// (a) at least `minFraction` of the paired animal segment's vertices have their closest
/// base face in that segment and lie inside the base or within its free distance β, and
/// (b) the animal segment covers the part: at least `minFraction` of the part's faces have
/// their centroid within β of one of its vertices — a horse's leg along a chair leg replaces it, a
/// teddy's ear at the top of a table leg does not (measured: without (b) the suite's real
/// tables paired an ear or a snout with one leg, freeing the whole leg's shell).
std::vector<int> replacedBaseSegments(const ReplacementInputs& in, const std::vector<std::pair<int, int>>& pairs,
                                      double minFraction = 0.5);

/// `labels` with every Finite Free face of the `replaced` segments made Infinite Free.
std::vector<VdrLabel> labelsWithReplacedSegments(const std::vector<VdrLabel>& labels, const std::vector<int>& faceSegments,
                                                 const std::vector<int>& replaced);

/// zone[] of a query result recomputed for other labels of the same faces (Eq. 1; the
/// distances, inside flags and closest faces do not depend on the labels).
void rezone(ZoneQueryResult& result, const std::vector<VdrLabel>& labels);

}  // namespace zm
