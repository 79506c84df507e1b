#include "optimize/SegmentSymmetry.h"

#include <algorithm>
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

BilateralSymmetry tryAxis(const std::vector<SegmentPoints>& segments, int axis, double tolerance) {
    BilateralSymmetry sym;
    sym.normalAxis = axis;
    double total = 0, weighted = 0;
    for (const SegmentPoints& s : segments) {
        total += s.area;
        weighted += s.area * s.centroid[axis];
    }
    if (!(total > 0)) return sym;
    sym.planeOffset = weighted / total;
    auto reflect = [&](Vec3 p) {
        p[axis] = 2 * sym.planeOffset - p[axis];
        return p;
    };
    // Nearest acceptable partner of every segment, by junction. Two segments that meet only
    // each other (a vase's body and its inside, along the rim) have the same junction: such
    // ties (within 1 % of the tolerance) go to the nearer reflected centroid.
    const int n = static_cast<int>(segments.size());
    std::vector<int> nearest(n, -1);
    const double tie = 0.01 * tolerance;
    for (int i = 0; i < n; ++i) {
        const Vec3 r = reflect(segments[i].junction), rc = reflect(segments[i].centroid);
        double best = tolerance, bestCentroid = std::numeric_limits<double>::infinity();
        for (int j = 0; j < n; ++j) {
            const double ratio = segments[i].area / std::max(segments[j].area, 1e-300);
            if (ratio > 1.6 || ratio < 1 / 1.6) continue;
            const double d = (r - segments[j].junction).norm(), dc = (rc - segments[j].centroid).norm();
            const bool tied = nearest[i] >= 0 && std::abs(d - best) <= tie;
            if (tied ? dc < bestCentroid : d < best) best = std::min(best, d), bestCentroid = dc, nearest[i] = j;
        }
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

}  // namespace

int sideOfMirrorPair(const BilateralSymmetry& symmetry, const std::vector<SegmentPoints>& segments, const SegmentPoints& segment) {
    const int m = symmetry.mirrorOf(segment.id);
    if (m < 0 || m == segment.id || !symmetry.symmetric()) return 0;
    const auto partner = std::find_if(segments.begin(), segments.end(), [&](const SegmentPoints& t) { return t.id == m; });
    const int axis = symmetry.normalAxis;
    auto sign = [](double d) { return d > 0 ? 1 : (d < 0 ? -1 : 0); };
    if (partner != segments.end()) {
        if (segment.hasJunction && partner->hasJunction)
            if (const int s = sign(segment.junction[axis] - partner->junction[axis]); s != 0) return s;
        if (const int s = sign(segment.centroid[axis] - partner->centroid[axis]); s != 0) return s;
        // Coincident in both (degenerate): the lower id takes the negative side.
        return segment.id < m ? -1 : 1;
    }
    return segment.centroid[axis] > symmetry.planeOffset ? 1 : -1;
}

BilateralSymmetry detectBilateralSymmetry(const std::vector<SegmentPoints>& segments, int upAxis, double diagonal,
                                          double tolerance, double minCoverage) {
    // Area of the segments mirrored onto a segment other than themselves.
    auto pairedArea = [&](const BilateralSymmetry& b) {
        double area = 0;
        for (const SegmentPoints& s : segments)
            if (int m = b.mirrorOf(s.id); m >= 0 && m != s.id) area += s.area;
        return area;
    };
    BilateralSymmetry best;
    best.normalAxis = -1;
    double bestPaired = 0;
    for (int axis = 0; axis < 3; ++axis) {
        if (axis == upAxis) continue;
        BilateralSymmetry s = tryAxis(segments, axis, tolerance * diagonal);
        const double paired = pairedArea(s);
        const bool qualifies = s.coverage >= minCoverage, bestQualifies = best.coverage >= minCoverage;
        bool better;
        if (qualifies != bestQualifies) better = qualifies;
        else if (qualifies && std::abs(paired - bestPaired) > 1e-9 * (paired + bestPaired)) better = paired > bestPaired;
        else better = s.coverage > best.coverage + 1e-9;
        if (better) best = std::move(s), bestPaired = paired;
    }
    if (best.coverage < minCoverage) {
        BilateralSymmetry none;
        none.coverage = best.coverage;
        return none;
    }
    return best;
}

}  // namespace zm
