#include "geometry/ConvexHull2d.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace zm {
namespace {
using P2 = Eigen::Vector2d;
double cross(const P2& o, const P2& a, const P2& b) { return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x(); }

double distanceToSegment(const P2& a, const P2& b, const P2& p) {
    const P2 ab = b - a;
    const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
}
}  // namespace

std::vector<P2> convexHull2d(std::vector<P2> pts) {
    std::sort(pts.begin(), pts.end(), [](const P2& a, const P2& b) { return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y(); });
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    if (pts.size() < 3) return pts;
    std::vector<P2> h(2 * pts.size());
    std::size_t k = 0;
    for (const P2& p : pts) {
        while (k >= 2 && cross(h[k - 2], h[k - 1], p) <= 0) --k;
        h[k++] = p;
    }
    for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
        while (k >= t && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
        h[k++] = pts[i];
    }
    h.resize(k - 1);
    return h;
}

double polygonArea2d(const std::vector<P2>& h) {
    double a = 0;
    for (std::size_t i = 0; i < h.size(); ++i) a += cross(P2::Zero(), h[i], h[(i + 1) % h.size()]);
    return 0.5 * std::abs(a);
}

double signedDistanceInsideConvex2d(const std::vector<P2>& h, const P2& p) {
    if (h.empty()) return -std::numeric_limits<double>::infinity();
    if (h.size() < 3) return -distanceToSegment(h.front(), h.back(), p);
    double inside = std::numeric_limits<double>::infinity();
    bool outside = false;
    double outsideDistance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < h.size(); ++i) {
        const P2 a = h[i], b = h[(i + 1) % h.size()];
        const double len = (b - a).norm();
        if (len == 0) continue;
        const double d = cross(a, b, p) / len;  // left of a CCW edge = inside
        inside = std::min(inside, d);
        if (d < 0) outside = true;
        outsideDistance = std::min(outsideDistance, distanceToSegment(a, b, p));
    }
    // Outside, the distance to the boundary is the distance to the nearest edge segment
    // (the smallest edge-line distance would underestimate it near a corner).
    return outside ? -outsideDistance : inside;
}

}  // namespace zm
