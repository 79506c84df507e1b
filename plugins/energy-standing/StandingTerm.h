#pragma once
// E_st, standing (an extension of the paper, which lists instability as a limitation in
// Section 11.1): the merged object must stand on its own, with some margin, the way the
// design-quality report's "stands" figure (app/engine/quality/DesignQuality.h) measures it.
//
//   centre of mass c   the deformed base proxy and the deformed animal proxy, each a solid
//                      of uniform density: the volume-weighted mean of their solid centroids
//                      (signed tetrahedra over the triangles). The overlap of the two solids
//                      counts twice and animal geometry the merge will carve away is kept;
//                      both are small next to the whole. When either shape encloses no
//                      volume (open, flat) both are weighted by their area instead.
//   ground, contacts   along the base's up direction u (EvaluationContext::up): the lowest
//                      vertex of either shape is the ground g; every vertex within
//                      `contact-band` × the scene's height of g touches it. The band (0.5 %)
//                      is half the quality check's (1 %): with the same band the refinement
//                      settled designs whose feet lay just inside it, and the merge, which
//                      rounds a thin foot off by up to a voxel (~0.4 % of a chair's height),
//                      left them tipping (chair + horse: E_st 0 while the result's margin
//                      was −0.19; with 0.5 % E_st is 5.9 for that configuration). Animal vertices
//                      in restricted zones (r = −1 of Eq. 1) are neither ground nor contact:
//                      the merge carves them away, so they hold nothing up.
//   support polygon S  the convex hull of the contacts projected onto the ground plane.
//   margin m           the signed distance of c's projection to S's boundary (> 0 inside)
//                      over the footprint diagonal (the diagonal of both shapes' bounding
//                      rectangle on the ground): the quality report's standMarginRelative.
//
//   E_st = max(0, m0 − m) / m0,   m0 = `margin`
//
// 0 once the centre of mass is m0 inside the support polygon; 1 with it on the boundary
// (about to tip); growing linearly beyond, so that an animal hanging off a chair's back
// (m ≈ −0.05) costs 2 and a dolphin cantilevered from a tricycle's seat (m ≈ −0.4) 9.
// m0 = 0.05 is five times the quality check's threshold (0.01): a design refined to sit
// exactly on the threshold would tip with any change of its merge.
#include <zoomorph/sdk/EnergyTerm.h>

#include <Eigen/Core>

#include <vector>

namespace zm::plugins {

struct StandingAnalysis {
    Eigen::Vector3d centreOfMass = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector2d> supportPolygon;  ///< ground-plane coordinates, counter-clockwise
    Eigen::Vector2d projectedCentre = Eigen::Vector2d::Zero();
    double footprintDiagonal = 0;
    double marginRelative = 0;  ///< m: > 0 inside the support polygon
    bool valid = false;         ///< false: no vertices, or non-finite geometry
};

/// The quantities of E_st for the context's current configuration; contactBand is a
/// fraction of the scene's height along the up direction.
StandingAnalysis analyseStanding(sdk::EvaluationContext& context, double contactBand);

class StandingTerm final : public sdk::EnergyTerm {
public:
    std::string id() const override { return "standing"; }
    std::string label() const override { return "Standing (E_st)"; }
    sdk::ParameterSchema parameters() const override;
    double evaluate(sdk::EvaluationContext& context, const sdk::ParameterValues& params) override;
};

}  // namespace zm::plugins
