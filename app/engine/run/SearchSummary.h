#pragma once
// The search's summary for reports: counts, D_m, symmetry, timings and the `top` lowest-
// energy nodes under the weights, with segment names.
#include "run/DesignReport.h"

#include "energy/DesignProblem.h"
#include "optimize/CorrespondenceSearch.h"

namespace zm {

SearchReport summariseSearch(const CorrespondenceSearchResult& r, const DesignProblem& problem, const EnergyWeights& weights,
                             int top);
/// (animal, base) segment pairs with the names the problem's shapes give them.
std::vector<SegmentPair> namedPairs(const DesignProblem& problem, const std::vector<std::pair<int, int>>& pairs);

}  // namespace zm
