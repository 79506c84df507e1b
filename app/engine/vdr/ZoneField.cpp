#include "vdr/ZoneField.h"

#include "core/Error.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>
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
    : field_(base, options), labels_(checked(std::move(faceLabels), base.faces.size())) {
    const std::size_t n = base.vertices.size();
    vertexFaceStart_.assign(n + 1, 0);
    for (const Tri& t : base.faces)
        for (int v : t) ++vertexFaceStart_[static_cast<std::size_t>(v) + 1];
    for (std::size_t v = 0; v < n; ++v) vertexFaceStart_[v + 1] += vertexFaceStart_[v];
    vertexFaces_.resize(vertexFaceStart_[n]);
    std::vector<int> fill(vertexFaceStart_.begin(), vertexFaceStart_.end() - 1);
    for (int f = 0; f < static_cast<int>(base.faces.size()); ++f)
        for (int v : base.faces[f]) vertexFaces_[fill[v]++] = f;
    labelBorderVertex_.assign(n, 0);
    for (std::size_t v = 0; v < n; ++v)
        for (int k = vertexFaceStart_[v] + 1; k < vertexFaceStart_[v + 1]; ++k)
            if (!(labels_[vertexFaces_[k]] == labels_[vertexFaces_[vertexFaceStart_[v]]])) labelBorderVertex_[v] = 1;
}

int ZoneField::labelledFace(const DistanceSample& d) const {
    if (d.feature == TriangleFeature::Interior || d.inside || d.onSurface) return d.face;
    const std::vector<Tri>& faces = field_.query().faces();
    const std::vector<Vec3>& vertices = field_.query().vertices();
    const Tri& t = faces[static_cast<std::size_t>(d.face)];
    const int k = featureIndex(d.feature);
    const int a = t[k], b = isEdgeFeature(d.feature) ? t[(k + 1) % 3] : -1;
    if (!labelBorderVertex_[a] && (b < 0 || !labelBorderVertex_[b])) return d.face;
    // The faces sharing the closest feature: around vertex a, or those with both a and b.
    int best = d.face;
    double bestFront = -std::numeric_limits<double>::infinity();
    for (int i = vertexFaceStart_[a]; i < vertexFaceStart_[a + 1]; ++i) {
        const int f = vertexFaces_[i];
        const Tri& u = faces[static_cast<std::size_t>(f)];
        if (b >= 0 && u[0] != b && u[1] != b && u[2] != b) continue;
        const Vec3 n = (vertices[u[1]] - vertices[u[0]]).cross(vertices[u[2]] - vertices[u[0]]);
        const double length = n.norm();
        if (!(length > 0)) continue;
        const double front = n.dot(d.gradient) / length;
        if (front > bestFront + 1e-12 || (front > bestFront - 1e-12 && f < best)) {
            bestFront = front;
            best = f;
        }
    }
    return best;
}

ZoneField::ZoneField(const Shape& base, const SignedDistanceOptions& options)
    : ZoneField(base.mesh, faceLabels(base), options) {}

void ZoneField::updateVertices(const std::vector<Vec3>& vertices) { field_.updateVertices(vertices); }

ZoneSample ZoneField::query(const Vec3& p, int hintFace) const {
    ZoneSample z;
    z.distance = field_.sample(p, hintFace);
    // Eq. (1); distance.face stays the closest face the search found (its barycentrics refer to it).
    z.zone = zoneOf(z.distance.signedDistance(), labels_[static_cast<std::size_t>(labelledFace(z.distance))]);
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
