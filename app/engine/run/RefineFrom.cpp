#include "run/RefineFrom.h"

#include "core/Error.h"

#include <chrono>

namespace zm {

OptimizerResult refineFrom(DesignOptimizer& optimizer, const Configuration& start, const EnergyWeights& weights,
                           const std::function<void(const OptimizerProgress&)>& progress, const std::atomic<bool>* cancel,
                           const std::string& startName) {
    OptimizerResult r;
    r.searched = start;
    r.searchedEnergy = optimizer.pool()[0].evaluate(start, weights);
    if (!startName.empty() && !r.searchedEnergy.valid())
        throw InputError(startName, "the starting configuration has infinite energy (an invalid animal deformation)");
    const auto t0 = std::chrono::steady_clock::now();
    r.refined = optimizer.refine(start, r, progress, cancel);
    r.refineSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.refinedEnergy = optimizer.pool()[0].evaluate(r.refined, weights);
    return r;
}

}  // namespace zm
