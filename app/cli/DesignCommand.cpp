// `zoomorph design --base SHAPE --animal SHAPE -o RESULT.(ply|obj|stl|off) [options]`
// The main job, end to end: correspondence search → CMA-ES refinement → full-resolution
// deformation → removals and volumetric merge → export, report and picture.
// --start PHI.json skips the search and refines from a (possibly hand-edited) configuration.
#include "ArgParser.h"
#include "Commands.h"
#include "DesignSupport.h"
#include "RenderSupport.h"

#include "core/Error.h"
#include "energy/EnergyEvaluator.h"
#include "energy/FullResolution.h"
#include "io/MeshIO.h"
#include "merge/LoopSmoothing.h"
#include "merge/Printability.h"
#include "merge/VolumetricMerge.h"
#include "optimize/DesignOptimizer.h"
#include "quality/DesignQuality.h"
#include "shape/ShapeIO.h"
#include "vdr/ZoneFunction.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>

namespace zm::cli {

int runDesign(const Args& args) {
    ArgParser p;
    declareDesignOptions(p);
    p.option("output").option("voxel").option("report").option("render").option("export-parts")
        .option("remove-base-segment", true).option("start").flag("smooth").option("smooth-levels").flag("no-auto-remove");
    p.parse(args);
    if (!p.has("base") || !p.has("animal") || !p.has("output") || !p.positionals().empty())
        throw UsageError("", "usage: zoomorph design --base SHAPE --animal SHAPE -o RESULT.ply [--weights T=W,...] [--seed N] [--voxel SIZE] [--report R.json] [--render P.png] [--export-parts DIR] [--start PHI.json]");
    if (p.values("animal").size() > 1 && p.has("start"))
        throw UsageError("", "--start refines one animal; give a single --animal with it");
    const int smoothLevels = p.has("smooth-levels") ? static_cast<int>(p.number("smooth-levels", 1, 1, 3)) : (p.has("smooth") ? 1 : 0);
    const std::string output = p.value("output");
    if (!formatFromPath(output) || output.ends_with(".gltf") || output.ends_with(".glb"))
        throw UsageError("", "cannot write '" + output + "' (use .ply .obj .stl .off)");
    OptimizerOptions options = optimizerOptionsFrom(p);
    std::vector<int> removals;
    for (const std::string& s : p.values("remove-base-segment")) {
        try {
            removals.push_back(std::stoi(s));
        } catch (const std::exception&) {
            throw UsageError("", "option --remove-base-segment: '" + s + "' is not a segment id");
        }
    }

    installInterruptHandler("design");
    const auto t0 = std::chrono::steady_clock::now();
    DesignSetup setup = prepareDesign(p, true);
    const LoadedShape& base = setup.base;
    const LoadedShape& animal = setup.animal;
    PluginHost& host = *setup.host;
    const DesignProblem& problem = *setup.problem;
    for (int id : removals) {
        const auto ids = base.shape.segmentIds();
        if (std::find(ids.begin(), ids.end(), id) == ids.end())
            throw UsageError("", "option --remove-base-segment: the base has no segment " + std::to_string(id));
    }
    applyPose(p, problem, options);
    DesignOptimizer optimizer(problem, host, options);
    OptimizerResult opt;
    if (p.has("start")) {
        opt.searched = readConfigurationFor(p.value("start"), problem);
        if (opt.searched.deformationNormalizer > 0) optimizer.pool().setDeformationNormalizer(opt.searched.deformationNormalizer);
        opt.searchedEnergy = optimizer.pool()[0].evaluate(opt.searched, options.weights);
        const auto t1 = std::chrono::steady_clock::now();
        opt.refined = optimizer.refine(opt.searched, opt, printOptimizerProgress, &gInterrupted);
        opt.refinedEnergy = optimizer.pool()[0].evaluate(opt.refined, options.weights);
        opt.refineSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    } else {
        opt = optimizer.run(printOptimizerProgress, &gInterrupted);
    }
    std::cerr << "\n[refine] E " << opt.searchedEnergy.total << " -> " << opt.refinedEnergy.total << " in "
              << opt.generations << " generations\n";

    // Full-resolution deformation with the refined configuration.
    const TriangleMesh deformedAnimal = deformedFullAnimal(problem, host, opt.refined);
    Shape deformedBase = deformedFullBase(problem, opt.refined);

    MergeInputs in;
    in.base = deformedBase.mesh;
    in.baseFaceSegments = deformedBase.faceSegments;
    in.baseFaceLabels = faceLabels(deformedBase);
    in.animals = {deformedAnimal};
    in.removeBaseSegments = removals;
    in.automaticRemovals = !p.has("no-auto-remove");
    in.animalFaceSegments = {problem.animal().faceSegments};
    in.correspondences = {opt.refined.correspondence};

    // Several animals (Fig. 19a): each further animal is designed against the base as the
    // earlier ones left it (base scales frozen), avoiding base segments already paired.
    nlohmann::ordered_json moreAnimalsJson = nlohmann::ordered_json::array();
    std::vector<std::vector<std::uint8_t>> salience = {faceSalience(problem.animal())};
    std::vector<int> taken;
    for (const auto& [a, b] : opt.refined.correspondence) taken.push_back(b);
    for (const LoadedShape& extra : setup.moreAnimals) {
        std::cerr << "[design] next animal: " << extra.shape.name << "\n";
        DesignProblem next(deformedBase, extra.shape, setup.problemOptions);
        OptimizerOptions o = options;
        o.freezeBaseScales = true;
        o.excludedBaseSegments = taken;
        DesignOptimizer nextOptimizer(next, host, o);
        const OptimizerResult r = nextOptimizer.run(printOptimizerProgress, &gInterrupted);
        std::cerr << "\n[refine] " << extra.shape.name << ": E " << r.searchedEnergy.total << " -> " << r.refinedEnergy.total << "\n";
        in.animals.push_back(deformedFullAnimal(next, host, r.refined));
        in.animalFaceSegments.push_back(next.animal().faceSegments);
        salience.push_back(faceSalience(next.animal()));
        in.correspondences.push_back(r.refined.correspondence);
        for (const auto& [a, b] : r.refined.correspondence) taken.push_back(b);
        moreAnimalsJson.push_back({{"animal", extra.meshPath}, {"configuration", nlohmann::ordered_json::parse(configurationToJson(r.refined))},
                                   {"energy", {{"afterSearch", energyJson(r.searchedEnergy)}, {"afterRefinement", energyJson(r.refinedEnergy)}}},
                                   {"correspondence", correspondenceJson(r.refined.correspondence, next)}});
    }
    MergeOptions mergeOptions;
    if (p.has("voxel")) mergeOptions.voxelSize = p.number("voxel", 0, 1e-9, 1e9);
    MergeResult merged = mergeVolumetric(
        in, mergeOptions, [](double f, const std::string& stage) { std::cerr << "[merge] " << stage << " (" << static_cast<int>(100 * f) << "%)\n"; },
        &gInterrupted);
    // Voxel-scale debris from carving (under 0.5% of the main piece) is dropped and reported.
    const std::vector<int> debris = removeSmallComponents(merged.mesh, 0.005);
    for (int faces : debris) std::cerr << "note: removed a loose fragment of " << faces << " faces\n";
    if (smoothLevels > 0) {
        std::cerr << "[smooth] Loop subdivision, " << smoothLevels << " level(s)\n";
        merged.mesh = loopSubdivide(merged.mesh, smoothLevels, &gInterrupted);
    }
    if (gInterrupted) throw CancelledError();  // before the printability check of a large mesh
    const PrintabilityReport printability = printabilityReport(merged.mesh);
    if (gInterrupted) throw CancelledError();
    // Judged on the final mesh against the deformed inputs (docs/cli.md, "quality").
    const DesignQuality quality =
        measureDesignQuality(merged.mesh, qualityInputs(in, merged.stats, std::move(salience), deformedBase.annotations.up));
    std::cerr << "[quality] " << qualitySummary(quality) << " (" << quality.seconds << " s)\n";
    if (gInterrupted) throw CancelledError();

    markWritingOutputs();
    writeMesh(output, merged.mesh);
    for (const RemovalDecision& d : merged.stats.removals)
        if (d.removed) std::cerr << "[merge] removed base segment " << d.baseSegment << " (replaced by animal segment " << d.animalSegment << ")\n";
    std::cerr << "wrote " << output << " (" << merged.mesh.faceCount() << " faces)\n";
    for (const std::string& problemText : printability.problems()) std::cerr << "warning: result " << problemText << "\n";
    if (p.has("render")) {
        Shape result;
        result.name = "result";
        result.mesh = merged.mesh;
        result.annotations.up = deformedBase.annotations.up;  // the picture upright like the base
        RenderRequest r;
        r.colour = "plain";
        renderShapeToPng(result, p.value("render"), r);
        std::cerr << "wrote " << p.value("render") << "\n";
    }
    if (p.has("export-parts")) {
        const std::string dir = p.value("export-parts");
        saveShape(deformedBase, dir, "deformed-base", "ply");
        Shape a = problem.animal();
        a.mesh = deformedAnimal;
        a.annotations.lbs.reset();  // the rig belongs to the rest pose
        saveShape(a, dir, "deformed-animal", "ply");
        for (std::size_t k = 1; k < in.animals.size(); ++k) {
            Shape more = setup.moreAnimals[k - 1].shape;
            more.mesh = in.animals[k];
            more.annotations.lbs.reset();
            more.annotations.ffd.reset();
            saveShape(more, dir, "deformed-animal-" + std::to_string(k + 1), "ply");
        }
        writeConfiguration((std::filesystem::path(dir) / "configuration.json").string(), opt.refined);
    }
    if (p.has("report")) {
        nlohmann::ordered_json j;
        j["base"] = base.meshPath;
        j["animal"] = animal.meshPath;
        j["output"] = output;
        j["seed"] = options.seed;
        j["configuration"] = nlohmann::ordered_json::parse(configurationToJson(opt.refined));
        j["energy"] = {{"afterSearch", energyJson(opt.searchedEnergy)}, {"afterRefinement", energyJson(opt.refinedEnergy)}};
        j["correspondence"] = correspondenceJson(opt.refined.correspondence, problem);
        if (!moreAnimalsJson.empty()) j["moreAnimals"] = moreAnimalsJson;
        if (p.has("start"))
            j["search"] = {{"method", "none: refined from " + p.value("start")}};
        else
            j["search"] = searchJson(opt.search, problem, options.weights, 10);
        j["refinement"] = {{"generations", opt.generations}, {"evaluations", opt.evaluations}, {"history", opt.history}};
        nlohmann::ordered_json automatic = nlohmann::ordered_json::array();
        for (const RemovalDecision& d : merged.stats.removals)
            automatic.push_back({{"baseSegment", d.baseSegment},
                                 {"baseName", base.shape.annotations.segments.count(d.baseSegment) ? base.shape.annotations.segments.at(d.baseSegment).name : ""},
                                 {"animalSegment", d.animalSegment}, {"removed", d.removed}, {"manyToOne", d.manyToOne}, {"functional", d.functional},
                                 {"revealsGash", d.revealsGash}, {"gashVoxels", d.gashVoxels},
                                 {"adjacentNotOverlapped", d.adjacentNotOverlapped}});
        j["removals"] = {{"requested", removals}, {"automatic", automatic},
                         {"removedBaseSegments", merged.stats.removedBaseSegments},
                         {"restrictedAnimalVoxels", merged.stats.restrictedAnimalVoxels},
                         {"looseFragmentsRemoved", debris}};
        const auto& pr = printability;
        j["printability"] = {{"printable", pr.printable()}, {"closed", pr.topology.closed()},
                             {"manifold", pr.topology.manifold()}, {"components", pr.topology.components},
                             {"componentFaces", pr.componentFaces}, {"volume", pr.volume},
                             {"thinnest", pr.thinnest}, {"problems", pr.problems()},
                             {"bounds", {{"min", {pr.bounds.min().x(), pr.bounds.min().y(), pr.bounds.min().z()}},
                                         {"max", {pr.bounds.max().x(), pr.bounds.max().y(), pr.bounds.max().z()}}}}};
        j["quality"] = qualityJson(quality);
        j["timings"] = {{"searchSeconds", opt.searchSeconds}, {"refineSeconds", opt.refineSeconds},
                        {"mergeSeconds", merged.stats.seconds},
                        {"totalSeconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}};
        j["voxelSize"] = merged.stats.voxelSize;
        j["smoothLevels"] = smoothLevels;
        writeJsonFile(p.value("report"), j);
    }
    return kExitOk;  // printability problems are warnings and in the report
}

}  // namespace zm::cli
