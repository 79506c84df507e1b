#pragma once
// One design, end to end — the main use case, in one place for `zoomorph design` and the
// studio's Run design (docs/architecture.md, "the design use case"):
//
//   prepare the problem → correspondence search → CMA-ES refinement (Sections 7.1–7.2)
//   → full-resolution deformation → further animals, each against the base the earlier
//   ones left (base scales frozen, base segments already paired excluded; Fig. 19a)
//   → removals and volumetric merge (Section 7.3) → loose-fragment removal → optional Loop
//   smoothing → printability → design quality → DesignReport.
//
// The first animal may instead start from a given configuration (DesignStart::Refine,
// Merge) and reuse an earlier run's prepared problem and search. Pins hold for the animal
// they belong to only.
//
// Progress: `progress` is called at every safe point (stage starts, search batches,
// generations, merge steps), on the running thread; after each call the run passes
// control.checkpoint(), where it waits while paused and stops (CancelledError) once
// cancelled. Engine calls also poll control.flag() between their own steps.
#include "run/DesignReport.h"
#include "run/DesignRequest.h"
#include "run/RunControl.h"

#include "energy/DesignProblem.h"

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace zm {

class PluginHost;

struct DesignProgress {
    enum class Stage {
        Prepare,     ///< preparing the first animal's problem
        Search,      ///< correspondence search: step/steps nodes (steps 0: starting)
        Refine,      ///< refinement: step/steps generations (steps 0: starting from a given start)
        Evaluate,    ///< DesignStart::Merge: evaluating the given configuration
        Designed,    ///< an animal's configuration is final: `designed` says what it is
        Deform,      ///< full-resolution deformation
        NextAnimal,  ///< preparing a further animal
        Merge,       ///< volumetric merge: `fraction` of it, `what` the step
        Smooth,      ///< Loop subdivision of the result
        Measure,     ///< printability and design quality
    };
    Stage stage = Stage::Prepare;
    int animal = 0, animals = 1;     ///< which animal (0-based) of how many
    std::string animalName;
    int step = 0, steps = 0;
    double bestEnergy = 0;
    double fraction = 0;
    std::string what;
    const AnimalDesignReport* designed = nullptr;
};
using DesignProgressFn = std::function<void(const DesignProgress&)>;

struct DesignOutcome {
    TriangleMesh mesh;  ///< the merged result, closed and outward
    DesignReport report;
    /// The first animal's problem and search (the search is null without one) and its
    /// merged configuration: what "Refine from this" and base-shape control continue from.
    std::shared_ptr<const DesignProblem> problem;
    std::shared_ptr<const CorrespondenceSearchResult> search;
    Configuration configuration;
    Shape deformedBase;                        ///< full resolution, as merged
    std::vector<TriangleMesh> deformedAnimals; ///< full resolution, in design order
    /// How to draw the first animal's handles: pairs of handle indices the deformer joins
    /// (SDK 1.3 handleEdges(): LBS bones, FFD lattice lines; empty for older plugins).
    std::vector<std::array<int, 2>> handleEdges;
};

/// The ProblemOptions of a design request (proxy faces, reproducible deformer evaluations).
ProblemOptions designProblemOptions(const DesignRequest& request);
/// The first animal's problem as runDesign prepares it (for a caller that checks inputs,
/// such as a configuration file, against it first and hands it over in request.problem).
std::shared_ptr<const DesignProblem> prepareDesignProblem(const DesignRequest& request);

/// Runs `request` with the plugins of `host`. Throws CancelledError when cancelled,
/// UsageError for an invalid request (no animal, unknown removal, a pin beyond the
/// animal's handles), and what the engine throws (InputError for an infeasible pair).
DesignOutcome runDesign(const DesignRequest& request, PluginHost& host, RunControl& control,
                        const DesignProgressFn& progress = {});

}  // namespace zm
