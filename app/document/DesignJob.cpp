#include "document/DesignJob.h"

#include "document/DesignRunAdapter.h"

#include "core/Error.h"
#include "pluginhost/PluginHost.h"

#include <QCoreApplication>
#include <QPromise>
#include <QtConcurrent>

#include <algorithm>
#include <chrono>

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
constexpr int kPrepare = 2, kSearch = 10, kRefine = 30, kDeform = 75, kMore = 78, kMerge = 80, kDone = 100;

/// The text of a refinement that starts from a given configuration.
QString refineStartText(const DesignJobRequest& request) {
    if (request.fromPose)
        return QCoreApplication::translate("zm::doc::DesignJob", "Refining from the pose (%n pinned handle(s))…", nullptr,
                                           static_cast<int>(request.pinnedHandles.size()));
    return tr("Refining from search node %1…").arg(request.startNode);
}

/// Percent and text of an engine progress report; -1: the bar stays where it is.
std::pair<int, QString> progressOf(const DesignProgress& p, const DesignJobRequest& request) {
    using Stage = DesignProgress::Stage;
    const QString animal = p.animal > 0 ? QStringLiteral(" (%1)").arg(QString::fromStdString(p.animalName)) : QString();
    const int steps = std::max(1, p.steps);
    switch (p.stage) {
        case Stage::Prepare: return {kPrepare, tr("Preparing the design problem (placement, proxies, deformation model)…")};
        case Stage::Search:
            if (p.steps == 0) return {kSearch, tr("Searching correspondences and placements…")};
            return {kSearch + (kRefine - kSearch) * std::min(p.step, steps) / steps,
                    tr("Searching%3: %1 of %2 candidates").arg(p.step).arg(p.steps).arg(animal)};
        case Stage::Refine:
            if (p.steps == 0) return {kRefine, refineStartText(request)};
            return {kRefine + (kDeform - kRefine) * p.step / steps,
                    tr("Refining%4: generation %1 of at most %2, E = %3")
                        .arg(p.step)
                        .arg(p.steps)
                        .arg(QString::number(p.bestEnergy, 'g', 5), animal)};
        case Stage::Evaluate: return {kRefine, tr("Evaluating the controlled configuration…")};
        case Stage::Deform: return {kDeform, tr("Deforming the full-resolution shapes…")};
        case Stage::NextAnimal:
            return {kMore, tr("Designing animal %1 of %2 (%3) against the deformed base…")
                               .arg(p.animal + 1)
                               .arg(p.animals)
                               .arg(QString::fromStdString(p.animalName))};
        case Stage::Merge:
            if (p.what == "start") return {kMerge, tr("Merging (removals, volumetric union, seam smoothing)…")};
            return {kMerge + static_cast<int>((kDone - 2 - kMerge) * std::clamp(p.fraction, 0.0, 1.0)),
                    tr("Merging: %1").arg(QString::fromStdString(p.what))};
        default: return {-1, QString()};
    }
}

template <typename SharedT>
void design(QPromise<DesignJobResult>& promise, std::shared_ptr<PluginService> plugins, std::shared_ptr<SharedT> shared,
            const DesignJobRequest& request) {
    DesignJobResult out;
    const auto t0 = std::chrono::steady_clock::now();
    auto onProgress = [&](const DesignProgress& p) {
        if (promise.isCanceled()) shared->control.cancel();
        if (p.stage == DesignProgress::Stage::Refine && p.steps > 0) {
            std::lock_guard h(shared->mutex);
            shared->history.push_back(p.bestEnergy);
        }
        const auto [percent, text] = progressOf(p, request);
        if (percent >= 0) promise.setProgressValueAndText(percent, text);
    };
    std::lock_guard lock(plugins->mutex());
    struct Release {  // sessions retired while this job held the plugins die under the lock
        PluginService* p;
        ~Release() { p->releaseRetired(); }
    } release{plugins.get()};
    try {
        const DesignOutcome outcome = runDesign(engineRequest(request), plugins->host(), shared->control, onProgress);
        std::shared_ptr<DesignResult> result = designResultFrom(outcome, request);
        auto session = std::make_shared<DesignSession>();
        session->problem = outcome.problem;
        session->search = outcome.search;
        session->configuration = outcome.configuration;
        session->startNode = outcome.report.startNode;
        session->weights = request.weights;
        for (const TermSetting& t : outcome.report.terms) session->terms.push_back(t.id);
        session->termParameters = request.termParameters;
        session->plugins = plugins;
        result->session = session;
        result->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        out.result = result;
        out.status = DesignJobResult::Status::Ok;
    } catch (const CancelledError&) {
        out.status = DesignJobResult::Status::Cancelled;
    } catch (const std::exception& e) {
        out.status = shared->control.cancelled() ? DesignJobResult::Status::Cancelled : DesignJobResult::Status::Failed;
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
        shared_->control.cancel();  // also wakes a paused worker so that it can run out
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
    shared_->control.setPaused(true);
    emit pausedChanged(true);
    return true;
}

bool DesignJob::resume() {
    if (!running_ || !paused_) return false;
    paused_ = false;
    shared_->control.setPaused(false);
    emit pausedChanged(false);
    return true;
}

bool DesignJob::isWaiting() const { return shared_->control.waiting(); }

long long DesignJob::steps() const { return shared_->control.steps(); }

bool DesignJob::start(DesignJobRequest request) {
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
    shared_->control.cancel();  // a paused worker wakes, sees the flag and stops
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
