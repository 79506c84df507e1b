#include "document/DesignJob.h"

#include "core/Error.h"
#include "energy/FullResolution.h"
#include "energy/DesignProblem.h"
#include "merge/Printability.h"
#include "merge/VolumetricMerge.h"
#include "optimize/DesignOptimizer.h"
#include "pluginhost/PluginHost.h"
#include "vdr/ZoneFunction.h"

#include <QCoreApplication>
#include <QPromise>
#include <QtConcurrent>

#include <chrono>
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

// Stage ranges of the progress bar (percent).
constexpr int kPrepare = 2, kSearch = 10, kRefine = 30, kDeform = 75, kMerge = 80, kDone = 100;

template <typename SharedT>
void design(QPromise<DesignJobResult>& promise, std::shared_ptr<PluginService> plugins, std::shared_ptr<SharedT> shared,
            const DesignRequest& request) {
    DesignJobResult out;
    const auto t0 = std::chrono::steady_clock::now();
    std::atomic<bool>* cancel = &shared->cancel;
    auto stage = [&](int percent, const QString& text) {
        if (promise.isCanceled()) cancel->store(true);
        promise.setProgressValueAndText(percent, text);
        if (cancel->load()) throw CancelledError();
    };
    std::lock_guard lock(plugins->mutex());
    try {
        stage(kPrepare, tr("Preparing the design problem (placement, proxies, deformation model)…"));
        ProblemOptions problemOptions;
        problemOptions.baseProxyFaces = problemOptions.animalProxyFaces = request.proxyFaces;
        problemOptions.deformerParameters["warm-start"] = 0;  // reproducible evaluations
        DesignProblem problem(request.base, request.animal, problemOptions);
        OptimizerOptions options;
        options.seed = request.seed;
        options.threads = request.threads;
        options.maxGenerations = request.generations;
        options.weights = request.weights;
        stage(kSearch, tr("Searching correspondences and placements…"));
        DesignOptimizer optimizer(problem, plugins->host(), options);
        const OptimizerResult opt = optimizer.run(
            [&](const OptimizerProgress& p) {
                if (p.stage == "refine") {
                    {
                        std::lock_guard h(shared->mutex);
                        shared->history.push_back(p.bestEnergy);
                    }
                    const int steps = std::max(1, p.steps);
                    stage(kRefine + (kDeform - kRefine) * p.step / steps,
                          tr("Refining: generation %1 of at most %2, E = %3")
                              .arg(p.step)
                              .arg(p.steps)
                              .arg(QString::number(p.bestEnergy, 'g', 5)));
                } else {
                    const int steps = std::max(1, p.steps);
                    stage(kSearch + (kRefine - kSearch) * std::min(p.step, steps) / steps,
                          tr("Searching: %1 of %2 candidates").arg(p.step).arg(p.steps));
                }
            },
            cancel);

        stage(kDeform, tr("Deforming the full-resolution shapes…"));
        const TriangleMesh animal = deformedFullAnimal(problem, plugins->host(), opt.refined);
        const Shape base = deformedFullBase(problem, opt.refined);

        stage(kMerge, tr("Merging (removals, volumetric union, seam smoothing)…"));
        MergeInputs in;
        in.base = base.mesh;
        in.baseFaceSegments = base.faceSegments;
        in.baseFaceLabels = faceLabels(base);
        in.animals = {animal};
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

        auto result = std::make_shared<DesignResult>();
        result->baseId = request.baseId;
        result->animalId = request.animalId;
        result->baseName = QString::fromStdString(request.base.name);
        result->animalName = QString::fromStdString(request.animal.name);
        result->mesh = std::move(merged.mesh);
        result->searchedEnergy = opt.searchedEnergy.total;
        result->refinedEnergy = opt.refinedEnergy.total;
        result->generations = opt.generations;
        result->evaluations = opt.evaluations;
        result->history = opt.history;
        result->configuration = QString::fromStdString(configurationToJson(opt.refined));
        result->seed = request.seed;
        result->voxelSize = merged.stats.voxelSize;
        for (const std::string& p : printability.problems()) result->problems << QString::fromStdString(p);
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

DesignJob::DesignJob(std::shared_ptr<PluginService> plugins, QObject* parent)
    : QObject(parent), plugins_(std::move(plugins)), shared_(std::make_shared<Shared>()) {
    qRegisterMetaType<DesignJobResult>();
}

DesignJob::~DesignJob() {
    // The worker owns copies of everything it uses; stop it early and let it run out.
    if (watcher_) {
        watcher_->disconnect(this);
        shared_->cancel = true;
        QFutureWatcher<DesignJobResult>* old = watcher_.release();
        if (old->isFinished()) delete old;
        else connect(old, &QFutureWatcher<DesignJobResult>::finished, old, &QObject::deleteLater);
    }
}

std::vector<double> DesignJob::history() const {
    std::lock_guard lock(shared_->mutex);
    return shared_->history;
}

bool DesignJob::start(DesignRequest request) {
    if (running_) return false;
    running_ = true;
    shared_ = std::make_shared<Shared>();  // a cancelled run keeps its own flag
    watcher_ = std::make_unique<QFutureWatcher<DesignJobResult>>();
    QFutureWatcher<DesignJobResult>* w = watcher_.get();
    connect(w, &QFutureWatcher<DesignJobResult>::progressValueChanged, this,
            [this, w](int v) { emit progress(v, w->progressText()); });
    connect(w, &QFutureWatcher<DesignJobResult>::finished, this, [this, w] {
        if (w != watcher_.get()) return;
        running_ = false;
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
