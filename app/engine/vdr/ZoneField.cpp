#include "vdr/ZoneField.h"

#include "core/Error.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <string>

namespace zm {
namespace {

std::vector<VdrLabel> checked(std::vector<VdrLabel> labels, std::size_t faceCount) {
    if (labels.size() != faceCount)
        throw UsageError("", "ZoneField: " + std::to_string(labels.size()) + " labels for " +
                                 std::to_string(faceCount) + " faces");
    for (std::size_t f = 0; f < labels.size(); ++f)
        if (std::isnan(labels[f].distance) || labels[f].distance < 0)
            throw UsageError("", "ZoneField: face " + std::to_string(f) + " has an invalid VDR distance");
    return labels;
}

}  // namespace

void ZoneQueryResult::resize(std::size_t n) {
    zone.resize(n);
    inside.resize(n);
    distance.resize(n);
    face.resize(n, -1);
    gradient.resize(n);
}

ZoneField::ZoneField(const TriangleMesh& base, std::vector<VdrLabel> faceLabels,
                     const SignedDistanceOptions& options)
    : field_(base, options), labels_(checked(std::move(faceLabels), base.faces.size())) {}

ZoneField::ZoneField(const Shape& base, const SignedDistanceOptions& options)
    : ZoneField(base.mesh, faceLabels(base), options) {}

void ZoneField::updateVertices(const std::vector<Vec3>& vertices) { field_.updateVertices(vertices); }

ZoneSample ZoneField::query(const Vec3& p, int hintFace) const {
    ZoneSample z;
    z.distance = field_.sample(p, hintFace);
    z.zone = zoneOf(z.distance.signedDistance(), labels_[static_cast<std::size_t>(z.distance.face)]);  // Eq. (1)
    return z;
}

void ZoneField::evaluate(const std::vector<Vec3>& points, ZoneQueryResult& out, bool reuseFaces) const {
    const bool hints = reuseFaces && out.face.size() == points.size();
    out.resize(points.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 64), [&](const auto& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
            const ZoneSample z = query(points[i], hints ? out.face[i] : -1);
            out.zone[i] = static_cast<std::int8_t>(z.zone);
            out.inside[i] = z.distance.inside ? 1 : 0;
            out.distance[i] = z.distance.distance;
            out.face[i] = z.distance.face;
            out.gradient[i] = z.distance.gradient;
        }
    });
}

}  // namespace zm
