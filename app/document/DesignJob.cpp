#include "document/DesignJob.h"

#include "core/Error.h"
#include "energy/FullResolution.h"
#include "energy/DesignProblem.h"
#include "merge/Printability.h"
#include "merge/VolumetricMerge.h"
#include "quality/DesignQuality.h"
#include "optimize/DesignOptimizer.h"
#include "pluginhost/PluginHost.h"
#include "vdr/ZoneFunction.h"

#include <QCoreApplication>
#include <QPromise>
#include <QtConcurrent>

#include <chrono>
#include <algorithm>
#include <cmath>

namespace zm::doc {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("zm::doc::DesignJob", text); }

QStringList problemLines(const PluginHost& host) {
    QStringList out;
    for (const PluginRecord& r : host.plugins()) {
        if (r.status == PluginRecord::Status::Loaded) continue;
        out << QStringLiteral("%1 %2: %3")
                   .arg(QString::fromStdString(toString(r.status)), QString::fromStdString(r.manifest.path),
                        QString::fromStdString(r.message));
    }
    return out;
}

QString segmentName(const Shape& shape, int id) {
    const auto it = shape.annotations.segments.find(id);
    if (it != shape.annotations.segments.end() && !it->second.name.empty()) return QString::fromStdString(it->second.name);
    return QString::number(id);
}

QStringList removalLines(const DesignProblem& problem, const MergeStats& stats, const std::vector<int>& userRemoved) {
    QStringList out;
    for (int b : userRemoved) out << tr("base segment %1: removed by the user").arg(segmentName(problem.base(), b));
    for (const RemovalDecision& d : stats.removals) {
        const QString name = segmentName(problem.base(), d.baseSegment);
        if (d.removed) {
            out << tr("base segment %1: removed automatically (covered by animal segment %2, no gash, neighbours overlapped)")
                       .arg(name, segmentName(problem.animal(), d.animalSegment));
            continue;
        }
        QStringList why;
        if (d.animalSegment < 0) why << tr("no corresponding animal segment");
        if (d.revealsGash) why << tr("removing it would reveal a gash (%1 voxels)").arg(d.gashVoxels);
        if (!d.adjacentNotOverlapped.empty()) {
            QStringList adj;
            for (int a : d.adjacentNotOverlapped) adj << segmentName(problem.base(), a);
            why << tr("adjacent segments not overlapped: %1").arg(adj.join(QStringLiteral(", ")));
        }
        out << tr("base segment %1: kept (%2)").arg(name, why.isEmpty() ? tr("conditions not met") : why.join(QStringLiteral("; ")));
    }
    return out;
}

// Stage ranges of the progress bar (percent).
constexpr int kPrepare = 2, kSearch = 10, kRefine = 30, kDeform = 75, kMore = 78, kMerge = 80, kDone = 100;

/// φ with the pins: the pinned handles at their positions and listed in pinnedHandles.
Configuration withPins(Configuration phi, const std::map<int, Vec3>& pins) {
    for (const auto& [h, position] : pins) {
        phi.animalHandles[static_cast<std::size_t>(h)] = position;
        if (std::find(phi.pinnedHandles.begin(), phi.pinnedHandles.end(), h) == phi.pinnedHandles.end())
            phi.pinnedHandles.push_back(h);
    }
    return phi;
}

void checkPins(const std::map<int, Vec3>& pins, int handles, const std::string& animal) {
    for (const auto& [h, position] : pins)
        if (h < 0 || h >= handles)
            throw UsageError("", "a pinned handle (" + std::to_string(h) + ") does not exist: the animal '" + animal + "' has " +
                                     std::to_string(handles) + " handles");
}

