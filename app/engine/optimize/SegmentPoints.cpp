#include "optimize/SegmentPoints.h"

#include "core/Error.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <unordered_map>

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
    // Junctions: every edge whose two faces lie in different segments counts for both.
    std::unordered_map<std::uint64_t, int> firstFace;
    firstFace.reserve(static_cast<std::size_t>(mesh.faceCount()) * 2);
    std::map<int, std::pair<Vec3, double>> junctionSums;  // segment → (Σ length · midpoint, Σ length)
    for (int f = 0; f < mesh.faceCount(); ++f)
        for (int k = 0; k < 3; ++k) {
            const int a = mesh.faces[f][k], b = mesh.faces[f][(k + 1) % 3];
            const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint32_t>(std::max(a, b));
            const auto [it, inserted] = firstFace.try_emplace(key, f);
            if (inserted || faceSegments[it->second] == faceSegments[f]) continue;
            const double length = (mesh.vertices[a] - mesh.vertices[b]).norm();
            const Vec3 mid = 0.5 * (mesh.vertices[a] + mesh.vertices[b]);
            for (int s : {faceSegments[it->second], faceSegments[f]}) {
                auto& [sum, total] = junctionSums.try_emplace(s, Vec3::Zero(), 0.0).first->second;
                sum += length * mid;
                total += length;
            }
        }
    std::vector<SegmentPoints> out;
    for (auto& [id, s] : byId) {
        if (s.area > 0) s.centroid /= s.area;
        const std::vector<char>& seen = touched[id];
        for (int v = 0; v < mesh.vertexCount(); ++v)
            if (seen[v]) s.vertices.push_back(v);
        if (!(s.area > 0)) s.centroid = mesh.vertices[s.vertices.front()];
        s.junction = s.centroid;
        if (auto j = junctionSums.find(id); j != junctionSums.end() && j->second.second > 0) {
            s.junction = j->second.first / j->second.second;
            s.hasJunction = true;
        }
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
