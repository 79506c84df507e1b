#include "merge/SurfaceFidelity.h"

#include "core/Error.h"
#include "vdr/MeshQuery.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace zm {
namespace {

double percentile(std::vector<double> values, double q) {
    if (values.empty()) return 0;
    const std::size_t k = std::min(values.size() - 1, static_cast<std::size_t>(q * static_cast<double>(values.size())));
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
    return values[k];
}

Vec3 unitNormal(const std::vector<Vec3>& v, const Tri& t) {
    const Vec3 n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]);
    const double len = n.norm();
    return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

}  // namespace

FidelityReport surfaceFidelity(const TriangleMesh& result, const std::vector<TriangleMesh>& inputs,
                               const FidelityOptions& options) {
    if (result.empty() || inputs.empty()) throw UsageError("", "surfaceFidelity: empty result or no inputs");
    FidelityReport r;
    r.faces = result.faceCount();
    Eigen::AlignedBox3d box;
    for (const TriangleMesh& m : inputs) box.extend(m.bounds());
    r.voxelSize = options.voxelSize > 0 ? options.voxelSize : box.diagonal().norm() / 256.0;
    std::vector<MeshQuery> queries;
    for (const TriangleMesh& m : inputs) queries.emplace_back(m);

    enum Kind : char { Measured, Seam, Cut };
    std::vector<char> kind(result.faces.size());
    std::vector<int> ownerOf(result.faces.size());
    std::vector<double> angle(result.faces.size()), distance(result.faces.size());
    const double seam = options.seamVoxels * r.voxelSize, onInput = options.onInputVoxels * r.voxelSize;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, result.faces.size(), 256), [&](const auto& range) {
        for (std::size_t f = range.begin(); f != range.end(); ++f) {
            const Tri& t = result.faces[f];
            const Vec3 c = (result.vertices[t[0]] + result.vertices[t[1]] + result.vertices[t[2]]) / 3.0;
            ClosestPoint owner;
            int ownerIndex = -1;
            double other = INFINITY;
            for (std::size_t k = 0; k < queries.size(); ++k) {
                const ClosestPoint cp = queries[k].closestPoint(c);
                if (cp.distanceSquared < owner.distanceSquared) {
                    if (ownerIndex >= 0) other = std::min(other, owner.distance());
                    owner = cp, ownerIndex = static_cast<int>(k);
                } else {
                    other = std::min(other, cp.distance());
                }
            }
            distance[f] = owner.distance();
            ownerOf[f] = ownerIndex;
            if (other <= seam) kind[f] = Seam;
            else if (owner.distance() > onInput) kind[f] = Cut;
            else kind[f] = Measured;
            const Vec3 n = unitNormal(result.vertices, t);
            const Vec3 m = unitNormal(queries[ownerIndex].vertices(), queries[ownerIndex].faces()[owner.face]);
            angle[f] = std::acos(std::clamp(n.dot(m), -1.0, 1.0)) * 180.0 / M_PI;
        }
    });
    std::vector<double> angles, distances;
    std::vector<std::vector<double>> byInput(inputs.size());
    for (std::size_t f = 0; f < kind.size(); ++f) {
        if (kind[f] == Seam) ++r.seam;
        if (kind[f] == Cut) ++r.cut;
        if (kind[f] != Measured) continue;
        angles.push_back(angle[f]);
        distances.push_back(distance[f]);
        byInput[ownerOf[f]].push_back(angle[f]);
    }
    for (const auto& a : byInput) {
        r.measuredByInput.push_back(static_cast<int>(a.size()));
        r.angleP90ByInput.push_back(percentile(a, 0.9));
    }
    r.measured = static_cast<int>(angles.size());
    r.angleP50 = percentile(angles, 0.5);
    r.angleP90 = percentile(angles, 0.9);
    r.angleP99 = percentile(angles, 0.99);
    r.angleMax = angles.empty() ? 0 : *std::max_element(angles.begin(), angles.end());
    r.distanceP90 = percentile(distances, 0.9);
    r.distanceMax = distances.empty() ? 0 : *std::max_element(distances.begin(), distances.end());
    return r;
}

}  // namespace zm
