#include "optimize/SearchNormalizer.h"

#include <algorithm>
#include <cmath>

namespace zm {

double rawDeformation(const CorrespondenceNode& node, double normalizer) {
    for (const TermValue& t : node.terms)
        if (t.normalisedBySearchDm && !t.disabled && std::isfinite(t.value) && t.value > 0) return t.value * normalizer;
    return -1.0;
}

double upperMedian(std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

std::vector<double> rawSearchDeformations(const CorrespondenceSearchResult& result) {
    std::vector<double> raw;
    auto add = [&](const CorrespondenceNode& n) {
        if (const double d = rawDeformation(n, result.deformationNormalizer); d > 0) raw.push_back(d);
    };
    if (!result.normalizerSample.empty()) {
        for (int i : result.normalizerSample)
            if (i >= 0 && i < static_cast<int>(result.nodes.size())) add(result.nodes[i]);
        return raw;
    }
    for (const CorrespondenceNode& n : result.nodes)
        if (!n.placement && n.depth > 0) add(n);
    return raw;
}

double jointDeformationNormalizer(const std::vector<const CorrespondenceSearchResult*>& runs) {
    std::vector<double> raw;
    for (const CorrespondenceSearchResult* r : runs) {
        const std::vector<double> own = rawSearchDeformations(*r);
        raw.insert(raw.end(), own.begin(), own.end());
    }
    return raw.empty() ? 0 : upperMedian(std::move(raw));
}

void renormalizeSearch(CorrespondenceSearchResult& result, double normalizer, const EnergyWeights& weights) {
    if (!(normalizer > 0) || !(result.deformationNormalizer > 0)) return;
    const double factor = result.deformationNormalizer / normalizer;
    for (CorrespondenceNode& n : result.nodes) {
        for (TermValue& t : n.terms)
            if (t.normalisedBySearchDm) t.value *= factor;
        n.phi.deformationNormalizer = normalizer;
    }
    result.deformationNormalizer = normalizer;
    result.best = selectBestNode(result, weights);
}

}  // namespace zm
