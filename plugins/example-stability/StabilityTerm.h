#pragma once
// E_st, a stability term (Duncan et al. 2015, Section 11.1, names the lack of it as a
// limitation): the merged object must stand. Its centre of mass, projected along the up
// axis onto the ground plane, has to lie inside the support polygon — the convex hull of
// the points where the object touches the ground.
//
//   centre of mass  c: the merged shape is approximated by the deformed base proxy plus the
//                   deformed animal proxy, each a solid of uniform density, so c is the
//                   volume-weighted mean of their solid centroids (signed-tetrahedron sums
//                   over the triangles). The overlap of the two solids is counted twice and
//                   the animal geometry the merge removes is kept: both are small next to
//                   the whole. Open or degenerate proxies fall back to area weighting, and
//                   meshes without faces to the mean of their vertices.
//   ground, contacts: the lowest vertex of either proxy along the up axis gives the ground
//                   height g; every vertex with height <= g + tol is a contact point, with
//                   tol = contact-tolerance x the scene diagonal.
//   support polygon S: the convex hull of the contact points projected onto the ground
//                   plane (a segment or a point when the contacts are collinear or one).
//
//   E_st = dist(proj(c), S) / L
//
// with L the scene diagonal: 0 while the projected centre of mass is inside S (or on its
// boundary), growing linearly with its distance outside S, in units of the scene size so
// that the weight does not depend on the model's scale. Invalid (non-finite) geometry
// gives +infinity.
#include <zoomorph/sdk/EnergyTerm.h>

#include <Eigen/Core>

#include <vector>

namespace zm::example {

struct StabilityAnalysis {
    Eigen::Vector3d centreOfMass = Eigen::Vector3d::Zero();
    double groundHeight = 0;
    std::vector<Eigen::Vector2d> supportPolygon;  ///< convex hull, counter-clockwise
    Eigen::Vector2d projectedCentre = Eigen::Vector2d::Zero();
    double distanceOutside = 0;  ///< 0 inside the support polygon
    bool valid = false;          ///< false: no vertices, or non-finite geometry
};

/// The quantities of E_st for the context's current configuration. upAxis: 0, 1 or 2
/// (x, y, z; the host's shapes are upright along +y); tolerance in model units.
StabilityAnalysis analyseStability(sdk::EvaluationContext& context, int upAxis, double tolerance);

/// Convex hull (Andrew's monotone chain), counter-clockwise, without collinear points.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points);

/// Distance from q to the convex polygon (0 inside or on it; also for 1 or 2 vertices).
double distanceToConvexPolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& q);

class StabilityTerm final : public sdk::EnergyTerm {
public:
    std::string id() const override { return "stability"; }
    std::string label() const override { return "Stability (E_st)"; }
    sdk::ParameterSchema parameters() const override;
    double evaluate(sdk::EvaluationContext& context, const sdk::ParameterValues& params) override;
};

}  // namespace zm::example
