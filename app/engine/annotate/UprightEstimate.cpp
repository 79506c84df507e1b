// Upright suggestion: the object rests on its support (see the header for the score).
#include "annotate/UprightEstimate.h"

#include "core/Error.h"
#include "geometry/ConvexHull2d.h"
#include "graph/SurfaceMoments.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace zm {
namespace {
using P2 = Eigen::Vector2d;
}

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
        const std::vector<P2> hull = convexHull2d(contact);
        const double radius = 0.5 * box.diagonal().norm();
        const P2 cq(c[a0], c[a1]);
        cand.stability = radius > 0 ? signedDistanceInsideConvex2d(hull, cq) / radius : 0.0;
        cand.footprint = box.volume() > 0 ? polygonArea2d(hull) / box.volume() : 0.0;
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
