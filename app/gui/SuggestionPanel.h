#pragma once
// The Labels dock's suggested annotation (issue 16): the engine's automatic annotation of
// the edited shape — segments with their suggested names, VDR labels and salience, the up
// axis with its confidence, the skeleton — shown as a table beside the shape's own labels,
// for the user to accept (one undo step, ProjectDocument::acceptSuggestion) or discard,
// and then edit in the segment table as usual.
//
// Import mesh starts it on a mesh without annotations; "Suggest" runs it again, as a base
// or an animal, for a category (label transfer from that category's labelled bases),
// keeping or replacing the segmentation. While it runs (seconds: SDF segmentation, the
// skeleton) a progress bar and Cancel are shown; a mesh the annotation cannot handle (an
// open sheet, ...) ends with `failed` carrying the message that names the file.
#include <QWidget>

#include <deque>
#include <memory>

class QCheckBox;
class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace zm::doc {
class AnnotationJob;
struct AnnotationRequest;
struct AnnotationResult;
class ProjectDocument;
}  // namespace zm::doc

namespace zm::gui {

class SuggestionPanel : public QWidget {
    Q_OBJECT
public:
    SuggestionPanel(doc::ProjectDocument* document, QWidget* parent = nullptr);
    ~SuggestionPanel() override;

    /// The shape whose suggestion is shown (the Labels dock's target).
    void setShapeId(const QString& id);
    QString shapeId() const { return shapeId_; }

    /// Starts the automatic annotation of shape `id` with the panel's role, category and
    /// segmentation choice (the shape's own role and category unless `useShapeDefaults`
    /// is false). False when a run is in progress or `id` names no shape.
    bool suggest(const QString& id, bool keepSegmentation = false, bool useShapeDefaults = true);
    /// Starts the annotation as requested (Import mesh: with the manifest's up axis); while
    /// another one runs it waits in a queue (several meshes imported at once). False when
    /// the request names no shape.
    bool start(doc::AnnotationRequest request);
    /// A run is in progress or waiting.
    bool isRunning() const;
    /// Cancels the run in progress (waiting ones follow).
    void cancel();

    QTableWidget* table() const { return table_; }
    QPushButton* acceptButton() const { return accept_; }
    QPushButton* discardButton() const { return discard_; }
    QPushButton* suggestButton() const { return suggest_; }
    QComboBox* roleBox() const { return role_; }
    QComboBox* categoryBox() const { return category_; }
    QLabel* summaryLabel() const { return summary_; }

signals:
    /// A suggestion arrived for shape `id`.
    void suggested(const QString& id);
    /// The annotation failed; `message` names the file and the problem.
    void failed(const QString& message);
    /// A run ended (suggested, failed or cancelled).
    void runFinished();

private:
    void finish(const doc::AnnotationResult& r);
    void refresh();

    doc::ProjectDocument* doc_;
    doc::AnnotationJob* job_;
    std::deque<std::shared_ptr<doc::AnnotationRequest>> waiting_;
    QString shapeId_;
    QComboBox* role_;
    QComboBox* category_;
    QCheckBox* keep_;
    QPushButton* suggest_;
    QProgressBar* progress_;
    QPushButton* cancel_;
    QLabel* summary_;
    QTableWidget* table_;
    QPushButton* accept_;
    QPushButton* discard_;
};

}  // namespace zm::gui
