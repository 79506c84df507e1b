#include "document/AnnotationJob.h"

#include "annotate/AutoAnnotate.h"
#include "annotate/DefaultLabelReferences.h"
#include "core/Error.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QPromise>
#include <QtConcurrent>

#include <chrono>

namespace zm::doc {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("zm::doc::AnnotationJob", text); }

/// The engine's step names as the progress text shows them.
QString stepText(const std::string& step) {
    if (step == "skeleton") return tr("Finding the skeleton (mean curvature flow)…");
    if (step == "upright") return tr("Estimating the upright…");
    if (step == "segmentation") return tr("Segmenting (shape diameter function)…");
    if (step == "names") return tr("Naming the segments, suggesting labels and salience…");
    if (step == "weights") return tr("Computing the skinning weights (bone heat)…");
    return tr("Done");
}
}  // namespace

AnnotationResult runAnnotation(const AnnotationRequest& request, const std::atomic<bool>* cancel,
                               const std::function<void(int, const QString&)>& progress) {
    AnnotationResult result;
    result.shapeId = request.shapeId;
    const QString file = request.file.isEmpty() ? QString::fromStdString(request.shape.name) : request.file;
    const auto t0 = std::chrono::steady_clock::now();
    try {
        zm::Shape shape = request.shape;
        if (!request.keepSegmentation || !shape.segmented()) shape.faceSegments.clear();
        shape.annotations.category = request.category;
        AnnotateOptions o;
        o.role = request.role;
        o.up = request.up;
        o.segment = !request.keepSegmentation || !request.shape.segmented();
        o.cancel = cancel;
        if (progress)
            o.progress = [&progress](const std::string& step, double fraction) {
                progress(static_cast<int>(fraction * 100.0 + 0.5), stepText(step));
            };
        const std::vector<zm::Shape> references = defaultLabelReferences(request.category);
        o.labelReferences = shapePointers(references);
        const AnnotateReport r = annotateShape(shape, o);
        AnnotationSuggestion& s = result.suggestion;
        s.faceSegments = std::move(shape.faceSegments);
        s.annotations = std::move(shape.annotations);
        s.upEstimated = r.upEstimated;
        s.upConfidence = r.upEstimated ? r.upright.confidence : 1.0;
        s.namingMethod = QString::fromStdString(r.namingMethod);
        s.labelReferences = r.labels.references;
        for (const std::string& n : r.salientSuggested) s.salient << QString::fromStdString(n);
        s.rigged = r.rigged;
        s.salientByMeshSaliency = r.salientByMeshSaliency;
        s.saliency = r.segmentSaliency;
        if (!r.rigMessage.empty()) s.messages << QString::fromStdString(r.rigMessage);
        for (const std::string& m : r.messages) s.messages << QString::fromStdString(m);
        result.status = AnnotationResult::Status::Ok;
    } catch (const CancelledError&) {
        result.status = AnnotationResult::Status::Cancelled;
    } catch (const Error& e) {
        // Engine errors name the shape; the user knows the file.
        result.error = tr("%1: %2").arg(QFileInfo(file).fileName(),
                                        QString::fromStdString(e.problem().empty() ? e.what() : e.problem()));
    } catch (const std::exception& e) {
        result.error = tr("%1: the automatic annotation failed (%2)").arg(QFileInfo(file).fileName(), QString::fromUtf8(e.what()));
    } catch (...) {
        result.error = tr("%1: the automatic annotation failed (unknown error)").arg(QFileInfo(file).fileName());
    }
    result.suggestion.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
}

AnnotationJob::AnnotationJob(QObject* parent) : QObject(parent) { qRegisterMetaType<AnnotationResult>(); }

AnnotationJob::~AnnotationJob() {
    // The worker owns copies of what it uses; a running one is told to stop and finishes on its own.
    if (cancel_) cancel_->store(true);
    if (watcher_) watcher_->disconnect(this);
}

bool AnnotationJob::start(AnnotationRequest request) {
    if (running_) return false;
    running_ = true;
    shapeId_ = request.shapeId;
    cancel_ = std::make_shared<std::atomic<bool>>(false);
    watcher_ = std::make_unique<QFutureWatcher<AnnotationResult>>();
    QFutureWatcher<AnnotationResult>* w = watcher_.get();
    connect(w, &QFutureWatcher<AnnotationResult>::progressValueChanged, this,
            [this, w](int v) { emit progress(v, w->progressText()); });
    connect(w, &QFutureWatcher<AnnotationResult>::finished, this, [this, w] {
        if (w != watcher_.get() || !running_) return;  // a cancelled run finishing late
        running_ = false;
        AnnotationResult r;
        r.shapeId = shapeId_;
        if (w->future().resultCount() > 0) r = w->future().result();
        else r.status = AnnotationResult::Status::Cancelled;
        emit finished(r);
    });
    auto cancel = cancel_;
    w->setFuture(QtConcurrent::run(
        [cancel](QPromise<AnnotationResult>& promise, const AnnotationRequest& req) {
            promise.setProgressRange(0, 100);
            promise.addResult(runAnnotation(req, cancel.get(), [&promise](int percent, const QString& step) {
                promise.setProgressValueAndText(percent, step);
            }));
        },
        std::move(request)));
    emit started(shapeId_);
    return true;
}

void AnnotationJob::cancel() {
    if (!running_) return;
    cancel_->store(true);
    running_ = false;
    AnnotationResult r;
    r.shapeId = shapeId_;
    r.status = AnnotationResult::Status::Cancelled;
    emit finished(r);
}

}  // namespace zm::doc
