#include "run/DesignRun.h"

#include "run/RefineFrom.h"
#include "run/SearchSummary.h"

#include "core/Error.h"
#include "energy/AnimalDeformerBinding.h"
#include "energy/FullResolution.h"
#include "merge/LoopSmoothing.h"
#include "merge/Printability.h"
#include "quality/DesignQuality.h"
#include "shape/SegmentName.h"
#include "vdr/ZoneFunction.h"

#include <algorithm>
#include <chrono>

namespace zm {

namespace {
using Stage = DesignProgress::Stage;
constexpr int kSearchTop = 10;  ///< search nodes listed in the report

/// φ with the pins: the pinned handles at their positions and listed in pinnedHandles.
Configuration withPins(Configuration phi, const std::map<int, Vec3>& pins) {
    for (const auto& [h, position] : pins) {
        phi.animalHandles[static_cast<std::size_t>(h)] = position;
        if (std::find(phi.pinnedHandles.begin(), phi.pinnedHandles.end(), h) == phi.pinnedHandles.end())
            phi.pinnedHandles.push_back(h);
    }
    return phi;
}

void checkPins(const std::map<int, Vec3>& pins, std::size_t handles, const std::string& animal) {
    for (const auto& [h, position] : pins)
        if (h < 0 || h >= static_cast<int>(handles))
            throw UsageError("", "a pinned handle (" + std::to_string(h) + ") does not exist: the animal '" + animal + "' has " +
                                     std::to_string(handles) + " handles");
}

void checkRequest(const DesignRequest& r) {
    if (r.animals.empty()) throw UsageError("", "a design needs an animal");
    const Shape& base = r.problem ? r.problem->base() : r.base;
    const std::vector<int> ids = base.segmentIds();
    for (int id : r.removeBaseSegments)
        if (std::find(ids.begin(), ids.end(), id) == ids.end())
            throw UsageError("", "cannot remove base segment " + std::to_string(id) + ": the base has no such segment");
}

AnimalDesignReport animalReport(const DesignAnimal& a, const DesignProblem& problem, const OptimizerResult& r) {
    AnimalDesignReport out;
    out.id = a.id;
    out.name = problem.animal().name;
    out.refined = r.refined;
    out.searchedEnergy = r.searchedEnergy;
    out.refinedEnergy = r.refinedEnergy;
    out.correspondence = namedPairs(problem, r.refined.correspondence);
    out.pins = a.pins;
    out.generations = r.generations;
    out.evaluations = r.evaluations;
    out.infeasibleEvaluations = r.infeasibleEvaluations;
    out.restarts = r.restarts;
    out.history = r.history;
    out.searchSeconds = r.searchSeconds;
    out.refineSeconds = r.refineSeconds;
    return out;
}

RemovalReport removalReport(const RemovalDecision& d, const Shape& base, const std::vector<const Shape*>& animals) {
    RemovalReport r;
    r.decision = d;
    r.baseName = segmentName(base, d.baseSegment);
    if (d.animal >= 0 && d.animal < static_cast<int>(animals.size()) && d.animalSegment >= 0)
        r.animalName = segmentName(*animals[d.animal], d.animalSegment);
    for (int s : d.adjacentNotOverlapped) r.adjacentNotOverlappedNames.push_back(segmentName(base, s));
    return r;
}

DesignProgress at(DesignProgress::Stage stage, int animal = 0) {
    DesignProgress p;
    p.stage = stage;
    p.animal = animal;
    return p;
}

DesignProgress designed(int animal, const AnimalDesignReport& report) {
    DesignProgress p = at(DesignProgress::Stage::Designed, animal);
    p.designed = &report;
    return p;
}

DesignProgress merging(double fraction, const std::string& what) {
    DesignProgress p = at(DesignProgress::Stage::Merge);
    p.fraction = fraction;
    p.what = what;
    return p;
}

/// The pipeline's state between its stages.
class Runner {
public:
    Runner(const DesignRequest& r, PluginHost& host, RunControl& control, const DesignProgressFn& progress)
        : request_(r), host_(host), control_(control), progress_(progress) {}
    DesignOutcome run();

private:
    void notify(DesignProgress p);
    std::function<void(const OptimizerProgress&)> optimizerProgress(int animal);
    OptimizerResult designFirst(DesignOptimizer& optimizer);
    void deformFirst();
    void designFurther(std::size_t k);
    void merge();
    void report();

