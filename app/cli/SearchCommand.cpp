// `zoomorph search` (Section 7.1) and `zoomorph refine` (Section 7.2): the two stages of
// the optimisation on their own, each writing a configuration φ and a JSON report, so a
// designer can inspect φ̂, edit the pose (move handles, pin some) and resume.
#include "ArgParser.h"
#include "Commands.h"
#include "DesignSupport.h"

#include "core/Error.h"
#include "optimize/BaseShapeControl.h"
#include "run/RefineFrom.h"
#include "run/SearchSummary.h"

#include <iostream>

namespace zm::cli {

int runSearch(const Args& args) {
    ArgParser p;
    declareDesignOptions(p);
    p.option("output").option("report").option("top").option("node").flag("no-placements");
    p.parse(args);
    if (!p.has("base") || !p.has("animal") || !p.has("output") || !p.positionals().empty())
        throw UsageError("", "usage: zoomorph search --base SHAPE --animal SHAPE -o PHI.json [--report R.json] [--weights T=W,...] "
                             "[--search-nodes N] [--search-seconds S] [--search-depth D] [--search-branching B] [--search-descents N] [--placements-compete] [--limb-alignment off|on|best] [--no-placements] [--top K] [--node N]");
    const int top = static_cast<int>(p.number("top", 10, 0, 1e6));
    installInterruptHandler("search");
    DesignSetup setup = prepareDesign(p);
    OptimizerOptions options = setup.request.optimizer;
    options.placementRoots = !p.has("no-placements");
    options.pinnedHandles = posePins(p, *setup.problem, *setup.host);
    options.seedCorrespondences = requestedCorrespondences(p, *setup.problem);
    DesignOptimizer optimizer(*setup.problem, *setup.host, options);
    const CorrespondenceSearchResult r = optimizer.searchCorrespondence(printOptimizerProgress, &gInterrupted);
    std::cerr << "\n";
    if (r.best < 0)
        throw InputError(setup.animal.meshPath, "no feasible configuration: every correspondence has infinite energy");
    // --node N (a node number of the report's "best" list): write that node's φ instead of
    // the best one, to explore other correspondences (Section 8) or refine from one.
    int chosen = r.best;
    if (p.has("node")) {
        chosen = static_cast<int>(p.number("node", 0, 0, 1e9));
        if (chosen >= static_cast<int>(r.nodes.size()))
            throw UsageError("", "option --node: the search has " + std::to_string(r.nodes.size()) + " nodes (0.." +
                                     std::to_string(r.nodes.size() - 1) + ")");
        if (!r.nodes[chosen].feasible())
            std::cerr << "warning: node " << chosen << " is infeasible (infinite energy)\n";
    }
    const CorrespondenceNode& best = r.nodes[chosen];
    markWritingOutputs();
    writeConfiguration(p.value("output"), best.phi);
    std::cerr << "[search] " << r.nodes.size() << " nodes (" << r.pruned << " pruned) in " << r.seconds << " s; best E = "
              << best.total(options.weights) << "\n";
    for (const auto& c : correspondenceJson(best.pairs, *setup.problem))
        std::cerr << "  " << c["animalName"].get<std::string>() << " -> " << c["baseName"].get<std::string>() << "\n";
    std::cerr << "wrote " << p.value("output") << "\n";
    if (p.has("report")) {
        nlohmann::ordered_json j;
        j["base"] = setup.base.meshPath;
        j["animal"] = setup.animal.meshPath;
        j["configuration"] = p.value("output");
        j["energy"] = energyJson(optimizer.pool()[0].evaluate(best.phi, options.weights));
        j["terms"] = termSettingsJson(termSettings(*setup.host, options.terms, options.weights, options.termParameters));
        j["correspondence"] = correspondenceJson(best.pairs, *setup.problem);
        j["search"] = searchReportJson(summariseSearch(r, *setup.problem, options.weights, top));
        writeJsonFile(p.value("report"), j);
    }
    return kExitOk;
}

int runRefine(const Args& args) {
    ArgParser p;
    declareDesignOptions(p);
    p.option("configuration").option("output").option("report").option("base-weight");
    p.parse(args);
    if (!p.has("base") || !p.has("animal") || !p.has("configuration") || !p.has("output") || !p.positionals().empty())
        throw UsageError("", "usage: zoomorph refine --base SHAPE --animal SHAPE --configuration PHI.json -o REFINED.json "
                             "[--report R.json] [--seed N] [--generations N] [--weights T=W,...]");
    installInterruptHandler("refine");
    DesignSetup setup = prepareDesign(p);
    const OptimizerOptions& options = setup.request.optimizer;
    const Configuration start = readConfigurationFor(p.value("configuration"), *setup.problem, *setup.host);
    DesignOptimizer optimizer(*setup.problem, *setup.host, options);
    if (start.deformationNormalizer > 0) optimizer.pool().setDeformationNormalizer(start.deformationNormalizer);
    if (p.has("base-weight")) {
        // Base-shape control (Section 8): only the base scales move, the animal follows.
        const double w = p.number("base-weight", 1, 0, 1e9);
        BaseShapeControl control(*setup.problem, optimizer.pool()[0], start);
        const EnergyBreakdown before = optimizer.pool()[0].evaluateDeformationOnly(start, [&] {
            EnergyWeights x = options.weights;
            for (const std::string& id : optimizer.pool()[0].baseRegulariserIds()) x[id] = w;  // E_df^b (Eq. 4)
            return x;
        }());
        const BaseControlUpdate u = control.update(w, options.weights, 50);
        markWritingOutputs();
        writeConfiguration(p.value("output"), u.phi);
        std::cerr << "[base control] w_df^b = " << w << ": deformation energy " << before.total << " -> " << u.energy.total
                  << " in " << u.iterations << " steps, " << 1000 * u.seconds << " ms\nwrote " << p.value("output") << "\n";
        if (p.has("report")) {
            nlohmann::ordered_json j;
            j["start"] = p.value("configuration");
            j["configuration"] = p.value("output");
            j["baseWeight"] = w;
            j["energy"] = {{"start", energyJson(before)}, {"controlled", energyJson(u.energy)}};
            j["baseControl"] = {{"iterations", u.iterations}, {"evaluations", u.evaluations}, {"seconds", u.seconds}};
            writeJsonFile(p.value("report"), j);
        }
        return kExitOk;
    }
    const OptimizerResult r = refineFrom(optimizer, start, options.weights, printOptimizerProgress, &gInterrupted,
                                         p.value("configuration"));
    markWritingOutputs();
    writeConfiguration(p.value("output"), r.refined);
    std::cerr << "\n[refine] E " << r.searchedEnergy.total << " -> " << r.refinedEnergy.total << " in " << r.generations
              << " generations, " << r.refineSeconds << " s\nwrote " << p.value("output") << "\n";
    if (p.has("report")) {
        nlohmann::ordered_json j;
        j["base"] = setup.base.meshPath;
        j["animal"] = setup.animal.meshPath;
        j["start"] = p.value("configuration");
        j["configuration"] = p.value("output");
        j["seed"] = options.seed;
        j["terms"] = termSettingsJson(termSettings(*setup.host, options.terms, options.weights, options.termParameters));
        j["energy"] = {{"start", energyJson(r.searchedEnergy)}, {"refined", energyJson(r.refinedEnergy)}};
        j["correspondence"] = correspondenceJson(r.refined.correspondence, *setup.problem);
        j["refinement"] = {{"generations", r.generations}, {"evaluations", r.evaluations}, {"seconds", r.refineSeconds},
                           {"history", r.history}};
        writeJsonFile(p.value("report"), j);
    }
    return kExitOk;
}

}  // namespace zm::cli
