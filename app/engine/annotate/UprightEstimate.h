#pragma once
// A suggested upright orientation for an imported mesh (the paper assumes upright input,
// Section 4), from several cues, with a confidence. Not a learned classifier over a large
// training set (Fu et al. 2008, "Upright orientation of man-made objects"), but the same
// idea on a handful of physical and geometric cues with weights fitted on the benchmark:
//
// Candidates: the six signed coordinate axes (meshes are nearly always modelled along an
// axis; a tilted mesh keeps the nearest axis — annotations store an axis, UpAxis).
// For a candidate up u, with heights h = p·u, h0 = min h and H = max h − h0:
//   stability    support plane and static stability: the contact vertices are those with
//                h < h0 + b H; stability = signed distance from the projected area
//                centroid to the boundary of their 2D convex hull (> 0 inside), divided
//                by the footprint radius (half the diagonal of the projected bounding
//                box). Computed for a thin band b = 2 % (a flat foot, a rim) and a rocking
//                band b = 8 % (a rounded seat or a row of feet at slightly different
//                heights: a seated teddy, a standing animal) — what the object would rest
//                on after settling a few degrees.
//   flatSupport  fraction of the surface area facing down (n·u < −cos 15°) in the 2 % band
//   centroidHeight  (c·u − h0) / H: objects and animals stand on thin supports under their
//                mass (a table on its legs, not on its top)
//   footprint    2 % support hull area / projected bounding-box area
//   mirrorNormal how strongly u is the normal of the best mirror plane
//                (ReflectiveSymmetry.h): up lies *in* the symmetry plane of bilaterally
//                symmetric objects, so a lying horse, fish or teddy resting on its flank is
//                penalised. 1 when axis(u)'s plane is much more symmetric than the other two,
//                0 when not the most symmetric (see UprightEstimate.cpp).
//   thinness     1 − extent(u) / largest extent: an airplane, a flying bird or a fish is
//                thinnest along its up once the mirror normal is excluded
//   legs         (optional, animals) fraction of the curve skeleton's end points (feet,
//                head, tail: annotate/SkeletonFromCurve.h) in the lowest 15 % of the
//                height, when at least two are there and their hull holds the centroid —
//                an animal stands on its legs.
// Score = Σ wᵢ featureᵢ + kAxisPrior for +y and +z (the usual modelling conventions); the
// highest score wins. The weights (UprightWeights) were fitted by a coordinate search on
// the 72 benchmark models whose up is known plus 22 whose up was read by eye
// (tests/data/upright-by-eye.csv); the accuracy in-sample and leave-one-category-out is in
// docs/library-and-kernel.md.
// Confidence: a logistic function of the score margin over the runner-up; below 0.6 the
// suggestion is reported as uncertain.
// Input: a mesh with at least one face of positive area. Output: the suggestion with every
// candidate's features (for reports and the GUI).
#include "geometry/TriangleMesh.h"
#include "shape/Annotations.h"

#include <array>
#include <string>
#include <vector>

namespace zm {

struct UprightCandidate {
    UpAxis up;
    double stability = 0;        ///< 2 % band
    double rockStability = 0;    ///< 8 % band
    double flatSupport = 0;
    double centroidHeight = 0;
    double footprint = 0;
    double mirrorNormal = 0;
    double thinness = 0;
    double legs = 0;
    double score = 0;
};

struct UprightWeights {
    // Fitted (see the header comment); the earlier single-cue score was flatSupport +
    // footprint + centroidHeight + 0.3 prior among the stable candidates only.
    double stable = 0.3;        ///< × (stability > 0)
    double rockStable = 0.1;    ///< × (rockStability > 0)
    double flatSupport = 1.0;
    double centroidHeight = 1.0;
    double footprint = 0.3;
    double mirrorNormal = 1.0;  ///< subtracted
    double thinness = 0.5;
    double legs = 1.0;
    double axisPrior = 1.0;     ///< +y and +z
};

struct UprightHints {
    /// End points of the curve skeleton (animals), for the legs cue; empty: not used.
    std::vector<Vec3> skeletonEnds;
};

struct UprightEstimate {
    UpAxis up;                                   ///< the suggestion
    std::array<UprightCandidate, 6> candidates;  ///< +x −x +y −y +z −z
    std::array<double, 3> asymmetry{};           ///< mirror asymmetry per axis plane
    double margin = 0;      ///< score of the winner − the runner-up (small = uncertain)
    double confidence = 0;  ///< 0.5..1, logistic in the margin
    bool uncertain() const { return confidence < 0.6; }
};

/// Throws InputError when the mesh has no area.
UprightEstimate estimateUpright(const TriangleMesh& mesh, const UprightHints& hints = {},
                                const UprightWeights& weights = {});

/// Scores the candidates of `est` with `weights` (features already filled) and sets up,
/// margin and confidence. Used by estimateUpright and to fit the weights.
void scoreUpright(UprightEstimate& est, const UprightWeights& weights);

}  // namespace zm
