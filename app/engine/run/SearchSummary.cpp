#include "run/SearchSummary.h"

#include "shape/SegmentName.h"

#include <algorithm>
#include <numeric>

namespace zm {

namespace {
SymmetryReport symmetryReport(const BilateralSymmetry& s, const Shape& shape) {
    SymmetryReport o{s.symmetric(), s.normalAxis, s.coverage, {}};
    if (s.symmetric())
        for (const auto& [a, m] : s.mirror)
            if (a < m) o.mirrors.emplace_back(segmentName(shape, a), segmentName(shape, m));
    return o;
}

SearchNodeReport nodeReport(const CorrespondenceSearchResult& r, int index, const DesignProblem& problem,
                            const EnergyWeights& weights) {
    const CorrespondenceNode& n = r.nodes[index];
    SearchNodeReport o;
    o.node = index;
    o.kind = n.placement ? "placement" : (n.pairs.empty() ? "root" : "correspondence");
    o.turn = n.turn;
    o.depth = n.depth;
    o.parent = n.parent;
    o.animalScale = n.phi.animalScale;
    o.fitResidual = n.fitResidual;
    o.total = n.total(weights);
    for (const TermValue& t : n.terms) o.terms.emplace_back(t.id, t.value);
    o.correspondence = namedPairs(problem, n.pairs);
    return o;
}
}  // namespace

std::vector<SegmentPair> namedPairs(const DesignProblem& problem, const std::vector<std::pair<int, int>>& pairs) {
    std::vector<SegmentPair> out;
    for (const auto& [a, b] : pairs) out.push_back({a, b, segmentName(problem.animal(), a), segmentName(problem.base(), b)});
    return out;
}

SearchReport summariseSearch(const CorrespondenceSearchResult& r, const DesignProblem& problem, const EnergyWeights& weights,
                             int top) {
    SearchReport s;
    s.method = "correspondence tree search (Section 7.1) with rigid placements as extra roots";
    s.nodes = r.nodes.size();
    s.expanded = r.expanded;
    s.pruned = r.pruned;
    s.budgetExhausted = r.budgetExhausted;
    s.budget = r.budget;
    s.seconds = r.seconds;
    s.deformationNormalizer = r.deformationNormalizer;
    s.deformationNormalizerSample = static_cast<int>(r.normalizerSample.size());
    s.turns = r.turns;
    s.limbsAligned = r.limbsAligned;
    s.reused = r.reused;
    s.animalSymmetry = symmetryReport(r.animalSymmetry, problem.animal());
    s.baseSymmetry = symmetryReport(r.baseSymmetry, problem.base());
    std::vector<int> order(r.nodes.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return r.nodes[a].total(weights) < r.nodes[b].total(weights); });
    for (int k = 0; k < std::min<int>(top, static_cast<int>(order.size())); ++k)
        s.best.push_back(nodeReport(r, order[k], problem, weights));
    return s;
}

}  // namespace zm
