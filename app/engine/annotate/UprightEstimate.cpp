// Upright suggestion from support, stability, symmetry, shape and skeleton cues (see the header).
#include "annotate/UprightEstimate.h"

#include "annotate/ReflectiveSymmetry.h"
#include "core/Error.h"
#include "geometry/ConvexHull2d.h"
#include "graph/SurfaceMoments.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace zm {
namespace {
using P2 = Eigen::Vector2d;

constexpr double kThinBand = 0.02, kRockBand = 0.08, kLegBand = 0.15;
/// Margin that gives confidence 0.73 (logistic scale).
constexpr double kConfidenceScale = 0.15;

double stabilityInBand(const TriangleMesh& mesh, const Vec3& u, int a0, int a1, double h0, double H, const P2& cq,
                       double radius, double band, double* footprint, const Eigen::AlignedBox2d& box) {
    std::vector<P2> contact;
    for (const Vec3& p : mesh.vertices)
        if (p.dot(u) <= h0 + band * H) contact.emplace_back(p[a0], p[a1]);
    const std::vector<P2> hull = convexHull2d(contact);
    if (footprint) *footprint = box.volume() > 0 ? polygonArea2d(hull) / box.volume() : 0.0;
    return radius > 0 ? signedDistanceInsideConvex2d(hull, cq) / radius : 0.0;
}

}  // namespace

void scoreUpright(UprightEstimate& est, const UprightWeights& w) {
    for (UprightCandidate& c : est.candidates) {
        const bool conventional = c.up.sign > 0 && (c.up.axis == 1 || c.up.axis == 2);
        c.score = w.stable * (c.stability > 0 ? 1.0 : 0.0) + w.rockStable * (c.rockStability > 0 ? 1.0 : 0.0) +
                  w.flatSupport * c.flatSupport + w.centroidHeight * c.centroidHeight + w.footprint * c.footprint -
                  w.mirrorNormal * c.mirrorNormal + w.thinness * c.thinness + w.legs * c.legs +
                  (conventional ? w.axisPrior : 0.0);
    }
    int best = 0, second = -1;
    for (int k = 1; k < 6; ++k)
        if (est.candidates[k].score > est.candidates[best].score) best = k;
    for (int k = 0; k < 6; ++k)
        if (k != best && (second < 0 || est.candidates[k].score > est.candidates[second].score)) second = k;
    est.up = est.candidates[best].up;
    est.margin = est.candidates[best].score - est.candidates[second].score;
    est.confidence = 1.0 / (1.0 + std::exp(-est.margin / kConfidenceScale));
}

UprightEstimate estimateUpright(const TriangleMesh& mesh, const UprightHints& hints, const UprightWeights& weights) {
    MomentAccumulator m;
    for (const Tri& t : mesh.faces) m.addTriangle(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
    if (!(m.area() > 0)) throw InputError("", "upright estimate: the mesh has no area");
    const Vec3 c = m.centroid();
    const double cosFlat = std::cos(15.0 * M_PI / 180.0);

    UprightEstimate est;
    est.asymmetry = axisPlaneAsymmetry(mesh);
    const double maxAsym = *std::max_element(est.asymmetry.begin(), est.asymmetry.end());
    const Vec3 extent = mesh.bounds().sizes();
    const double maxExtent = extent.maxCoeff();

    for (int k = 0; k < 6; ++k) {
        UprightCandidate& cand = est.candidates[k];
        cand.up = UpAxis{k / 2, k % 2 == 0 ? 1 : -1};
        const Vec3 u = cand.up.vector();
        const int a0 = (cand.up.axis + 1) % 3, a1 = (cand.up.axis + 2) % 3;
        double h0 = std::numeric_limits<double>::infinity(), h1 = -h0;
        for (const Vec3& p : mesh.vertices) h0 = std::min(h0, p.dot(u)), h1 = std::max(h1, p.dot(u));
        const double H = h1 - h0;
        Eigen::AlignedBox2d box;
        for (const Vec3& p : mesh.vertices) box.extend(P2(p[a0], p[a1]));
        const double radius = 0.5 * box.diagonal().norm();
        const P2 cq(c[a0], c[a1]);
        cand.stability = stabilityInBand(mesh, u, a0, a1, h0, H, cq, radius, kThinBand, &cand.footprint, box);
        cand.rockStability = stabilityInBand(mesh, u, a0, a1, h0, H, cq, radius, kRockBand, nullptr, box);
        cand.centroidHeight = H > 0 ? (c.dot(u) - h0) / H : 0.0;
        double flat = 0;
        const double band = h0 + kThinBand * H;
        for (int f = 0; f < mesh.faceCount(); ++f) {
            const Tri& t = mesh.faces[f];
            if (mesh.vertices[t[0]].dot(u) > band || mesh.vertices[t[1]].dot(u) > band || mesh.vertices[t[2]].dot(u) > band)
                continue;
            const Vec3 n = mesh.faceNormalScaled(f);
            const double len = n.norm();
            if (len > 0 && n.dot(u) < -cosFlat * len) flat += 0.5 * len;
        }
        cand.flatSupport = flat / m.area();
        cand.mirrorNormal = maxAsym > 0 ? 1.0 - est.asymmetry[cand.up.axis] / maxAsym : 0.0;
        cand.thinness = maxExtent > 0 ? 1.0 - extent[cand.up.axis] / maxExtent : 0.0;
        // Skeleton legs: ends in the lowest band whose hull holds the centroid.
        std::vector<P2> feet;
        for (const Vec3& e : hints.skeletonEnds)
            if (e.dot(u) <= h0 + kLegBand * H) feet.emplace_back(e[a0], e[a1]);
        if (feet.size() >= 3 && signedDistanceInsideConvex2d(convexHull2d(feet), cq) > 0)
            cand.legs = static_cast<double>(feet.size()) / static_cast<double>(hints.skeletonEnds.size());
    }
    scoreUpright(est, weights);
    return est;
}

}  // namespace zm
