#include "optimize/AlignmentClearance.h"

#include <algorithm>

namespace zm {
namespace {

double restrictedFraction(const std::vector<Vec3>& points, const Vec3& shift, const ZoneField& zones) {
    std::vector<Vec3> moved(points.size());
    for (std::size_t k = 0; k < points.size(); ++k) moved[k] = points[k] + shift;
    ZoneQueryResult r;
    zones.evaluate(moved, r);
    const auto restricted = std::count_if(r.zone.begin(), r.zone.end(), [](std::int8_t z) { return z < 0; });
    return points.empty() ? 0.0 : static_cast<double>(restricted) / static_cast<double>(points.size());
}

}  // namespace

Vec3 clearanceShift(const std::vector<Vec3>& aligned, const ZoneField& restZones, const ClearanceOptions& options) {
    if (aligned.empty()) return Vec3::Zero();
    const double atRest = restrictedFraction(aligned, Vec3::Zero(), restZones);
    if (atRest <= options.tolerated) return Vec3::Zero();
    Vec3 lo = aligned.front(), hi = aligned.front();
    for (const Vec3& p : aligned) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const Vec3 size = hi - lo;
    const double scale = std::max(size.norm(), 1e-12);
    Vec3 best = Vec3::Zero();
    double bestScore = atRest;
    for (int axis = 0; axis < 3; ++axis)
        for (int sign : {-1, 1})
            for (int k = 1; k <= options.steps; ++k) {
                Vec3 shift = Vec3::Zero();
                shift[axis] = sign * size[axis] * k / options.steps;
                const double score = restrictedFraction(aligned, shift, restZones) + options.moveCost * shift.norm() / scale;
                if (score < bestScore - 1e-12) bestScore = score, best = shift;
            }
    return best;
}

}  // namespace zm