    const DesignRequest& request_;
    PluginHost& host_;
    RunControl& control_;
    const DesignProgressFn& progress_;
    std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
    DesignOutcome out_;
    std::vector<std::unique_ptr<DesignProblem>> further_;  ///< the problems of the further animals
    MergeInputs in_;
    MergeResult merged_;
    std::vector<std::vector<std::uint8_t>> salience_;
    std::vector<int> taken_;  ///< base segments paired so far
    std::vector<int> debris_, voids_;
};

void Runner::notify(DesignProgress p) {
    p.animals = static_cast<int>(request_.animals.size());
    if (p.animalName.empty()) p.animalName = request_.animals.at(p.animal).shape.name;
    if (progress_) progress_(p);
    control_.checkpoint();  // waits here while paused; throws once cancelled
}

std::function<void(const OptimizerProgress&)> Runner::optimizerProgress(int animal) {
    return [this, animal](const OptimizerProgress& o) {
        DesignProgress p = at(o.stage == "refine" ? Stage::Refine : Stage::Search, animal);
        p.step = o.step, p.steps = o.steps, p.bestEnergy = o.bestEnergy;
        notify(p);
    };
}

DesignOutcome Runner::run() {
    checkRequest(request_);
    // Every animal's deformer must be loaded before anything is computed (the message names
    // the animal's file — else its name and the caller's id, a project id — and lists the
    // loaded deformers).
    for (const DesignAnimal& a : request_.animals)
        if (a.shape.annotations.role == ShapeRole::Animal)
            requireDeformer(host_, a.shape.annotations,
                            !a.source.empty()                    ? a.source
                            : a.id.empty() || a.id == a.shape.name ? a.shape.name
                                                                   : a.shape.name + " (" + a.id + ")");
    notify(at(Stage::Prepare));
    out_.problem = request_.problem ? request_.problem : prepareDesignProblem(request_);
    out_.search = request_.search;
    OptimizerOptions options = request_.optimizer;
    options.pinnedHandles = request_.animals[0].pins;
    DesignOptimizer optimizer(*out_.problem, host_, options);
    out_.handleEdges = optimizer.pool()[0].deformer().handleEdges();
    const OptimizerResult first = designFirst(optimizer);
    out_.configuration = first.refined;
    out_.report.animals.push_back(animalReport(request_.animals[0], *out_.problem, first));
    notify(designed(0, out_.report.animals.back()));
    deformFirst();
    for (std::size_t k = 1; k < request_.animals.size(); ++k) designFurther(k);
    merge();
    report();
    return std::move(out_);
}

/// The first animal's configuration: searched and refined, refined from the given start,
/// or the given start as it is.
OptimizerResult Runner::designFirst(DesignOptimizer& optimizer) {
    const DesignAnimal& animal = request_.animals[0];
    const EnergyWeights& weights = request_.optimizer.weights;
    if (request_.search && request_.search->deformationNormalizer > 0)
        optimizer.pool().setDeformationNormalizer(request_.search->deformationNormalizer);
    else if (request_.start != DesignStart::Search && request_.startConfiguration.deformationNormalizer > 0)
        optimizer.pool().setDeformationNormalizer(request_.startConfiguration.deformationNormalizer);
    if (request_.start == DesignStart::Search) {
        notify(at(Stage::Search));
        checkPins(animal.pins, optimizer.pool()[0].handleCount(), out_.problem->animal().name);
        OptimizerResult r = optimizer.run(optimizerProgress(0), control_.flag());
        out_.report.search = summariseSearch(r.search, *out_.problem, weights, kSearchTop);
        out_.report.startNode = r.search.best;
        out_.search = std::make_shared<const CorrespondenceSearchResult>(std::move(r.search));
        return r;
    }
    out_.report.startNode = request_.startNode;
    const Configuration& start = request_.startConfiguration;
    checkPins(animal.pins, start.animalHandles.size(), out_.problem->animal().name);
    if (request_.start == DesignStart::Refine) {
        notify(at(Stage::Refine));
        return refineFrom(optimizer, withPins(start, animal.pins), weights, optimizerProgress(0), control_.flag());
    }
    notify(at(Stage::Evaluate));
    OptimizerResult r;
    r.searched = request_.before.value_or(start);
    r.refined = start;
    r.searchedEnergy = optimizer.pool()[0].evaluate(r.searched, weights);
    r.refinedEnergy = optimizer.pool()[0].evaluate(r.refined, weights);
    r.evaluations = 2;
    return r;
}

void Runner::deformFirst() {
    notify(at(Stage::Deform));
    const DesignProblem& problem = *out_.problem;
    out_.deformedAnimals.push_back(deformedFullAnimal(problem, host_, out_.configuration));
    out_.deformedBase = deformedFullBase(problem, out_.configuration);
    const Shape& base = out_.deformedBase;
    in_.base = base.mesh;
    in_.baseFaceSegments = base.faceSegments;
    in_.baseFaceLabels = faceLabels(base);
    in_.animals = {out_.deformedAnimals[0]};
    in_.removeBaseSegments = request_.removeBaseSegments;
    in_.automaticRemovals = request_.automaticRemovals;
    in_.up = base.annotations.up;
    in_.animalFaceSegments = {problem.animal().faceSegments};
    in_.correspondences = {out_.configuration.correspondence};
    salience_ = {faceSalience(problem.animal())};
    for (const auto& [a, b] : out_.configuration.correspondence) taken_.push_back(b);
}

/// Several animals (Fig. 19a): animal k against the base as the earlier ones left it.
void Runner::designFurther(std::size_t k) {
    const DesignAnimal& animal = request_.animals[k];
    notify(at(Stage::NextAnimal, static_cast<int>(k)));
    further_.push_back(std::make_unique<DesignProblem>(out_.deformedBase, animal.shape, out_.problem->options()));
    const DesignProblem& next = *further_.back();
    OptimizerOptions o = request_.optimizer;
    o.freezeBaseScales = true;
    o.excludedBaseSegments = taken_;
    o.pinnedHandles = animal.pins;  // this animal's own pins only
    o.seedCorrespondences.clear();  // the designer's correspondences name the first animal's segments
    DesignOptimizer optimizer(next, host_, o);
    checkPins(animal.pins, optimizer.pool()[0].handleCount(), next.animal().name);
    const OptimizerResult r = optimizer.run(optimizerProgress(static_cast<int>(k)), control_.flag());
    out_.report.animals.push_back(animalReport(animal, next, r));
    notify(designed(static_cast<int>(k), out_.report.animals.back()));
    out_.deformedAnimals.push_back(deformedFullAnimal(next, host_, r.refined));
    in_.animals.push_back(out_.deformedAnimals.back());
    in_.animalFaceSegments.push_back(next.animal().faceSegments);
    salience_.push_back(faceSalience(next.animal()));
    in_.correspondences.push_back(r.refined.correspondence);
    for (const auto& [a, b] : r.refined.correspondence) taken_.push_back(b);
}

void Runner::merge() {
    notify(merging(0, "start"));
    merged_ = mergeVolumetric(
        in_, request_.merge,
        [this](double f, const std::string& what) { notify(merging(f, what)); },
        control_.flag());
    // Sealed air pockets are filled, then voxel-scale debris from carving (under 0.5% of the
    // main piece) is dropped; both are reported.
    if (request_.fillEnclosedVoids) voids_ = fillEnclosedVoids(merged_.mesh);
    debris_ = removeSmallComponents(merged_.mesh, request_.looseFragmentFraction);
    if (request_.smoothLevels > 0) {
        notify(at(Stage::Smooth));
        merged_.mesh = loopSubdivide(merged_.mesh, request_.smoothLevels, control_.flag());
    }
    notify(at(Stage::Measure));  // before the printability check of a large mesh
}
void Runner::report() {
    DesignReport& r = out_.report;
    r.printability = printabilityReport(merged_.mesh);
    control_.checkpoint();
    // Judged on the final mesh against the deformed inputs (quality/DesignQuality.h).
    r.quality = measureDesignQuality(merged_.mesh, qualityInputs(in_, merged_.stats, std::move(salience_), out_.deformedBase.annotations.up));
    control_.checkpoint();
    const DesignProblem& problem = *out_.problem;
    r.baseId = request_.baseId;
    r.baseName = problem.base().name;
    r.seed = request_.optimizer.seed;
    r.terms = termSettings(host_, request_.optimizer.terms, request_.optimizer.weights, request_.optimizer.termParameters);
    r.origin = request_.origin.empty() ? (request_.start == DesignStart::Search ? "search" : "start") : request_.origin;
    r.startFrom = request_.startFrom;
    r.requestedRemovals = request_.removeBaseSegments;
    for (int b : r.requestedRemovals) r.requestedRemovalNames.push_back(segmentName(problem.base(), b));
    std::vector<const Shape*> animals = {&problem.animal()};
    for (const auto& p : further_) animals.push_back(&p->animal());
    for (const RemovalDecision& d : merged_.stats.removals) r.automaticRemovals.push_back(removalReport(d, problem.base(), animals));
    r.removedBaseSegments = merged_.stats.removedBaseSegments;
    r.restrictedAnimalVoxels = merged_.stats.restrictedAnimalVoxels;
    r.looseFragmentsRemoved = debris_;
    r.enclosedVoidsFilled = voids_;
    r.mergeSeconds = merged_.stats.seconds;
    r.voxelSize = merged_.stats.voxelSize;
    r.smoothLevels = request_.smoothLevels;
    r.faceCount = merged_.mesh.faceCount();
    r.vertexCount = merged_.mesh.vertexCount();
    out_.mesh = std::move(merged_.mesh);
    r.totalSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}
}  // namespace

ProblemOptions designProblemOptions(const DesignRequest& request) {
    ProblemOptions o;
    o.baseProxyFaces = o.animalProxyFaces = request.proxyFaces;
    o.deformerParameters["warm-start"] = 0;  // reproducible: every evaluation independent of the previous one
    return o;
}

std::shared_ptr<const DesignProblem> prepareDesignProblem(const DesignRequest& request) {
    if (request.animals.empty()) throw UsageError("", "a design needs an animal");
    return std::make_shared<const DesignProblem>(request.base, request.animals[0].shape, designProblemOptions(request));
}

DesignOutcome runDesign(const DesignRequest& request, PluginHost& host, RunControl& control, const DesignProgressFn& progress) {
    return Runner(request, host, control, progress).run();
}

}  // namespace zm
