#include "vdr/ReplacedSegments.h"

#include "vdr/ZoneFunction.h"

#include <map>
#include <set>

namespace zm {

std::vector<int> vertexSegments(const TriangleMesh& mesh, const std::vector<int>& faceSegments) {
    std::vector<int> out(mesh.vertices.size(), -1);
    if (faceSegments.size() != mesh.faces.size()) return out;
    for (std::size_t f = 0; f < mesh.faces.size(); ++f)
        for (int v : mesh.faces[f])
            if (out[v] < 0) out[v] = faceSegments[f];
    return out;
}

std::vector<int> replacedBaseSegments(const ZoneQueryResult& animal, const std::vector<int>& animalVertexSegments,
                                      const std::vector<VdrLabel>& labels, const std::vector<int>& baseFaceSegments,
                                      const std::vector<std::pair<int, int>>& pairs, double minFraction) {
    std::vector<int> replaced;
    if (pairs.empty() || baseFaceSegments.size() != labels.size() || animalVertexSegments.size() != animal.size())
        return replaced;
    std::map<int, std::set<int>> basesOf;  // animal segment -> its base segments
    for (const auto& [a, b] : pairs) basesOf[a].insert(b);
    std::map<std::pair<int, int>, std::pair<int, int>> counts;  // (a, b) -> (along b, all of a)
    for (std::size_t v = 0; v < animal.size(); ++v) {
        const auto it = basesOf.find(animalVertexSegments[v]);
        if (it == basesOf.end()) continue;
        const int f = animal.face[v];
        for (int b : it->second) {
            auto& [along, all] = counts[{it->first, b}];
            ++all;
            if (f < 0 || baseFaceSegments[f] != b) continue;
            const VdrLabel& l = labels[f];
            if (animal.inside[v] || (l.zone == VdrLabel::Zone::Free && animal.distance[v] < l.distance)) ++along;
        }
    }
    std::set<int> out;
    for (const auto& [key, c] : counts) {
        const int b = key.second;
        bool finiteFree = false;
        for (std::size_t f = 0; f < labels.size() && !finiteFree; ++f)
            finiteFree = baseFaceSegments[f] == b && labels[f].zone == VdrLabel::Zone::Free && !labels[f].infinite();
        if (finiteFree && c.second > 0 && c.first >= minFraction * c.second) out.insert(b);
    }
    return {out.begin(), out.end()};
}

std::vector<VdrLabel> labelsWithReplacedSegments(const std::vector<VdrLabel>& labels, const std::vector<int>& faceSegments,
                                                 const std::vector<int>& replaced) {
    std::vector<VdrLabel> out = labels;
    if (replaced.empty() || faceSegments.size() != labels.size()) return out;
    const std::set<int> r(replaced.begin(), replaced.end());
    for (std::size_t f = 0; f < out.size(); ++f)
        if (out[f].zone == VdrLabel::Zone::Free && !out[f].infinite() && r.count(faceSegments[f]))
            out[f].distance = std::numeric_limits<double>::infinity();
    return out;
}

void rezone(ZoneQueryResult& result, const std::vector<VdrLabel>& labels) {
    for (std::size_t v = 0; v < result.size(); ++v) {
        const int f = result.face[v];
        if (f < 0) continue;
        const double gamma = result.inside[v] ? -result.distance[v] : result.distance[v];
        result.zone[v] = static_cast<std::int8_t>(zoneOf(gamma, labels[f]));
    }
}

}  // namespace zm
