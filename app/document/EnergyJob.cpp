#include "document/EnergyJob.h"

#include "document/DesignTerms.h"

#include "energy/DesignProblem.h"
#include "pluginhost/PluginHost.h"

#include <QCoreApplication>
#include <QPromise>
#include <QtConcurrent>

#include <chrono>

namespace zm::doc {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("zm::doc::EnergyJob", text); }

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

void evaluate(QPromise<EnergyResult>& promise, std::shared_ptr<PluginService> plugins, const EnergyRequest& request) {
    EnergyResult result;
    const auto t0 = std::chrono::steady_clock::now();
    auto stage = [&](int percent, const QString& text) {
        promise.setProgressValueAndText(percent, text);
        return !promise.isCanceled();
    };
    std::lock_guard lock(plugins->mutex());
    struct Release {  // objects retired while this job held the plugins die under the lock
        PluginService* p;
        ~Release() { p->releaseRetired(); }
    } release{plugins.get()};
    try {
        if (!stage(5, tr("Preparing the design problem (placement, proxies, deformation model)…"))) return;
        ProblemOptions options;
        options.baseProxyFaces = options.animalProxyFaces = request.proxyFaces;
        DesignProblem problem(request.base, request.animal, options);
        if (!stage(55, tr("Binding the deformer and the energy terms…"))) return;
        EnergyEvaluator evaluator(problem, plugins->host(), request.terms, request.termParameters);
        if (!stage(70, tr("Evaluating the energy terms…"))) return;
        const Configuration phi = evaluator.restConfiguration();
        result.breakdown = evaluator.evaluate(phi, request.weights);
        auto placed = std::make_shared<TriangleMesh>();
        placed->vertices = evaluator.deformedAnimal();
        placed->faces = problem.animalProxy().mesh.faces;
        if (placed->vertexCount() == problem.animalProxy().mesh.vertexCount()) {
            result.placedAnimal = placed;
            if (evaluator.animalZones().size() == placed->vertices.size()) result.animalZones = evaluator.animalZones();
        }
        result.status = EnergyResult::Status::Ok;
    } catch (const std::exception& e) {
        result.status = EnergyResult::Status::Failed;
        result.error = QString::fromUtf8(e.what());
    } catch (...) {
        result.status = EnergyResult::Status::Failed;
        result.error = tr("unknown error");
    }
    result.pluginProblems = problemLines(plugins->host());
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    promise.setProgressValueAndText(100, tr("Done"));
    promise.addResult(result);
}
}  // namespace

// ---- PluginService

PluginService::PluginService(const QStringList& extraFolders) : host_(std::make_unique<PluginHost>()) {
    std::vector<std::string> paths = PluginHost::defaultSearchPaths(PluginHost::executableDir());
    for (const QString& f : extraFolders) paths.push_back(f.toStdString());
    host_->loadFrom(paths);
    setDesignTerms(designTermsOf(*host_));  // the Design dock's term controls come from these
}

PluginService::~PluginService() {
    std::lock_guard lock(mutex_);
    releaseRetired();  // before the host they refer to
}

void PluginService::retire(std::shared_ptr<void> object) {
    std::unique_lock lock(mutex_, std::try_to_lock);
    if (lock.owns_lock()) {
        object.reset();  // nobody uses the plugins: destroy it now
        releaseRetired();
        return;
    }
    if (!object) return;
    // A job holds the plugins: its worker destroys the object when it is done.
    std::lock_guard r(retiredMutex_);
    retired_.push_back(std::move(object));
}

void PluginService::releaseRetired() {
    std::vector<std::shared_ptr<void>> doomed;
    {
        std::lock_guard r(retiredMutex_);
        doomed.swap(retired_);
    }
    doomed.clear();
}

int PluginService::retiredCount() const {
    std::lock_guard r(retiredMutex_);
    return static_cast<int>(retired_.size());
}

QStringList PluginService::describe() {
    std::lock_guard lock(mutex_);
    QStringList out;
    for (const PluginRecord& r : host_->plugins()) {
        QString line = QStringLiteral("%1 %2: %3")
                           .arg(QString::fromStdString(r.manifest.id), QString::fromStdString(r.manifest.version),
                                QString::fromStdString(toString(r.status)));
        if (!r.message.empty()) line += QStringLiteral(" (") + QString::fromStdString(r.message) + QLatin1Char(')');
        out << line;
    }
    return out;
}

QStringList PluginService::problems() {
    std::lock_guard lock(mutex_);
    return problemLines(*host_);
}

// ---- EnergyJob

EnergyJob::EnergyJob(std::shared_ptr<PluginService> plugins, QObject* parent)
    : QObject(parent), plugins_(std::move(plugins)) {
    qRegisterMetaType<EnergyResult>();
}

EnergyJob::~EnergyJob() {
    // The worker owns copies of everything it uses; it may finish on its own.
    if (watcher_) watcher_->disconnect(this);
}

bool EnergyJob::start(EnergyRequest request) {
    if (running_) return false;
    running_ = true;
    watcher_ = std::make_unique<QFutureWatcher<EnergyResult>>();
    QFutureWatcher<EnergyResult>* w = watcher_.get();
    connect(w, &QFutureWatcher<EnergyResult>::progressValueChanged, this,
            [this, w](int v) { emit progress(v, w->progressText()); });
    connect(w, &QFutureWatcher<EnergyResult>::finished, this, [this, w] {
        if (w != watcher_.get()) return;  // a cancelled run finishing late
        running_ = false;
        EnergyResult r;
        if (w->future().resultCount() > 0) r = w->future().result();
        else r.status = EnergyResult::Status::Cancelled;
        emit finished(r);
    });
    w->setFuture(QtConcurrent::run(evaluate, plugins_, std::move(request)));
    emit started();
    return true;
}

void EnergyJob::cancel() {
    if (!running_) return;
    running_ = false;
    watcher_->future().cancel();
    // Let the worker run out in the background; its result is dropped.
    QFutureWatcher<EnergyResult>* old = watcher_.release();
    old->disconnect(this);
    connect(old, &QFutureWatcher<EnergyResult>::finished, old, &QObject::deleteLater);
    if (old->isFinished()) old->deleteLater();
    EnergyResult r;
    r.status = EnergyResult::Status::Cancelled;
    emit finished(r);
}

}  // namespace zm::doc
