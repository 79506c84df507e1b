#pragma once
// Planar convex hulls for support polygons (what an object rests on): the upright
// suggestion (annotate/UprightEstimate) and the design-quality "stands" check
// (quality/DesignQuality) both project contact points onto the ground plane. One
// implementation, the SDK's (sdk/math/ConvexPolygon.h), shared with the standing term
// plugin so that the energy and the quality figure measure the same polygon.
#include <zoomorph/sdk/math/ConvexPolygon.h>

#include <Eigen/Core>

#include <vector>

namespace zm {

/// Convex hull, counter-clockwise, without collinear points or duplicates (Andrew's
/// monotone chain). Fewer than three distinct points are returned as they are (sorted).
inline std::vector<Eigen::Vector2d> convexHull2d(std::vector<Eigen::Vector2d> points) {
    return sdk::math::convexHull(std::move(points));
}

/// Area of a simple polygon (absolute value of the shoelace sum).
inline double polygonArea2d(const std::vector<Eigen::Vector2d>& polygon) { return sdk::math::polygonArea(polygon); }

/// Signed distance from p to the boundary of a convex counter-clockwise polygon:
/// > 0 inside, < 0 outside. For a degenerate hull (one point or a segment) it is minus the
/// distance to it (never inside); -infinity for an empty hull.
inline double signedDistanceInsideConvex2d(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p) {
    return sdk::math::signedDistanceInside(hull, p);
}

}  // namespace zm
