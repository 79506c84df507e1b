#pragma once
// The studio's automatic annotation of an imported mesh, off the GUI thread: the engine's
// annotateShape (annotate/AutoAnnotate.h) with the same label references as
// `zoomorph annotate` (annotate/DefaultLabelReferences.h), on a copy of the shape, so the
// document's shape is untouched until the user accepts the suggestion
// (ProjectDocument::acceptSuggestion).
//
// It takes seconds (the SDF segmentation of a 14k-face horse ≈ 3 s, its skeleton ≈ 2 s):
// progress is reported per engine step and Cancel is honoured between steps — the GUI gets
// `finished(Cancelled)` at once and the worker's late result is dropped. An engine failure
// (an open sheet whose shape diameter is undefined, ...) becomes `finished(Failed)` with
// the message naming the file: nothing escapes the worker thread.
#include "document/AnnotationSuggestion.h"

#include <QFutureWatcher>
#include <QObject>

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace zm::doc {

struct AnnotationRequest {
    QString shapeId;   ///< the document's id of the shape (copied into the result)
    QString file;      ///< the mesh file, for messages
    zm::Shape shape;   ///< a copy of the shape as imported
    zm::ShapeRole role = zm::ShapeRole::Base;
    std::string category;  ///< for label transfer ("" = every labelled base)
    std::optional<zm::UpAxis> up;  ///< known up axis (unset: estimated)
    /// Keep the shape's segmentation (it came with one, e.g. a .seg sidecar) and only name
    /// and label it; false: segment it anew.
    bool keepSegmentation = false;
};

struct AnnotationResult {
    enum class Status { Ok, Failed, Cancelled };
    Status status = Status::Failed;
    QString shapeId;
    QString error;  ///< "FILE: problem"
    AnnotationSuggestion suggestion;
};

/// Runs the annotation synchronously (the job's worker; tests). Never throws. `cancel` may
/// be null; `progress` (percent, step) may be empty.
AnnotationResult runAnnotation(const AnnotationRequest& request, const std::atomic<bool>* cancel,
                               const std::function<void(int, const QString&)>& progress);

class AnnotationJob : public QObject {
    Q_OBJECT
public:
    explicit AnnotationJob(QObject* parent = nullptr);
    ~AnnotationJob() override;

    /// Starts the annotation; false when one is already running.
    bool start(AnnotationRequest request);
    void cancel();
    bool isRunning() const { return running_; }
    /// The shape being annotated ("" when none).
    QString shapeId() const { return running_ ? shapeId_ : QString(); }

signals:
    void started(const QString& shapeId);
    void progress(int percent, const QString& step);
    void finished(const zm::doc::AnnotationResult& result);

private:
    std::unique_ptr<QFutureWatcher<AnnotationResult>> watcher_;
    std::shared_ptr<std::atomic<bool>> cancel_;
    QString shapeId_;
    bool running_ = false;
};

}  // namespace zm::doc

Q_DECLARE_METATYPE(zm::doc::AnnotationResult)
