#pragma once
// What `zoomorph design`, `search` and `refine` share: the common options, loading the
// pair into an engine DesignRequest (run/DesignRequest.h) and its DesignProblem, and
// writing their reports (the JSON pieces are the engine's, run/DesignReportJson.h).
#include "ArgParser.h"

#include "energy/DesignProblem.h"
#include "optimize/DesignOptimizer.h"
#include "pluginhost/PluginHost.h"
#include "run/DesignReportJson.h"
#include "run/DesignRequest.h"
#include "shape/ShapeIO.h"

#include <nlohmann/json.hpp>

#include <atomic>
#include <memory>
#include <string>

namespace zm::cli {

/// Declares --base --animal --weights --seed --threads --generations --proxy-faces
/// --plugin-path --base-seg --animal-seg --refine-step --refine-step-per-bone --search-nodes --search-seconds
/// --search-depth --pose --terms --param on p.
void declareDesignOptions(ArgParser& p);
/// The options; --terms and --param are read against the loaded plugins of `host`.
OptimizerOptions optimizerOptionsFrom(const ArgParser& p, const PluginHost& host);

struct DesignSetup {
    LoadedShape base, animal;
    std::vector<LoadedShape> moreAnimals;  ///< the second and later --animal (design only)
    std::unique_ptr<PluginHost> host;
    /// The shapes (ids: their mesh paths), --proxy-faces and the optimizer options (with the
    /// run's terms and --param values checked against the loaded plugins).
    DesignRequest request;
    std::shared_ptr<const DesignProblem> problem;  ///< the first animal's, prepared by the engine
};
/// Loads the shapes and the plugins and prepares the problem; throws with the file named.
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

/// The correspondence with segment names, e.g. [{"animal": 4, "animalName": "leg-front-left", ...}].
nlohmann::ordered_json correspondenceJson(const std::vector<std::pair<int, int>>& pairs, const DesignProblem& problem);
void writeJsonFile(const std::string& path, const nlohmann::ordered_json& j);
/// --pose PHI.json: the handles PHI pins ("pinnedHandles") at PHI's positions (the first
/// animal's pins). Throws UsageError when PHI pins none.
std::map<int, Vec3> posePins(const ArgParser& p, const DesignProblem& problem, PluginHost& host);
/// --correspondence "ANIMAL=BASE,...": segment names of the first animal and the base (Section
/// 8, directing the search): a correspondence the search evaluates under every turn and
/// expands. Throws UsageError for a malformed item or an unknown segment name.
std::vector<std::vector<std::pair<int, int>>> requestedCorrespondences(const ArgParser& p, const DesignProblem& problem);
/// Reads a configuration and checks it fits the problem (handle and scale counts; the handle
/// count is the bound deformer's).
Configuration readConfigurationFor(const std::string& path, const DesignProblem& problem, PluginHost& host);

}  // namespace zm::cli
