// `zoomorph design --base SHAPE --animal SHAPE -o RESULT.(ply|obj|stl|off) [options]`
// The main job, end to end, as the engine's DesignRun (run/DesignRun.h) does it:
// correspondence search → CMA-ES refinement → full-resolution deformation → further
// animals → removals and volumetric merge → printability and quality. This command reads
// the options into a DesignRequest, prints the progress and writes the mesh, the report
// (run/DesignReportJson.h), the picture and the parts.
// --start PHI.json skips the search and refines from a (possibly hand-edited) configuration.
#include "ArgParser.h"
#include "Commands.h"
#include "DesignSupport.h"
#include "RenderSupport.h"

#include "core/Error.h"
#include "io/MeshIO.h"
#include "run/DesignRun.h"
#include "shape/ShapeIO.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>

namespace zm::cli {

namespace {
std::vector<int> removalOptions(const ArgParser& p) {
    std::vector<int> removals;
    for (const std::string& s : p.values("remove-base-segment")) {
        try {
            removals.push_back(std::stoi(s));
        } catch (const std::exception&) {
            throw UsageError("", "option --remove-base-segment: '" + s + "' is not a segment id");
        }
    }
    return removals;
}

void printDesignProgress(const DesignProgress& p, int smoothLevels) {
    using Stage = DesignProgress::Stage;
    if ((p.stage == Stage::Search || p.stage == Stage::Refine) && p.steps > 0)
        printOptimizerProgress({p.stage == Stage::Refine ? "refine" : "search", p.step, p.steps, p.bestEnergy});
    else if (p.stage == Stage::NextAnimal)
        std::cerr << "[design] next animal: " << p.animalName << "\n";
    else if (p.stage == Stage::Designed && p.animal == 0)
        std::cerr << "\n[refine] E " << p.designed->searchedEnergy.total << " -> " << p.designed->refinedEnergy.total << " in "
                  << p.designed->generations << " generations\n";
    else if (p.stage == Stage::Designed)
        std::cerr << "\n[refine] " << p.animalName << ": E " << p.designed->searchedEnergy.total << " -> "
                  << p.designed->refinedEnergy.total << "\n";
    else if (p.stage == Stage::Merge && p.what != "start")
        std::cerr << "[merge] " << p.what << " (" << static_cast<int>(100 * p.fraction) << "%)\n";
    else if (p.stage == Stage::Smooth)
        std::cerr << "[smooth] Loop subdivision, " << smoothLevels << " level(s)\n";
}

/// The request beyond what prepareDesign read: removals, merge, smoothing, --pose, --start.
void completeRequest(const ArgParser& p, DesignSetup& setup, int smoothLevels) {
    DesignRequest& r = setup.request;
    r.removeBaseSegments = removalOptions(p);
    r.automaticRemovals = !p.has("no-auto-remove");
    r.fillEnclosedVoids = !p.has("keep-voids");
    if (p.has("voxel")) r.merge.voxelSize = p.number("voxel", 0, 1e-9, 1e9);
    r.smoothLevels = smoothLevels;
    r.problem = setup.problem;
    r.animals[0].pins = posePins(p, *setup.problem, *setup.host);
    r.optimizer.seedCorrespondences = requestedCorrespondences(p, *setup.problem);
    if (p.has("start")) {
        r.start = DesignStart::Refine;
        r.startConfiguration = readConfigurationFor(p.value("start"), *setup.problem, *setup.host);
        r.startFrom = "refined from " + p.value("start");
        r.origin = "start";
    }
}

void printOutcome(const DesignOutcome& d, const std::string& output) {
    const DesignReport& r = d.report;
    for (int faces : r.looseFragmentsRemoved) std::cerr << "note: removed a loose fragment of " << faces << " faces\n";
    for (int faces : r.enclosedVoidsFilled)
        std::cerr << "note: filled an air pocket sealed inside the result (its wall: " << faces << " faces)\n";
    std::cerr << "[quality] " << qualitySummary(r.quality) << " (" << r.quality.seconds << " s)\n";
    for (const RemovalReport& x : r.automaticRemovals)
        if (x.decision.removed)
            std::cerr << "[merge] removed base segment " << x.decision.baseSegment << " (replaced by animal segment "
                      << x.decision.animalSegment << ")\n";
    std::cerr << "wrote " << output << " (" << d.mesh.faceCount() << " faces)\n";
    for (const std::string& problemText : r.printability.problems()) std::cerr << "warning: result " << problemText << "\n";
}

void renderResult(const DesignOutcome& d, const std::string& path) {
    Shape result;
    result.name = "result";
    result.mesh = d.mesh;
    result.annotations.up = d.deformedBase.annotations.up;  // the picture upright like the base
    RenderRequest r;
    r.colour = "plain";
    renderShapeToPng(result, path, r);
    std::cerr << "wrote " << path << "\n";
}

void exportParts(const DesignOutcome& d, const DesignSetup& setup, const std::string& dir) {
    saveShape(d.deformedBase, dir, "deformed-base", "ply");
    Shape a = d.problem->animal();
    a.mesh = d.deformedAnimals[0];
    a.annotations.lbs.reset();  // the rig belongs to the rest pose
    saveShape(a, dir, "deformed-animal", "ply");
    for (std::size_t k = 1; k < d.deformedAnimals.size(); ++k) {
        Shape more = setup.moreAnimals[k - 1].shape;
        more.mesh = d.deformedAnimals[k];
        more.annotations.clearDeformer();
        saveShape(more, dir, "deformed-animal-" + std::to_string(k + 1), "ply");
    }
    writeConfiguration((std::filesystem::path(dir) / "configuration.json").string(), d.configuration);
}

/// The engine's report with the command's output path after "animal" and its wall time.
nlohmann::ordered_json reportJson(const DesignReport& r, const std::string& output, double totalSeconds) {
    const nlohmann::ordered_json report = designReportJson(r);
    nlohmann::ordered_json j;
    for (const auto& [key, value] : report.items()) {
        j[key] = value;
        if (key == "animal") j["output"] = output;
    }
    j["timings"]["totalSeconds"] = totalSeconds;
    return j;
}
}  // namespace

int runDesign(const Args& args) {
    ArgParser p;
    declareDesignOptions(p);
    p.option("output").option("voxel").option("report").option("render").option("export-parts")
        .option("remove-base-segment", true).option("start").flag("smooth").option("smooth-levels").flag("no-auto-remove").flag("keep-voids");
    p.parse(args);
    if (!p.has("base") || !p.has("animal") || !p.has("output") || !p.positionals().empty())
        throw UsageError("", "usage: zoomorph design --base SHAPE --animal SHAPE -o RESULT.ply [--weights T=W,...] [--seed N] [--voxel SIZE] [--report R.json] [--render P.png] [--export-parts DIR] [--start PHI.json]");
    if (p.values("animal").size() > 1 && p.has("start"))
        throw UsageError("", "--start refines one animal; give a single --animal with it");
    const int smoothLevels = p.has("smooth-levels") ? static_cast<int>(p.number("smooth-levels", 1, 1, 3)) : (p.has("smooth") ? 1 : 0);
    const std::string output = p.value("output");
    if (!formatFromPath(output) || output.ends_with(".gltf") || output.ends_with(".glb"))
        throw UsageError("", "cannot write '" + output + "' (use .ply .obj .stl .off)");
    removalOptions(p);  // usage errors before anything is loaded

    installInterruptHandler("design");
    const auto t0 = std::chrono::steady_clock::now();
    DesignSetup setup = prepareDesign(p, true);
    completeRequest(p, setup, smoothLevels);
    RunControl control(gInterrupted);
    const DesignOutcome d =
        runDesign(setup.request, *setup.host, control, [&](const DesignProgress& x) { printDesignProgress(x, smoothLevels); });

    markWritingOutputs();
    writeMesh(output, d.mesh);
    printOutcome(d, output);
    if (p.has("render")) renderResult(d, p.value("render"));
    if (p.has("export-parts")) exportParts(d, setup, p.value("export-parts"));
    if (p.has("report"))
        writeJsonFile(p.value("report"),
                      reportJson(d.report, output, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()));
    return kExitOk;  // printability problems are warnings and in the report
}

}  // namespace zm::cli