AnimalReport reportOf(const DesignProblem& problem, const QString& id, const Configuration& phi, double searched,
                      double refined, int generations) {
    AnimalReport a;
    a.id = id;
    a.name = QString::fromStdString(problem.animal().name);
    a.searchedEnergy = searched;
    a.refinedEnergy = refined;
    a.generations = generations;
    a.correspondence = DesignSession::pairsText(problem, phi.correspondence);
    a.configuration = QString::fromStdString(configurationToJson(phi));
    return a;
}

template <typename SharedT>
void design(QPromise<DesignJobResult>& promise, std::shared_ptr<PluginService> plugins, std::shared_ptr<SharedT> shared,
            const DesignRequest& request) {
    DesignJobResult out;
    const auto t0 = std::chrono::steady_clock::now();
    std::atomic<bool>* cancel = &shared->cancel;
    auto stage = [&](int percent, const QString& text) {
        if (promise.isCanceled()) cancel->store(true);
        promise.setProgressValueAndText(percent, text);
        shared->checkpoint();  // waits here while paused
        if (cancel->load()) throw CancelledError();
    };
    std::lock_guard lock(plugins->mutex());
    struct Release {  // sessions retired while this job held the plugins die under the lock
        PluginService* p;
        ~Release() { p->releaseRetired(); }
    } release{plugins.get()};
    try {
        std::shared_ptr<const DesignProblem> problem;
        std::shared_ptr<const CorrespondenceSearchResult> search;
        Configuration refined;
        double searchedEnergy = 0, refinedEnergy = 0;
        int generations = 0, evaluations = 0, startNode = -1;
        std::vector<double> history;
        QString origin;
        OptimizerOptions options;
        options.seed = request.seed;
        options.threads = request.threads;
        options.maxGenerations = request.generations;
        options.weights = request.weights;
        options.pinnedHandles = request.pinnedHandles;
        QString animalText;  // "horse" / "cat" in the progress texts of several animals
        auto onProgress = [&](const OptimizerProgress& p) {
            if (p.stage == "refine") {
                {
                    std::lock_guard h(shared->mutex);
                    shared->history.push_back(p.bestEnergy);
                }
                const int steps = std::max(1, p.steps);
                stage(kRefine + (kDeform - kRefine) * p.step / steps,
                      tr("Refining%4: generation %1 of at most %2, E = %3")
                          .arg(p.step)
                          .arg(p.steps)
                          .arg(QString::number(p.bestEnergy, 'g', 5), animalText));
            } else {
                const int steps = std::max(1, p.steps);
                stage(kSearch + (kRefine - kSearch) * std::min(p.step, steps) / steps,
                      tr("Searching%3: %1 of %2 candidates").arg(p.step).arg(p.steps).arg(animalText));
            }
        };
        if (request.session) {
            // Continue from an earlier run: same problem, same cached search.
            problem = request.session->problem;
            search = request.session->search;
            if (!problem || !search) throw UsageError("the design session has no problem or search");
            const double dm = search->deformationNormalizer;
            if (request.mergeOnly) {
                origin = QStringLiteral("control");
                stage(kRefine, tr("Evaluating the controlled configuration…"));
                refined = *request.mergeOnly;
                startNode = request.session->startNode;
                EnergyEvaluator evaluator(*problem, plugins->host());
                if (dm > 0) evaluator.setDeformationNormalizer(dm);
                searchedEnergy = evaluator.evaluate(request.session->configuration, request.weights).total;
                refinedEnergy = evaluator.evaluate(refined, request.weights).total;
                evaluations = 2;
            } else {
                Configuration start;
                if (request.fromPose) {
                    // "Refine from this pose": the result's configuration with the pins moved.
                    origin = QStringLiteral("pose");
                    startNode = request.session->startNode;
                    checkPins(request.pinnedHandles, static_cast<int>(request.session->configuration.animalHandles.size()),
                              problem->animal().name);
                    start = withPins(request.session->configuration, request.pinnedHandles);
                    stage(kRefine, QCoreApplication::translate("zm::doc::DesignJob", "Refining from the pose (%n pinned handle(s))…",
                                                              nullptr, static_cast<int>(request.pinnedHandles.size())));
                } else {
                    origin = QStringLiteral("refine");
                    startNode = request.startNode;
                    if (startNode < 0 || startNode >= static_cast<int>(search->nodes.size()))
                        throw UsageError("no such node of the cached search");
                    start = search->nodes[startNode].phi;
                    if (!request.pinnedHandles.empty()) {
                        checkPins(request.pinnedHandles, static_cast<int>(start.animalHandles.size()), problem->animal().name);
                        start = withPins(std::move(start), request.pinnedHandles);
                    }
                    stage(kRefine, tr("Refining from search node %1…").arg(startNode));
                }
                DesignOptimizer optimizer(*problem, plugins->host(), options);
                if (dm > 0) optimizer.pool().setDeformationNormalizer(dm);
                OptimizerResult opt;
                searchedEnergy = optimizer.pool()[0].evaluate(start, request.weights).total;
                refined = optimizer.refine(start, opt, onProgress, cancel);
                refinedEnergy = optimizer.pool()[0].evaluate(refined, request.weights).total;
                generations = opt.generations;
                evaluations = opt.evaluations;
                history = opt.history;
            }
        } else {
            stage(kPrepare, tr("Preparing the design problem (placement, proxies, deformation model)…"));
            ProblemOptions problemOptions;
            problemOptions.baseProxyFaces = problemOptions.animalProxyFaces = request.proxyFaces;
            problemOptions.deformerParameters["warm-start"] = 0;  // reproducible evaluations
            problem = std::make_shared<const DesignProblem>(request.base, request.animal, problemOptions);
            stage(kSearch, tr("Searching correspondences and placements…"));
            DesignOptimizer optimizer(*problem, plugins->host(), options);
            if (!request.pinnedHandles.empty())
                checkPins(request.pinnedHandles, optimizer.pool()[0].handleCount(), problem->animal().name);
            OptimizerResult opt = optimizer.run(onProgress, cancel);
            refined = opt.refined;
            searchedEnergy = opt.searchedEnergy.total;
            refinedEnergy = opt.refinedEnergy.total;
            generations = opt.generations;
            evaluations = opt.evaluations;
            history = opt.history;
            startNode = opt.search.best;
            search = std::make_shared<const CorrespondenceSearchResult>(std::move(opt.search));
        }

        stage(kDeform, tr("Deforming the full-resolution shapes…"));
        const TriangleMesh animal = deformedFullAnimal(*problem, plugins->host(), refined);
        const Shape base = deformedFullBase(*problem, refined);

        MergeInputs in;
        in.base = base.mesh;
        in.baseFaceSegments = base.faceSegments;
        in.baseFaceLabels = faceLabels(base);
        in.animals = {animal};
        in.removeBaseSegments = request.removeBaseSegments;
        in.automaticRemovals = request.automaticRemovals;
        std::vector<std::pair<int, int>> pairs = refined.correspondence;
        if (pairs.empty() && startNode >= 0 && startNode < static_cast<int>(search->nodes.size()))
            pairs = search->nodes[startNode].pairs;
        in.animalFaceSegments = {problem->animal().faceSegments};
        in.correspondences = {pairs};

        auto result = std::make_shared<DesignResult>();
        const QString firstId = request.animalId;
        result->animals.push_back(reportOf(*problem, firstId, refined, searchedEnergy, refinedEnergy, generations));
        if (!request.mergeOnly)  // a controlled configuration is merged as it is: no pins held
            for (const auto& [h, position] : request.pinnedHandles) result->pins.emplace_back(h, position);

        // Several animals (Fig. 19a): each later one against the base the earlier ones left.
        std::vector<std::vector<std::uint8_t>> salience = {faceSalience(problem->animal())};
        std::vector<int> taken;
        for (const auto& [a, b] : pairs) taken.push_back(b);
        for (std::size_t k = 0; k < request.moreAnimals.size(); ++k) {
            const DesignAnimal& extra = request.moreAnimals[k];
            animalText = QStringLiteral(" (%1)").arg(QString::fromStdString(extra.shape.name));
            stage(kMore, tr("Designing animal %1 of %2 (%3) against the deformed base…")
                             .arg(k + 2)
                             .arg(request.moreAnimals.size() + 1)
                             .arg(QString::fromStdString(extra.shape.name)));
            DesignProblem next(base, extra.shape, problem->options());
            OptimizerOptions o = options;
            o.freezeBaseScales = true;
            o.excludedBaseSegments = taken;
            o.pinnedHandles.clear();  // the pins belong to the first animal
            DesignOptimizer nextOptimizer(next, plugins->host(), o);
            const OptimizerResult r = nextOptimizer.run(onProgress, cancel);
            in.animals.push_back(deformedFullAnimal(next, plugins->host(), r.refined));
            in.animalFaceSegments.push_back(next.animal().faceSegments);
            salience.push_back(faceSalience(next.animal()));
            in.correspondences.push_back(r.refined.correspondence);
            for (const auto& [a, b] : r.refined.correspondence) taken.push_back(b);
            result->animals.push_back(reportOf(next, extra.id, r.refined, r.searchedEnergy.total, r.refinedEnergy.total,
                                               r.generations));
            evaluations += r.evaluations;
        }
        if (!in.automaticRemovals) {
            in.animalFaceSegments.clear();
            in.correspondences.clear();
        }

        stage(kMerge, tr("Merging (removals, volumetric union, seam smoothing)…"));
        MergeOptions mergeOptions;
        mergeOptions.voxelSize = request.voxelSize;
        MergeResult merged = mergeVolumetric(
            in, mergeOptions,
            [&](double f, const std::string& what) {
                stage(kMerge + static_cast<int>((kDone - 2 - kMerge) * std::clamp(f, 0.0, 1.0)),
                      tr("Merging: %1").arg(QString::fromStdString(what)));
            },
            cancel);
        removeSmallComponents(merged.mesh, 0.005);
        const PrintabilityReport printability = printabilityReport(merged.mesh);
        const DesignQuality quality =
            measureDesignQuality(merged.mesh, qualityInputs(in, merged.stats, std::move(salience), base.annotations.up));

        result->baseId = request.baseId;
        result->animalId = request.animalId;
        result->baseName = QString::fromStdString(problem->base().name);
        result->animalName = QString::fromStdString(request.session ? problem->animal().name : request.animal.name);
        result->mesh = std::move(merged.mesh);
        result->searchedEnergy = searchedEnergy;
        result->refinedEnergy = refinedEnergy;
        result->generations = generations;
        result->evaluations = evaluations;
        result->history = history;
        result->configuration = QString::fromStdString(configurationToJson(refined));
        result->seed = request.seed;
        result->voxelSize = merged.stats.voxelSize;
        result->origin = origin;
        for (const std::string& p : printability.problems()) result->problems << QString::fromStdString(p);
        result->removals = removalLines(*problem, merged.stats, request.removeBaseSegments);
        result->quality = QString::fromStdString(qualitySummary(quality));
        auto session = std::make_shared<DesignSession>();
        session->problem = problem;
        session->search = search;
        session->configuration = refined;
        session->startNode = startNode;
        session->weights = request.weights;
        session->plugins = plugins;
        result->session = session;
        result->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        out.result = result;
        out.status = DesignJobResult::Status::Ok;
    } catch (const CancelledError&) {
        out.status = DesignJobResult::Status::Cancelled;
    } catch (const std::exception& e) {
        out.status = cancel->load() ? DesignJobResult::Status::Cancelled : DesignJobResult::Status::Failed;
        out.error = QString::fromUtf8(e.what());
    } catch (...) {
        out.status = DesignJobResult::Status::Failed;
        out.error = tr("unknown error");
    }
    out.pluginProblems = problemLines(plugins->host());
    promise.setProgressValueAndText(kDone, tr("Done"));
    promise.addResult(out);
}
}  // namespace

