#pragma once
// What a design run leaves behind for the user controls of Section 8, beside the merged
// DesignResult: the prepared DesignProblem (it owns copies of both shapes), the cached
// correspondence search (every visited node with its per-term energies) and the
// configuration the result was merged from. Not stored in the project file: a reopened
// project has its result but no session (re-selection needs a new Run design).
//
//  * Re-selection: selectedNode(weights) picks the node new weights select from the cached
//    per-term energies, without evaluating anything (selectBestNode).
//  * "Refine from this" and "Merge this shape" are further DesignJob runs that reuse the
//    problem and the search (DesignJobRequest::session).
//  * Base-shape control: control(...) runs BaseShapeControl on the GUI thread (≈10 ms per
//    update) with an evaluator of its own, created on first use.
//
// Thread: the problem and the search are immutable and may be shared with a worker; the
// base-control state is for the GUI thread only, used while holding the plugin mutex.
// The session may die on any thread while a job holds the plugins (the user changes the
// base, undoes the result, closes the project during a run): its evaluator is then handed
// to PluginService::retire and destroyed by the job under the plugin mutex, never
// concurrently with the job's own use of the plugins.
#include "energy/Configuration.h"
#include "energy/EnergyEvaluator.h"
#include "optimize/CorrespondenceSearch.h"

#include <QString>

#include <memory>
#include <optional>
#include <vector>

namespace zm {
class BaseShapeControl;
class DesignProblem;
class PluginHost;
}  // namespace zm

namespace zm::doc {

class PluginService;

struct DesignSession {
    DesignSession();
    ~DesignSession();

    std::shared_ptr<const DesignProblem> problem;
    std::shared_ptr<const CorrespondenceSearchResult> search;
    Configuration configuration;  ///< what the result was merged from
    int startNode = -1;           ///< the search node the refinement started from
    EnergyWeights weights;        ///< the weights of the run
    std::vector<std::string> terms;  ///< the terms of the run (empty: the plugins' defaults)
    TermParameters termParameters;   ///< and their parameter values
    /// The plugins the base-control evaluator uses (set by DesignJob); null: destroyed
    /// directly (sessions made by hand in tests, without plugins).
    std::shared_ptr<PluginService> plugins;

    /// The node `weights` select from the cached energies (-1: none feasible).
    int selectedNode(const EnergyWeights& weights) const;
    /// "torso→back, leg-0→leg-1" with the shapes' segment names; a rigid placement or a
    /// root without pairs is described as such.
    QString correspondenceText(int node) const;
    /// The same for any (animal segment, base segment) pairs of `problem`.
    static QString pairsText(const DesignProblem& problem, const std::vector<std::pair<int, int>>& pairs);

    struct ControlOutcome {
        Configuration phi;
        EnergyBreakdown energy;      ///< deformation terms only
        TriangleMesh preview;        ///< deformed base proxy + deformed animal proxy, one mesh
        int iterations = 0;
        double seconds = 0;
    };
    /// Base-shape control for base weight w_df^b (gradient descent on the base scales of
    /// `configuration`, the animal following). Throws what the engine throws.
    ControlOutcome control(PluginHost& host, double baseWeight, const EnergyWeights& weights);

private:
    std::unique_ptr<EnergyEvaluator> evaluator_;
    std::unique_ptr<BaseShapeControl> control_;
};

}  // namespace zm::doc
