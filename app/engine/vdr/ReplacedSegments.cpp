#include "vdr/ReplacedSegments.h"

#include "vdr/ZoneFunction.h"

#include <set>

namespace zm {

std::vector<int> vertexSegments(std::size_t vertexCount, const std::vector<Tri>& faces, const std::vector<int>& faceSegments) {
    std::vector<int> out(vertexCount, -1);
    if (faceSegments.size() != faces.size()) return out;
    for (std::size_t f = 0; f < faces.size(); ++f)
        for (int v : faces[f])
            if (out[v] < 0) out[v] = faceSegments[f];
    return out;
}

namespace {

/// At most `count` evenly spaced entries of `ids` (deterministic).
std::vector<int> evenly(const std::vector<int>& ids, std::size_t count) {
    if (ids.size() <= count) return ids;
    std::vector<int> out;
    for (std::size_t k = 0; k < count; ++k) out.push_back(ids[k * ids.size() / count]);
    return out;
}

/// The part's finite free distance β (the smallest over its Finite Free faces); 0 when it
/// has no Finite Free face.
double finiteFreeDistance(const ReplacementInputs& in, int b) {
    double beta = 0;
    for (std::size_t f = 0; f < in.labels.size(); ++f) {
        const VdrLabel& l = in.labels[f];
        if (in.baseFaceSegments[f] != b || l.zone != VdrLabel::Zone::Free || l.infinite()) continue;
        beta = beta == 0 ? l.distance : std::min(beta, l.distance);
    }
    return beta;
}

}  // namespace

std::vector<int> replacedBaseSegments(const ReplacementInputs& in, const std::vector<std::pair<int, int>>& pairs,
                                      double minFraction) {
    std::vector<int> replaced;
    const ZoneQueryResult& z = in.animalZones;
    if (pairs.empty() || in.baseFaceSegments.size() != in.labels.size() || in.labels.size() != in.baseFaces.size() ||
        in.animalVertexSegments.size() != z.size() || in.animalVertices.size() != z.size())
        return replaced;
    std::set<int> out;
    for (const auto& [a, b] : pairs) {
        if (out.count(b)) continue;
        const double beta = finiteFreeDistance(in, b);
        if (beta <= 0) continue;
        // (a) the animal segment lies along the part.
        std::vector<int> ofA;
        int along = 0;
        for (std::size_t v = 0; v < z.size(); ++v) {
            if (in.animalVertexSegments[v] != a) continue;
            ofA.push_back(static_cast<int>(v));
            const int f = z.face[v];
            if (f < 0 || in.baseFaceSegments[f] != b) continue;
            const VdrLabel& l = in.labels[f];
            if (z.inside[v] || (l.zone == VdrLabel::Zone::Free && z.distance[v] < l.distance)) ++along;
        }
        if (ofA.empty() || along < minFraction * static_cast<double>(ofA.size())) continue;
        // (b) it covers the part: the centroids of the part's faces (subsampled both ways, a
        // few hundred points each) within β of the animal segment.
        std::vector<int> ofB;
        for (std::size_t f = 0; f < in.baseFaces.size(); ++f)
            if (in.baseFaceSegments[f] == b) ofB.push_back(static_cast<int>(f));
        const std::vector<int> sampleA = evenly(ofA, 400), sampleB = evenly(ofB, 300);
        int covered = 0;
        for (int fb : sampleB) {
            const Tri& t = in.baseFaces[fb];
            const Vec3 p = (in.baseVertices[t[0]] + in.baseVertices[t[1]] + in.baseVertices[t[2]]) / 3.0;
            for (int va : sampleA)
                if ((in.animalVertices[va] - p).squaredNorm() < beta * beta) {
                    ++covered;
                    break;
                }
        }
        if (!sampleB.empty() && covered >= minFraction * static_cast<double>(sampleB.size())) out.insert(b);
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
