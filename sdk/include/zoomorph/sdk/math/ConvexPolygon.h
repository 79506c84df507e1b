#pragma once
// Planar convex polygons for support polygons (what an object rests on): the standing term
// (plugins/energy-standing), the design-quality "stands" check and the upright suggestion
// of the engine all project contact points onto the ground plane and ask how far inside
// their convex hull the projected centre of mass lies.
//
//   convexHull(points)            counter-clockwise hull, no collinear points or duplicates
//                                 (Andrew's monotone chain); fewer than three distinct
//                                 points come back as they are (sorted)
//   polygonArea(polygon)          |shoelace sum| / 2
//   signedDistanceInside(hull, p) > 0 inside (distance to the nearest edge), < 0 outside
//                                 (minus the distance to the nearest edge segment: the
//                                 smallest edge-line distance would underestimate it near a
//                                 corner); a degenerate hull (a point or a segment) is never
//                                 inside: minus the distance to it; -infinity when empty.
//
// Header-only (std + Eigen), like the rest of the SDK.
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace zm::sdk::math {

namespace detail {
inline double cross2(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

inline double distanceToSegment2(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
    const Eigen::Vector2d ab = b - a;
    const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
}
}  // namespace detail

inline std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> pts) {
    std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
        return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y();
    });
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    if (pts.size() < 3) return pts;
    std::vector<Eigen::Vector2d> h(2 * pts.size());
    std::size_t k = 0;
    for (const Eigen::Vector2d& p : pts) {  // lower chain
        while (k >= 2 && detail::cross2(h[k - 2], h[k - 1], p) <= 0) --k;
        h[k++] = p;
    }
    for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {  // upper chain
        while (k >= t && detail::cross2(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
        h[k++] = pts[i];
    }
    h.resize(k - 1);  // the last point repeats the first
    return h;
}

inline double polygonArea(const std::vector<Eigen::Vector2d>& h) {
    double a = 0;
    for (std::size_t i = 0; i < h.size(); ++i) a += detail::cross2(Eigen::Vector2d::Zero(), h[i], h[(i + 1) % h.size()]);
    return 0.5 * std::abs(a);
}

inline double signedDistanceInside(const std::vector<Eigen::Vector2d>& h, const Eigen::Vector2d& p) {
    if (h.empty()) return -std::numeric_limits<double>::infinity();
    if (h.size() < 3) return -detail::distanceToSegment2(h.front(), h.back(), p);
    double inside = std::numeric_limits<double>::infinity();
    double outsideDistance = std::numeric_limits<double>::infinity();
    bool outside = false;
    for (std::size_t i = 0; i < h.size(); ++i) {
        const Eigen::Vector2d a = h[i], b = h[(i + 1) % h.size()];
        const double len = (b - a).norm();
        if (len == 0) continue;
        const double d = detail::cross2(a, b, p) / len;  // left of a counter-clockwise edge = inside
        inside = std::min(inside, d);
        if (d < 0) outside = true;
        outsideDistance = std::min(outsideDistance, detail::distanceToSegment2(a, b, p));
    }
    return outside ? -outsideDistance : inside;
}

}  // namespace zm::sdk::math
