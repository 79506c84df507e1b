#pragma once
// What `zoomorph design`, `search` and `refine` share: the common options, loading the
// pair into a DesignProblem, and the JSON pieces of their reports (docs/cli.md).
#include "ArgParser.h"

#include "energy/DesignProblem.h"
#include "optimize/DesignOptimizer.h"
#include "pluginhost/PluginHost.h"
#include "quality/DesignQuality.h"
#include "shape/ShapeIO.h"

#include <nlohmann/json.hpp>

#include <atomic>
#include <memory>
#include <string>

namespace zm::cli {

/// Declares --base --animal --weights --seed --threads --generations --proxy-faces
/// --plugin-path --base-seg --animal-seg --refine-step --search-nodes --search-seconds
/// --search-depth --pose --terms on p.
void declareDesignOptions(ArgParser& p);
OptimizerOptions optimizerOptionsFrom(const ArgParser& p);

struct DesignSetup {
    LoadedShape base, animal;
    std::vector<LoadedShape> moreAnimals;  ///< the second and later --animal (design only)
    ProblemOptions problemOptions;
    std::unique_ptr<PluginHost> host;
    std::unique_ptr<DesignProblem> problem;
};
/// Loads both shapes and the plugins and prepares the problem; throws with the file named.
/// Several --animal values are accepted only with allowSeveralAnimals.
DesignSetup prepareDesign(const ArgParser& p, bool allowSeveralAnimals = false);

/// Set by Ctrl-C after installInterruptHandler(); long work polls it. A step that does not
/// poll is ended one second after Ctrl-C (exit 130, "zoomorph COMMAND: cancelled; ...").
extern std::atomic<bool> gInterrupted;
void installInterruptHandler(const char* command);
/// Call before writing the first output: throws CancelledError when Ctrl-C came already;
/// afterwards an interrupted command says that it stopped while writing.
void markWritingOutputs();

/// Prints search and refinement progress on stderr.
void printOptimizerProgress(const OptimizerProgress& progress);

nlohmann::ordered_json energyJson(const EnergyBreakdown& e);
/// The correspondence with segment names, e.g. [{"animal": 4, "animalName": "leg-front-left", ...}].
nlohmann::ordered_json correspondenceJson(const std::vector<std::pair<int, int>>& pairs, const DesignProblem& problem);
/// Summary of the search: nodes, pruned, D_m, symmetry, timings, the `top` best nodes.
nlohmann::ordered_json searchJson(const CorrespondenceSearchResult& r, const DesignProblem& problem,
                                  const EnergyWeights& weights, int top);
/// The report's "quality" section (NaN figures, e.g. salientKept without salient faces, as null).
nlohmann::ordered_json qualityJson(const DesignQuality& q);
void writeJsonFile(const std::string& path, const nlohmann::ordered_json& j);
/// The designer's controls of the search: --correspondence "ANIMAL=BASE,..." (segment
/// names; a correspondence the search evaluates under every turn and expands) and
/// --pose PHI.json (the handles PHI pins, "pinnedHandles", at PHI's positions). Throws
/// UsageError for an unknown segment name or when PHI pins none.
void applyPose(const ArgParser& p, const DesignProblem& problem, OptimizerOptions& options);
/// Reads a configuration and checks it fits the problem (handle and scale counts).
Configuration readConfigurationFor(const std::string& path, const DesignProblem& problem);

}  // namespace zm::cli
