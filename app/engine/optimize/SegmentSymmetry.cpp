#include "optimize/SegmentSymmetry.h"

#include <cmath>
#include <limits>

namespace zm {

int BilateralSymmetry::mirrorOf(int segment) const {
    auto it = mirror.find(segment);
    return it == mirror.end() ? -1 : it->second;
}

int BilateralSymmetry::side(const Vec3& p, double band) const {
    if (!symmetric()) return 0;
    const double d = p[normalAxis] - planeOffset;
    return std::abs(d) <= band ? 0 : (d > 0 ? 1 : -1);
}

namespace {

/// planeAt: the plane's offset, or NaN for the area-weighted centroid. preferPartner: a
/// segment takes its nearest distinct partner within the tolerance before itself.
BilateralSymmetry tryAxis(const std::vector<SegmentPoints>& segments, int axis, double tolerance,
                          double planeAt = std::numeric_limits<double>::quiet_NaN(), bool preferPartner = false) {
    BilateralSymmetry sym;
    sym.normalAxis = axis;
    double total = 0, weighted = 0;
    for (const SegmentPoints& s : segments) {
        total += s.area;
        weighted += s.area * s.centroid[axis];
    }
    if (!(total > 0)) return sym;
    sym.planeOffset = std::isnan(planeAt) ? weighted / total : planeAt;
    auto reflect = [&](Vec3 p) {
        p[axis] = 2 * sym.planeOffset - p[axis];
        return p;
    };
    // Nearest acceptable partner of every segment.
    const int n = static_cast<int>(segments.size());
    std::vector<int> nearest(n, -1);
    for (int i = 0; i < n; ++i) {
        const Vec3 r = reflect(segments[i].centroid);
        double best = tolerance, bestOther = tolerance;
        int other = -1;
        for (int j = 0; j < n; ++j) {
            const double ratio = segments[i].area / std::max(segments[j].area, 1e-300);
            if (ratio > 1.6 || ratio < 1 / 1.6) continue;
            const double d = (r - segments[j].centroid).norm();
            if (d < best) best = d, nearest[i] = j;
            if (j != i && d < bestOther) bestOther = d, other = j;
        }
        if (preferPartner && other >= 0) nearest[i] = other;
    }
    double covered = 0;
    for (int i = 0; i < n; ++i)
        if (nearest[i] >= 0 && nearest[nearest[i]] == i) {
            sym.mirror[segments[i].id] = segments[nearest[i]].id;
            covered += segments[i].area;
        }
    sym.coverage = covered / total;
    return sym;
}

int distinctPairs(const BilateralSymmetry& b) {
    int k = 0;
    for (const auto& [a, m] : b.mirror) k += a != m;
    return k;
}

/// Fraction of the area in segments mirrored to another segment.
double pairedArea(const BilateralSymmetry& b, const std::vector<SegmentPoints>& segments) {
    double total = 0, paired = 0;
    for (const SegmentPoints& s : segments) {
        total += s.area;
        if (b.mirrorOf(s.id) >= 0 && b.mirrorOf(s.id) != s.id) paired += s.area;
    }
    return total > 0 ? paired / total : 0;
}

}  // namespace

BilateralSymmetry detectBilateralSymmetry(const std::vector<SegmentPoints>& segments, int upAxis, double diagonal,
                                          double tolerance, double minCoverage) {
    BilateralSymmetry best;
    best.normalAxis = -1;
    for (int axis = 0; axis < 3; ++axis) {
        if (axis == upAxis) continue;
        BilateralSymmetry s = tryAxis(segments, axis, tolerance * diagonal);
        // Prefer the axis that pairs distinct segments when coverage ties (a shape whose
        // segments all sit on both candidate planes is symmetric about either).
        if (s.coverage > best.coverage + 1e-9 ||
            (std::abs(s.coverage - best.coverage) <= 1e-9 && distinctPairs(s) > distinctPairs(best)))
            best = std::move(s);
    }
    if (best.coverage < minCoverage) {
        BilateralSymmetry none;
        none.coverage = best.coverage;
        return none;
    }
    return best;
}

}  // namespace zm

namespace zm {

BilateralSymmetry detectBilateralSymmetryOfPose(const TriangleMesh& mesh, const std::vector<SegmentPoints>& segments,
                                                int upAxis, double diagonal) {
    BilateralSymmetry strict = detectBilateralSymmetry(segments, upAxis, diagonal);
    if (strict.symmetric() || segments.empty()) return strict;
    constexpr double kTolerance = 0.15, kMinCoverage = 0.75, kElongated = 1.5;
    const SegmentPoints* trunk = &segments[0];
    for (const SegmentPoints& s : segments)
        if (s.area > trunk->area) trunk = &s;
    // The trunk's spread (standard deviation of its vertices) along the horizontal axes.
    Vec3 mean = Vec3::Zero(), spread = Vec3::Zero();
    for (int v : trunk->vertices) mean += mesh.vertices[v];
    mean /= std::max<std::size_t>(trunk->vertices.size(), 1);
    for (int v : trunk->vertices) spread += (mesh.vertices[v] - mean).cwiseAbs2();
    spread = (spread / std::max<std::size_t>(trunk->vertices.size(), 1)).cwiseSqrt();
    int onlyAxis = -1;
    {
        const int a = upAxis == 0 ? 1 : 0, b = upAxis == 2 ? 1 : 2;  // the two horizontal axes
        if (spread[a] > kElongated * spread[b]) onlyAxis = b;
        else if (spread[b] > kElongated * spread[a]) onlyAxis = a;
    }
    BilateralSymmetry best;
    double bestPaired = 0;
    for (int axis = 0; axis < 3; ++axis) {
        if (axis == upAxis || (onlyAxis >= 0 && axis != onlyAxis)) continue;
        BilateralSymmetry s = tryAxis(segments, axis, kTolerance * diagonal, trunk->centroid[axis], /*preferPartner=*/true);
        const double paired = pairedArea(s, segments);
        if (s.coverage < kMinCoverage || paired <= 0) continue;
        if (paired > bestPaired + 1e-9 || (std::abs(paired - bestPaired) <= 1e-9 && s.coverage > best.coverage)) {
            best = std::move(s);
            bestPaired = paired;
        }
    }
    if (!best.symmetric() || bestPaired <= 0) return strict;
    best.poseTolerant = true;
    return best;
}

}  // namespace zm
