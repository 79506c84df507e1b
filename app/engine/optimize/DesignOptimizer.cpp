#include "optimize/DesignOptimizer.h"

#include "core/Error.h"
#include "optimize/CmaEs.h"
#include "optimize/SearchNormalizer.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

namespace zm {
namespace {

double seconds(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

void checkCancel(const std::atomic<bool>* cancel) {
    if (cancel && cancel->load()) throw CancelledError();
}

}  // namespace

DesignOptimizer::DesignOptimizer(const DesignProblem& problem, PluginHost& host, const OptimizerOptions& options)
    : problem_(problem), options_(options), pool_(problem, host, options.threads, options.terms, options.termParameters) {}

std::vector<Configuration> DesignOptimizer::placementCandidates() {
    const Configuration rest = pool_[0].restConfiguration();
    const auto box = problem_.base().mesh.bounds();
    const Vec3 centre = box.center();
    const int upAxis = problem_.base().annotations.up.axis;
    Vec3 up = Vec3::Zero();
    up[upAxis] = problem_.base().annotations.up.sign;
    const double height = box.sizes()[upAxis];
    std::vector<Configuration> candidates;
    // Standing placements: the animal's feet on the base's floor, at a few heights
    // relative to the base (a horse whose back becomes a seat, a cow under a table ...).
    const double restMin = [&] {
        double m = std::numeric_limits<double>::infinity();
        for (const Vec3& v : problem_.animal().mesh.vertices) m = std::min(m, up.dot(v - centre));
        return m;
    }();
    const double restHeight = problem_.animal().mesh.bounds().sizes()[upAxis];
    double floor = std::numeric_limits<double>::infinity();
    for (const Vec3& v : problem_.base().mesh.vertices) floor = std::min(floor, up.dot(v - centre));
    // Scale and turn are the configuration's σ and θ, applied outside the deformer
    // (AnimalPlacement.h), so a placement deforms nothing.
    auto place = [&](int turn, double scale, double lift) {
        Configuration c = rest;
        c.animalTurn = turn * std::numbers::pi / 2;
        c.animalScale = scale;
        const Eigen::Matrix3d R = Eigen::AngleAxisd(c.animalTurn, up).toRotationMatrix();
        for (Vec3& h : c.animalHandles) h = centre + scale * (R * (h - centre)) + lift * up;
        return c;
    };
    for (int turn = 0; turn < 4; ++turn)
        for (double relative : {0.5, 0.65, 0.8, 1.0}) {
            const double scale = std::clamp(relative * height / restHeight, options_.minAnimalScale, options_.maxAnimalScale);
            candidates.push_back(place(turn, scale, floor - scale * restMin));
        }
    for (int turn = 0; turn < 4; ++turn)
        for (double scale : {0.8, 1.0, 1.2})
            for (double lift : {-0.2, 0.0, 0.2}) candidates.push_back(place(turn, scale, lift * height));
    return candidates;
}

CorrespondenceSearchResult DesignOptimizer::searchCorrespondence(const std::function<void(const OptimizerProgress&)>& progress,
                                                                 const std::atomic<bool>* cancel) {
    CorrespondenceSearchOptions o;
    o.nodeBudget = options_.searchNodeBudget;
    o.timeBudgetSeconds = options_.searchSeconds;
    o.maxDepth = options_.searchMaxDepth;
    o.branching = options_.searchBranching;
    o.deformationSampleDescents = options_.searchDescents;
    o.placementsCompete = options_.placementsCompete;
    o.weights = options_.weights;
    o.excludedBaseSegments = options_.excludedBaseSegments;
    o.pinnedHandles = options_.pinnedHandles;
    o.seedCorrespondences = options_.seedCorrespondences;
    o.minGlobalScale = options_.minAnimalScale;
    o.maxGlobalScale = options_.maxAnimalScale;
    const std::vector<Configuration> roots = options_.placementRoots ? placementCandidates() : std::vector<Configuration>{};
    // With both alignments the progress counts both runs as one: the second run has the
    // same level 1 (the same pair groups), so the same budget, and continues the count.
    const int runs = options_.limbAlignment == OptimizerOptions::LimbAlignment::Best ? 2 : 1;
    int run = 0;
    auto runWith = [&](bool rotateLimbs) {
        o.alignment.rotateLimbs = rotateLimbs;
        CorrespondenceSearch search(problem_, pool_, o);
        CorrespondenceSearchResult r = search.run(roots,
                                                  [&](const SearchProgress& s) {
                                                      if (progress)
                                                          progress({"search", run * s.budget + s.nodes, runs * s.budget, s.bestEnergy});
                                                  },
                                                  cancel);
        ++run;
        return r;
    };
    if (options_.limbAlignment != OptimizerOptions::LimbAlignment::Best)
        return runWith(options_.limbAlignment == OptimizerOptions::LimbAlignment::On);
    // Both alignments, as one search: one D_m, the median over both (SearchNormalizer.h),
    // then the lower total of φ̂ wins (a node with a correspondence before none, as
    // selectBestNode would; a search with no feasible node loses).
    // The second run takes the nodes without a laid-along limb from the first
    // (CorrespondenceSearchOptions::reuse): their φ(c) is the same.
    CorrespondenceSearchResult plain = runWith(false);
    o.reuse = &plain;
    CorrespondenceSearchResult aligned = runWith(true);
    o.reuse = nullptr;
    plain.reused = aligned.reused;  // reported whichever run is kept (SearchReport::reused)
    if (const double joint = jointDeformationNormalizer({&plain, &aligned}); joint > 0) {
        renormalizeSearch(plain, joint, o.weights);
        renormalizeSearch(aligned, joint, o.weights);
        pool_.setDeformationNormalizer(joint);
    }
    auto rank = [&](const CorrespondenceSearchResult& r) {
        if (r.best < 0) return std::make_pair(2, 0.0);
        return std::make_pair(r.bestNode().pairs.empty() ? 1 : 0, r.bestNode().total(o.weights));
    };
    return rank(aligned) < rank(plain) ? aligned : plain;
}

std::vector<double> DesignOptimizer::handleSteps(const Configuration& start, double handleStep) const {
    std::vector<double> steps(start.animalHandles.size(), handleStep);
    if (!(options_.stepPerBoneLength > 0)) return steps;
    const sdk::AnimalRig rig = problem_.proxyRig();
    for (std::size_t b = 0; b < rig.bones.size; ++b) {
        const auto [i, j] = rig.bones[b];
        if (i < 0 || j < 0 || i >= static_cast<int>(steps.size()) || j >= static_cast<int>(steps.size())) continue;
        const double bound = options_.stepPerBoneLength * (start.animalHandles[i] - start.animalHandles[j]).norm();
        if (bound > 0) {
            steps[i] = std::min(steps[i], bound);
            steps[j] = std::min(steps[j], bound);
        }
    }
    return steps;
}

Configuration DesignOptimizer::refine(const Configuration& start, OptimizerResult& result,
                                      const std::function<void(const OptimizerProgress&)>& progress,
                                      const std::atomic<bool>* cancel) {
    const double diagonal = problem_.base().mesh.bounds().diagonal().norm();
    std::vector<bool> pinned(start.animalHandles.size(), false);
    for (int h : start.pinnedHandles)
        if (h >= 0 && h < static_cast<int>(pinned.size())) pinned[h] = true;
    std::vector<int> free;
    for (int h = 0; h < static_cast<int>(pinned.size()); ++h)
        if (!pinned[h]) free.push_back(h);
    const int nHandles = static_cast<int>(free.size()) * 3;
    const int nScales = options_.freezeBaseScales ? 0 : static_cast<int>(start.baseScales.size());
    // x = [handle offsets, log base scales, log animal-scale change], each in units of its
    // own step (issue 14, point 6): one σ₀ for all would freeze the base scales, whose
    // natural steps are ~10× larger than a handle's 0.5 % of the diagonal. x = 0 is the
    // start. A change of the animal's scale carries the handles with it (about the animal's
    // centre), so it costs no deformation by itself; it stays within a band around the
    // scale the correspondence search chose.
    const Vec3& centre = problem_.animalCentre();
    const double minScale = std::max(options_.minAnimalScale, start.animalScale / options_.refineScaleBand);
    const double maxScale = std::min(options_.maxAnimalScale, start.animalScale * options_.refineScaleBand);
    const double handleStep = diagonal * options_.initialStep;
    const std::vector<double> steps = handleSteps(start, handleStep);
    auto toConfiguration = [&](const Eigen::VectorXd& x) {
        Configuration c = start;
        const double ratio = std::clamp(std::exp(options_.animalScaleStep * x[nHandles + nScales]),
                                        minScale / start.animalScale, maxScale / start.animalScale);
        c.animalScale = start.animalScale * ratio;
        for (int h = 0; h < static_cast<int>(c.animalHandles.size()); ++h)
            if (!pinned[h]) c.animalHandles[h] = centre + ratio * (start.animalHandles[h] - centre);
        for (std::size_t k = 0; k < free.size(); ++k)
            c.animalHandles[free[k]] += steps[free[k]] * Vec3(x[3 * k], x[3 * k + 1], x[3 * k + 2]);
        for (int s = 0; s < nScales; ++s)
            c.baseScales[s] = start.baseScales[s] * std::exp(options_.baseScaleStep * x[nHandles + s]);
        return c;
    };
    const int dimension = nHandles + nScales + 1;
    double sigma0 = 1.0;  // in units of each variable's step
    auto cma = std::make_unique<CmaEs>(Eigen::VectorXd::Zero(dimension), sigma0, options_.seed);
    int runStart = 0;  // the generation the current CMA-ES run began at
    result.restarts = 0;
    double startEnergy = pool_.evaluate({start}, options_.weights)[0];
    Eigen::VectorXd bestX = Eigen::VectorXd::Zero(dimension);
    double bestEnergy = startEnergy;
    result.history.clear();
    for (int g = 0; g < options_.maxGenerations; ++g) {
        checkCancel(cancel);
        const auto& xs = cma->ask();
        std::vector<Configuration> configs;
        configs.reserve(xs.size());
        for (const auto& x : xs) configs.push_back(toConfiguration(x));
        const std::vector<double> f = pool_.evaluate(configs, options_.weights);
        result.evaluations += static_cast<int>(f.size());
        for (double e : f) result.infeasibleEvaluations += !std::isfinite(e);
        cma->tell(f);
        if (cma->bestFitness() < bestEnergy) {
            bestEnergy = cma->bestFitness();
            bestX = cma->best();
        }
        result.history.push_back(bestEnergy);
        result.generations = g + 1;
        if (progress) progress({"refine", g + 1, options_.maxGenerations, bestEnergy});
        // Section 7.2: stop when the energy has not decreased by more than 10% over the
        // last 25 iterations (relative to its magnitude; energies can be negative).
        if (g - runStart >= options_.stallWindow) {
            const double then = result.history[g - options_.stallWindow];
            if (then - bestEnergy > options_.stallFraction * std::max(std::abs(then), 1e-9)) continue;
            if (g - runStart == options_.stallWindow && result.restarts < options_.refineRestarts) {
                // This run stalled in its first window: smaller steps from the best (header).
                sigma0 *= options_.restartStepFactor;
                cma = std::make_unique<CmaEs>(bestX, sigma0, options_.seed + static_cast<std::uint64_t>(++result.restarts));
                runStart = g + 1;
                continue;
            }
            break;
        }
    }
    return bestEnergy < startEnergy ? toConfiguration(bestX) : start;  // never worse than the start
}

OptimizerResult DesignOptimizer::run(const std::function<void(const OptimizerProgress&)>& progress,
                                     const std::atomic<bool>* cancel) {
    OptimizerResult r;
    r.search = searchCorrespondence(progress, cancel);
    if (r.search.best < 0)
        throw InputError(problem_.animal().name, "no feasible configuration: every correspondence and placement has infinite energy "
                                                 "(the animal's deformation is invalid everywhere; check its skeleton)");
    r.searched = r.search.bestNode().phi;
    for (const CorrespondenceNode& n : r.search.nodes) r.placementsTried += n.placement;
    r.evaluations += static_cast<int>(r.search.nodes.size());
    r.searchSeconds = r.search.seconds;
    r.searchedEnergy = pool_[0].evaluate(r.searched, options_.weights);
    checkCancel(cancel);
    auto t1 = std::chrono::steady_clock::now();
    r.refined = refine(r.searched, r, progress, cancel);
    r.refinedEnergy = pool_[0].evaluate(r.refined, options_.weights);
    r.refineSeconds = seconds(t1);
    return r;
}

}  // namespace zm
