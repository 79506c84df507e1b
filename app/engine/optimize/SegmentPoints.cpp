#include "optimize/SegmentPoints.h"

#include "core/Error.h"

#include <map>

namespace zm {

std::vector<SegmentPoints> segmentPoints(const TriangleMesh& mesh, const std::vector<int>& faceSegments,
                                         const std::string& shapeName) {
    if (static_cast<int>(faceSegments.size()) != mesh.faceCount())
        throw InputError(shapeName, "the segmentation has " + std::to_string(faceSegments.size()) + " entries for " +
                                        std::to_string(mesh.faceCount()) + " faces");
    std::map<int, SegmentPoints> byId;
    std::map<int, std::vector<char>> touched;
    for (int f = 0; f < mesh.faceCount(); ++f) {
        SegmentPoints& s = byId[faceSegments[f]];
        s.id = faceSegments[f];
        std::vector<char>& seen = touched[s.id];
        if (seen.empty()) seen.assign(mesh.vertexCount(), 0);
        const auto& face = mesh.faces[f];
        const Vec3 &a = mesh.vertices[face[0]], &b = mesh.vertices[face[1]], &c = mesh.vertices[face[2]];
        const double area = 0.5 * (b - a).cross(c - a).norm();
        s.area += area;
        s.centroid += area * (a + b + c) / 3.0;
        for (int v : face) seen[v] = 1;
    }
    std::vector<SegmentPoints> out;
    for (auto& [id, s] : byId) {
        if (s.area > 0) s.centroid /= s.area;
        const std::vector<char>& seen = touched[id];
        for (int v = 0; v < mesh.vertexCount(); ++v)
            if (seen[v]) s.vertices.push_back(v);
        if (!(s.area > 0)) s.centroid = mesh.vertices[s.vertices.front()];
        out.push_back(std::move(s));
    }
    return out;
}

std::vector<int> evenSubset(const std::vector<int>& vertices, int count) {
    const int n = static_cast<int>(vertices.size());
    if (count <= 0 || n <= count) return vertices;
    std::vector<int> out;
    out.reserve(count);
    for (int k = 0; k < count; ++k) out.push_back(vertices[static_cast<long long>(k) * n / count]);
    return out;
}

}  // namespace zm
