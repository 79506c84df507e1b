#pragma once
// Search and refinement of the configuration (Sections 7.1–7.2):
//
//  * Correspondence search (CorrespondenceSearch.h): the tree search over symmetric
//    segment correspondences. Rigid placements of the animal on the base (turns about the
//    up axis by multiples of 90°, standing on the base's floor at a few heights, or
//    centred at a few scales and lifts) are scored alongside as extra roots, so a pair
//    whose segments correspond poorly still gets a sensible start. The lowest-energy node
//    is φ̂; D_m (Eq. 3) is set by the search.
//  * Refinement (Section 7.2): CMA-ES over all non-pinned handle offsets and the log
//    base scales, candidates of a generation evaluated in parallel, stopping when the
//    best energy has not decreased by more than `stallFraction` (10%) over the last
//    `stallWindow` (25) generations, or after `maxGenerations`. Deterministic per seed;
//    never returns a configuration worse than its start.
#include "optimize/CorrespondenceSearch.h"
#include "optimize/ParallelEvaluation.h"

#include <atomic>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace zm {

struct OptimizerOptions {
    std::uint64_t seed = 1;
    int threads = 2;
    int maxGenerations = 150;
    int stallWindow = 25;
    double stallFraction = 0.10;
    /// When a CMA-ES run stalls in its very first window (not 10 % better after stallWindow
    /// generations), its steps were too large for this start (a search node at a tiny D_m,
    /// where every handle move costs more deformation than it gains elsewhere): CMA-ES starts
    /// again from the best point so far with its step times restartStepFactor, at most
    /// refineRestarts times, within maxGenerations in all. A run that made progress and then
    /// stalled has converged, and ends the refinement. Measured in session 14: 20 of the
    /// suite's 70 refinements stopped after their first window, 8 of them at 0.0 %.
    int refineRestarts = 2;
    double restartStepFactor = 0.25;
    double initialStep = 0.005;  ///< CMA-ES step of a handle offset, as a fraction of the base diagonal
    /// A skeleton handle's step is at most this fraction of its shortest bone in the start
    /// pose: with one step for all handles, an octopus's short tentacle bones (2–5 % of the
    /// diagonal) broke C(φ_a)'s stretch limit in most candidates and the refinement never
    /// moved (issue 14, session 8). 0 disables the bound.
    double stepPerBoneLength = 0.05;
    double baseScaleStep = 0.05;   ///< CMA-ES step of a log base scale (5 %)
    double animalScaleStep = 0.03; ///< CMA-ES step of the log animal scale (3 %)
    /// The refinement keeps σ within this factor of the searched σ (and within the range below).
    double refineScaleBand = 1.25;
    EnergyWeights weights;
    /// The energy terms of the design (plugin ids); empty: the loaded plugins' default
    /// terms (PluginHost::defaultEnergyTermIds). A third-party term such as the example
    /// "stability" takes part when listed here (CLI --terms +stability, the studio's list).
    std::vector<std::string> terms;
    /// Values of the terms' declared parameters (CLI --param TERM.NAME=VALUE); the others
    /// take their defaults.
    TermParameters termParameters;
    int searchNodeBudget = 240;
    double searchSeconds = 60;
    int searchMaxDepth = 4;
    int searchBranching = 8;  ///< CorrespondenceSearchOptions::branching (0: every group)
    int searchDescents = 0;  ///< CorrespondenceSearchOptions::deformationSampleDescents (0: D_m over the visited nodes)
    /// AlignmentOptions::rotateLimbs of the search's local transforms (SegmentAlignment.h):
    /// limbs laid along long free parts and wrapped round stout ones (LimbWrap.h). The
    /// rotation makes some designs (an octopus stool on its tentacles, a dolphin mug whose tail
    /// is the handle) and loses others (a cow wrapped round a mug); on the design-quality suite
    /// the energy told them apart (docs/results.md, session 17), so by default the search runs
    /// both ways and keeps the φ̂ of lower total, each under its own D_m.
    enum class LimbAlignment { Off, On, Best };
    LimbAlignment limbAlignment = LimbAlignment::Best;
    bool placementRoots = true;  ///< score the rigid placements alongside the tree
    /// CorrespondenceSearchOptions::placementsCompete: by default the placements are only
    /// the fallback when no correspondence is feasible.
    bool placementsCompete = false;
    /// Range of the animal's scale σ (relative to its placement: the animal's diagonal
    /// equal to the base's, AnimalPlacement.h). The search takes σ from the correspondence
    /// within it; the refinement stays within refineScaleBand of that. Measured on the
    /// default pairs (docs/results.md): with [0.3, 3] or [0.5, 2] the energy prefers an
    /// animal shrunk onto one part of the base (no gash, full registration), which is no
    /// zoomorphic design, so the range stays narrow until the energy rewards coincidence
    /// strongly enough.
    double minAnimalScale = 0.8, maxAnimalScale = 1.25;
    /// Several animals (Fig. 19a): the second and later animals keep the base as the
    /// first one left it (no base scales in their refinement) and are not paired with
    /// base segments an earlier animal already took.
    bool freezeBaseScales = false;
    /// Pose constraints: handles held at these positions in the search and the refinement.
    std::map<int, Vec3> pinnedHandles;
    std::vector<int> excludedBaseSegments;
    /// Correspondences the designer asks the search to evaluate (CorrespondenceSearchOptions).
    std::vector<std::vector<std::pair<int, int>>> seedCorrespondences;
};

struct OptimizerProgress {
    std::string stage;
    int step = 0, steps = 0;
    double bestEnergy = 0;
};

struct OptimizerResult {
    CorrespondenceSearchResult search;
    Configuration searched;  ///< φ̂ after the correspondence search
    Configuration refined;   ///< after CMA-ES
    EnergyBreakdown searchedEnergy, refinedEnergy;
    int placementsTried = 0, generations = 0, evaluations = 0;
    int infeasibleEvaluations = 0;  ///< refinement candidates with C(φ_a) = ∞ (Eq. 3)
    int restarts = 0;               ///< refinement restarts at a smaller step (refineRestarts)
    double searchSeconds = 0, refineSeconds = 0;
    std::vector<double> history;  ///< best energy per generation
};

class DesignOptimizer {
public:
    DesignOptimizer(const DesignProblem& problem, PluginHost& host, const OptimizerOptions& options);
    /// Throws Error("cancelled") when *cancel becomes true.
    OptimizerResult run(const std::function<void(const OptimizerProgress&)>& progress = {},
                        const std::atomic<bool>* cancel = nullptr);
    /// The rigid placements scored as extra roots of the search (see above).
    std::vector<Configuration> placementCandidates();
    /// Section 7.1; sets the pool's D_m.
    CorrespondenceSearchResult searchCorrespondence(const std::function<void(const OptimizerProgress&)>& progress,
                                                    const std::atomic<bool>* cancel);
    /// Per-handle CMA-ES step: handleStep, bounded by stepPerBoneLength × the shortest
    /// bone at the handle (LBS rigs; an FFD lattice has no bones and keeps handleStep).
    std::vector<double> handleSteps(const Configuration& start, double handleStep) const;
    Configuration refine(const Configuration& start, OptimizerResult& result,
                         const std::function<void(const OptimizerProgress&)>& progress, const std::atomic<bool>* cancel);
    EvaluatorPool& pool() { return pool_; }

private:
    const DesignProblem& problem_;
    OptimizerOptions options_;
    EvaluatorPool pool_;
};

}  // namespace zm