void DesignJob::Shared::checkpoint() {
    std::unique_lock l(mutex);
    ++steps;
    if (!pause || cancel.load()) return;
    waiting = true;
    wake.wait(l, [this] { return !pause || cancel.load(); });
    waiting = false;
}

void DesignJob::Shared::setPaused(bool on) {
    {
        std::lock_guard l(mutex);
        pause = on;
    }
    wake.notify_all();
}

DesignJob::DesignJob(std::shared_ptr<PluginService> plugins, QObject* parent)
    : QObject(parent), plugins_(std::move(plugins)), shared_(std::make_shared<Shared>()) {
    qRegisterMetaType<DesignJobResult>();
}

DesignJob::~DesignJob() {
    // The worker owns copies of everything it uses; stop it early and let it run out.
    if (watcher_) {
        watcher_->disconnect(this);
        shared_->cancel = true;
        shared_->setPaused(false);  // wakes a paused worker so that it can run out
        QFutureWatcher<DesignJobResult>* old = watcher_.release();
        if (old->isFinished()) delete old;
        else connect(old, &QFutureWatcher<DesignJobResult>::finished, old, &QObject::deleteLater);
    }
}

std::vector<double> DesignJob::history() const {
    std::lock_guard lock(shared_->mutex);
    return shared_->history;
}

