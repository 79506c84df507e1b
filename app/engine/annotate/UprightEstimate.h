#pragma once
// A suggested upright orientation for an imported mesh (the paper assumes upright input,
// Section 4). A heuristic, not a learned classifier (cf. Fu et al. 2008): the object
// should *rest on a support* like a real object on a table.
//
// Candidates: the six signed coordinate axes (meshes are nearly always modelled along
// an axis; a tilted mesh keeps the nearest axis — annotations store an axis, UpAxis).
// For a candidate up u, with heights h = p·u, h0 = min h and H = max h − h0:
//   contact      vertices with h < h0 + 0.02 H: what touches the ground plane
//   support      the 2D convex hull of the contact vertices, projected on the ground
//   stability    signed distance from the projected area centroid to the support's
//                boundary (> 0 inside), divided by the footprint radius (half the
//                diagonal of the projected bounding box): the object would not tip over
//   flatSupport  fraction of the surface area that faces down (n·u < −cos 15°) inside
//                the contact band: a flat base (a cup's bottom, a vase's foot)
//   centroidHeight  (c·u − h0) / H
//   footprint    support hull area / projected bounding-box area
// Score = flatSupport + footprint + centroidHeight + kAxisPrior for +y and +z (the usual
// modelling conventions); among the stable candidates (stability > 0) the highest score
// wins (all six compete when none is stable). A high centroid is preferred: man-made
// objects and animals stand on thin supports (legs, a foot, a rim) under their mass — a
// table is upright on its legs although it would be more stable on its top.
// The weights (1, 1, 1, 0.3) were chosen by a grid search on the 72 benchmark models
// whose up axis is known; the accuracy, in-sample and leave-one-category-out, is in
// docs/library-and-kernel.md.
// Input: a mesh with at least one face of positive area. Output: the suggestion with
// every candidate's features (for reports and the GUI).
#include "geometry/TriangleMesh.h"
#include "shape/Annotations.h"

#include <array>
#include <string>

namespace zm {

struct UprightCandidate {
    UpAxis up;
    double stability = 0;
    double flatSupport = 0;
    double centroidHeight = 0;
    double footprint = 0;
    double score = 0;
};

struct UprightEstimate {
    UpAxis up;                              ///< the suggestion
    std::array<UprightCandidate, 6> candidates;  ///< +x −x +y −y +z −z
    /// Score margin of the winner over the runner-up (small = uncertain).
    double margin = 0;
};

/// Score bonus of +y and +z (documented above).
inline constexpr double kAxisPrior = 0.3;

/// Throws InputError when the mesh has no area.
UprightEstimate estimateUpright(const TriangleMesh& mesh);

}  // namespace zm
