#pragma once
// The refinement of Section 7.2 from a given configuration, without a search: evaluate the
// start, refine it, evaluate the result. `zoomorph refine`, `zoomorph design --start` and
// the studio's "Refine from this" (all through run/DesignRun.h or directly) run it here.
#include "optimize/DesignOptimizer.h"

#include <atomic>
#include <functional>
#include <string>

namespace zm {

/// Fills searched (= start), refined, both energies under `weights`, generations,
/// evaluations, history and refineSeconds of the result. With `startName` given, a start of
/// infinite energy is refused (InputError naming it) instead of refined.
OptimizerResult refineFrom(DesignOptimizer& optimizer, const Configuration& start, const EnergyWeights& weights,
                           const std::function<void(const OptimizerProgress&)>& progress, const std::atomic<bool>* cancel,
                           const std::string& startName = {});

}  // namespace zm
