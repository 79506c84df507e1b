// Upright suggestion: the object rests on its support (see the header for the score).
#include "annotate/UprightEstimate.h"

#include "core/Error.h"
#include "graph/SurfaceMoments.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace zm {
namespace {

using P2 = Eigen::Vector2d;

double cross(const P2& o, const P2& a, const P2& b) { return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x(); }

/// Convex hull, counter-clockwise, without collinear points (Andrew's monotone chain).
std::vector<P2> convexHull(std::vector<P2> pts) {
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

double polygonArea(const std::vector<P2>& h) {
    double a = 0;
    for (std::size_t i = 0; i < h.size(); ++i) a += cross(P2::Zero(), h[i], h[(i + 1) % h.size()]);
    return 0.5 * std::abs(a);
}

/// Signed distance from p to the boundary of a convex CCW polygon: > 0 inside.
double insideDistance(const std::vector<P2>& h, const P2& p) {
    if (h.size() < 3) {
        // Degenerate support (a point or a segment): minus the distance to it.
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < h.size(); ++i) {
            const P2 a = h[i], b = h[(i + 1) % h.size()];
            const P2 ab = b - a;
            const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
            best = std::min(best, (a + t * ab - p).norm());
        }
        return h.empty() ? -std::numeric_limits<double>::infinity() : -best;
    }
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < h.size(); ++i) {
        const P2 a = h[i], b = h[(i + 1) % h.size()];
        const P2 e = b - a;
        const double len = e.norm();
        if (len == 0) continue;
        d = std::min(d, cross(a, b, p) / len);  // left of a CCW edge = inside
    }
    return d;
}

}  // namespace

UprightEstimate estimateUpright(const TriangleMesh& mesh) {
    MomentAccumulator m;
    for (const Tri& t : mesh.faces) m.addTriangle(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
    if (!(m.area() > 0)) throw InputError("", "upright estimate: the mesh has no area");
    const Vec3 c = m.centroid();
    const double cosFlat = std::cos(15.0 * M_PI / 180.0);

    UprightEstimate est;
    for (int k = 0; k < 6; ++k) {
        UprightCandidate& cand = est.candidates[k];
        cand.up = UpAxis{k / 2, k % 2 == 0 ? 1 : -1};
        const Vec3 u = cand.up.vector();
        const int a0 = (cand.up.axis + 1) % 3, a1 = (cand.up.axis + 2) % 3;
        double h0 = std::numeric_limits<double>::infinity(), h1 = -h0;
        for (const Vec3& p : mesh.vertices) h0 = std::min(h0, p.dot(u)), h1 = std::max(h1, p.dot(u));
        const double H = h1 - h0;
        const double band = h0 + 0.02 * H;
        std::vector<P2> contact;
        Eigen::AlignedBox2d box;
        for (const Vec3& p : mesh.vertices) {
            const P2 q(p[a0], p[a1]);
            box.extend(q);
            if (p.dot(u) <= band) contact.push_back(q);
        }
        const std::vector<P2> hull = convexHull(contact);
        const double radius = 0.5 * box.diagonal().norm();
        const P2 cq(c[a0], c[a1]);
        cand.stability = radius > 0 ? insideDistance(hull, cq) / radius : 0.0;
        cand.footprint = box.volume() > 0 ? polygonArea(hull) / box.volume() : 0.0;
        cand.centroidHeight = H > 0 ? (c.dot(u) - h0) / H : 0.0;
        double flat = 0;
        for (int f = 0; f < mesh.faceCount(); ++f) {
            const Tri& t = mesh.faces[f];
            if (mesh.vertices[t[0]].dot(u) > band || mesh.vertices[t[1]].dot(u) > band || mesh.vertices[t[2]].dot(u) > band)
                continue;
            const Vec3 n = mesh.faceNormalScaled(f);
            const double len = n.norm();
            if (len > 0 && n.dot(u) < -cosFlat * len) flat += 0.5 * len;
        }
        cand.flatSupport = flat / m.area();
        const bool conventional = cand.up.sign > 0 && (cand.up.axis == 1 || cand.up.axis == 2);
        cand.score = cand.flatSupport + cand.footprint + cand.centroidHeight + (conventional ? kAxisPrior : 0.0);
    }
    const bool anyStable = std::any_of(est.candidates.begin(), est.candidates.end(),
                                       [](const UprightCandidate& x) { return x.stability > 0; });
    auto key = [&](const UprightCandidate& x) {
        return (anyStable && x.stability <= 0) ? x.score - 1e6 : x.score;
    };
    int best = 0, second = -1;
    for (int k = 1; k < 6; ++k)
        if (key(est.candidates[k]) > key(est.candidates[best])) best = k;
    for (int k = 0; k < 6; ++k)
        if (k != best && (second < 0 || key(est.candidates[k]) > key(est.candidates[second]))) second = k;
    est.up = est.candidates[best].up;
    // The margin counts an unstable runner-up (when a stable candidate exists) as 1 lower
    // rather than 1e6, so that it stays a readable number (scores are about 0..3.3).
    const auto marginKey = [&](const UprightCandidate& x) { return (anyStable && x.stability <= 0) ? x.score - 1.0 : x.score; };
    est.margin = std::max(0.0, marginKey(est.candidates[best]) - marginKey(est.candidates[second]));
    return est;
}

}  // namespace zm