bool DesignJob::pause() {
    if (!running_ || paused_) return false;
    paused_ = true;
    shared_->setPaused(true);
    emit pausedChanged(true);
    return true;
}

bool DesignJob::resume() {
    if (!running_ || !paused_) return false;
    paused_ = false;
    shared_->setPaused(false);
    emit pausedChanged(false);
    return true;
}

bool DesignJob::isWaiting() const {
    std::lock_guard lock(shared_->mutex);
    return shared_->waiting;
}

long long DesignJob::steps() const {
    std::lock_guard lock(shared_->mutex);
    return shared_->steps;
}

bool DesignJob::start(DesignRequest request) {
    if (running_) return false;
    running_ = true;
    paused_ = false;
    shared_ = std::make_shared<Shared>();  // a cancelled run keeps its own flag
    watcher_ = std::make_unique<QFutureWatcher<DesignJobResult>>();
    QFutureWatcher<DesignJobResult>* w = watcher_.get();
    connect(w, &QFutureWatcher<DesignJobResult>::progressValueChanged, this,
            [this, w](int v) { emit progress(v, w->progressText()); });
    connect(w, &QFutureWatcher<DesignJobResult>::finished, this, [this, w] {
        if (w != watcher_.get()) return;
        running_ = false;
        paused_ = false;
        DesignJobResult r;
        if (w->future().resultCount() > 0) r = w->future().result();
        else r.status = DesignJobResult::Status::Cancelled;
        emit finished(r);
    });
    w->setFuture(QtConcurrent::run(design<Shared>, plugins_, shared_, std::move(request)));
    emit started();
    return true;
}

void DesignJob::cancel() {
    if (!running_) return;
    running_ = false;
    shared_->cancel = true;
    shared_->setPaused(false);  // a paused worker wakes, sees the flag and stops
    const bool wasPaused = paused_;
    paused_ = false;
    if (wasPaused) emit pausedChanged(false);
    watcher_->future().cancel();
    QFutureWatcher<DesignJobResult>* old = watcher_.release();
    old->disconnect(this);
    connect(old, &QFutureWatcher<DesignJobResult>::finished, old, &QObject::deleteLater);
    if (old->isFinished()) old->deleteLater();
    DesignJobResult r;
    r.status = DesignJobResult::Status::Cancelled;
    emit finished(r);
}

}  // namespace zm::doc
