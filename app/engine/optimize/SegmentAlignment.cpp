#include "optimize/SegmentAlignment.h"

#include "core/Error.h"
#include "optimize/PrincipalAxes.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace zm {
namespace {

std::vector<Vec3> subsample(const std::vector<Vec3>& points, int count) {
    const int n = static_cast<int>(points.size());
    if (n <= count) return points;
    std::vector<Vec3> out;
    out.reserve(count);
    for (int k = 0; k < count; ++k) out.push_back(points[static_cast<long long>(k) * n / count]);
    return out;
}

int nearestIndex(const Vec3& p, const std::vector<Vec3>& cloud) {
    int best = 0;
    double bestD = std::numeric_limits<double>::infinity();
    for (int i = 0; i < static_cast<int>(cloud.size()); ++i) {
        const double d = (cloud[i] - p).squaredNorm();
        if (d < bestD) bestD = d, best = i;
    }
    return best;
}

/// Keeps every scale positive and within `limit` of their geometric mean g, and g
/// within [minScale, maxScale].
Vec3 limitScales(Vec3 s, const AlignmentOptions& o) {
    for (int k = 0; k < 3; ++k) s[k] = std::max(s[k], 1e-6);
    const double g = std::cbrt(s[0] * s[1] * s[2]);
    const double clampedG = std::clamp(g, o.minScale, o.maxScale);
    for (int k = 0; k < 3; ++k) s[k] = clampedG / g * std::clamp(s[k], g / o.maxAnisotropy, g * o.maxAnisotropy);
    return s;
}

/// The limb rotation of the header comment, or nullopt to keep the identity.
std::optional<Eigen::Matrix3d> limbRotation(const std::vector<Vec3>& source, const std::vector<Vec3>& target,
                                            const AlignmentOptions& o, const AlignmentAnchors& anchors) {
    if (!o.rotateLimbs || !anchors.source) return std::nullopt;
    const PrincipalAxes s = principalAxes(source), t = principalAxes(target);
    if (!s.elongated(o.elongation) || !t.elongated(o.elongation)) return std::nullopt;
    const double along = s.axis.dot(*anchors.source - s.centroid);
    if (std::abs(along) < o.limbOffset * s.major) return std::nullopt;  // attached at its middle: not a limb
    const Vec3 fromRoot = along > 0 ? Vec3(-s.axis) : s.axis;           // junction → free end
    Vec3 onTarget = t.axis;
    double targetAlong = anchors.target ? t.axis.dot(*anchors.target - t.centroid) : 0.0;
    if (std::abs(targetAlong) >= o.limbOffset * t.major)
        onTarget = targetAlong > 0 ? Vec3(-t.axis) : t.axis;  // away from where b attaches
    else if (onTarget.dot(fromRoot) < 0)
        onTarget = -onTarget;  // b attaches at its middle or alone: the smaller turn
    return Eigen::Quaterniond::FromTwoVectors(fromRoot, onTarget).toRotationMatrix();
}

}  // namespace

SegmentAlignment alignSegment(const std::vector<Vec3>& sourceIn, const std::vector<Vec3>& targetIn,
                              const AlignmentOptions& options, const AlignmentAnchors& anchors) {
    if (sourceIn.empty() || targetIn.empty()) throw InputError("", "cannot align an empty segment");
    const std::vector<Vec3> target = subsample(targetIn, options.maxPoints);
    std::vector<Vec3> source = subsample(sourceIn, options.maxPoints);
    AxisAffineMap map;
    if (const auto R = limbRotation(source, target, options, anchors)) {
        map.rotated = true;
        map.rotation = *R;
        map.pivot = principalAxes(source).centroid;
        for (Vec3& p : source) p = map.rotate(p);  // the ICP below fits s, t to the rotated points
    }
    Eigen::AlignedBox3d sb, tb;
    for (const Vec3& p : source) sb.extend(p);
    for (const Vec3& p : target) tb.extend(p);
    const Vec3 se = sb.sizes(), te = tb.sizes();
    // Bounding box onto bounding box; an axis of zero extent takes the mean of the others.
    Vec3 s;
    double sum = 0;
    int counted = 0;
    for (int k = 0; k < 3; ++k)
        if (se[k] > 1e-12 && te[k] > 1e-12) sum += te[k] / se[k], ++counted;
    const double fallback = counted ? sum / counted : 1.0;
    for (int k = 0; k < 3; ++k) s[k] = se[k] > 1e-12 && te[k] > 1e-12 ? te[k] / se[k] : fallback;
    map.scale = limitScales(s, options);
    map.shift = tb.center() - map.scale.cwiseProduct(sb.center());

    std::vector<Vec3> moved(source.size());
    std::vector<std::pair<Vec3, Vec3>> pairs;  // (source point, target point)
    for (int it = 0; it < options.iterations; ++it) {
        for (std::size_t i = 0; i < source.size(); ++i) moved[i] = map.scale.cwiseProduct(source[i]) + map.shift;  // source is already rotated
        pairs.clear();
        for (std::size_t i = 0; i < source.size(); ++i) pairs.emplace_back(source[i], target[nearestIndex(moved[i], target)]);
        for (const Vec3& q : target) pairs.emplace_back(source[nearestIndex(q, moved)], q);
        // Per axis: minimise Σ (s x + t − y)² (closed form).
        Vec3 scale = map.scale, shift = map.shift;
        for (int k = 0; k < 3; ++k) {
            double mx = 0, my = 0;
            for (const auto& [x, y] : pairs) mx += x[k], my += y[k];
            mx /= pairs.size(), my /= pairs.size();
            double sxx = 0, sxy = 0;
            for (const auto& [x, y] : pairs) sxx += (x[k] - mx) * (x[k] - mx), sxy += (x[k] - mx) * (y[k] - my);
            if (sxx > 1e-18) scale[k] = sxy / sxx;
        }
        scale = limitScales(scale, options);
        for (int k = 0; k < 3; ++k) {
            double mx = 0, my = 0;
            for (const auto& [x, y] : pairs) mx += x[k], my += y[k];
            shift[k] = my / pairs.size() - scale[k] * mx / pairs.size();
        }
        const bool converged = (scale - map.scale).cwiseAbs().maxCoeff() < 1e-6 && (shift - map.shift).norm() < 1e-9;
        map.scale = scale, map.shift = shift;
        if (converged) break;
    }
    SegmentAlignment out;
    out.map = map;
    double sq = 0;
    for (std::size_t i = 0; i < source.size(); ++i) moved[i] = map.scale.cwiseProduct(source[i]) + map.shift;  // source is already rotated
    for (const Vec3& m : moved) sq += (target[nearestIndex(m, target)] - m).squaredNorm();
    for (const Vec3& q : target) sq += (moved[nearestIndex(q, moved)] - q).squaredNorm();
    out.rms = std::sqrt(sq / (moved.size() + target.size()));
    return out;
}

}  // namespace zm
