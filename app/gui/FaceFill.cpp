#include "gui/FaceFill.h"

#include "geometry/TriangleMesh.h"

#include <algorithm>
#include <cstdint>
#include <unordered_map>

namespace zm::gui {

QVector<int> fillRegion(const TriangleMesh& mesh, const std::vector<int>& faceSegments, int seed) {
    const int n = mesh.faceCount();
    if (seed < 0 || seed >= n) return {};
    const bool segmented = faceSegments.size() == static_cast<std::size_t>(n);
    // Faces by undirected edge (a non-manifold edge joins all its faces).
    std::unordered_multimap<std::uint64_t, int> facesOfEdge;
    facesOfEdge.reserve(static_cast<std::size_t>(3 * n));
    auto key = [](int a, int b) {
        if (a > b) std::swap(a, b);
        return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
    };
    for (int f = 0; f < n; ++f)
        for (int k = 0; k < 3; ++k) facesOfEdge.emplace(key(mesh.faces[f][k], mesh.faces[f][(k + 1) % 3]), f);
    std::vector<char> reached(static_cast<std::size_t>(n), 0);
    std::vector<int> stack{seed};
    reached[static_cast<std::size_t>(seed)] = 1;
    QVector<int> region;
    while (!stack.empty()) {
        const int f = stack.back();
        stack.pop_back();
        region.push_back(f);
        for (int k = 0; k < 3; ++k) {
            const auto [first, last] = facesOfEdge.equal_range(key(mesh.faces[f][k], mesh.faces[f][(k + 1) % 3]));
            for (auto it = first; it != last; ++it) {
                const int g = it->second;
                if (reached[static_cast<std::size_t>(g)]) continue;
                if (segmented && faceSegments[static_cast<std::size_t>(g)] != faceSegments[static_cast<std::size_t>(seed)])
                    continue;
                reached[static_cast<std::size_t>(g)] = 1;
                stack.push_back(g);
            }
        }
    }
    std::sort(region.begin(), region.end());
    return region;
}

}  // namespace zm::gui
