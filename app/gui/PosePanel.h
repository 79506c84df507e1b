#pragma once
// Pose constraints in the Design dock (Section 9): the handles pinned by dragging them in
// the view (pose mode, Ctrl+Shift+H), each with its position; unpin one, clear all, and
// "Refine from this pose", which refines the result's configuration with the pinned
// handles held where they were dropped and merges (a new undoable result). The pins are
// part of the document (DesignSetup::pins): each change is one undoable step.
#include <QGroupBox>

class QAction;
class QLabel;
class QListWidget;
class QPushButton;
class QToolButton;

namespace zm::doc {
class ProjectDocument;
}

namespace zm::gui {

class PosePanel : public QGroupBox {
    Q_OBJECT
public:
    /// `poseMode` and `refine` are the window's actions (the panel's buttons trigger them).
    PosePanel(doc::ProjectDocument* document, QAction* poseMode, QAction* refine, QWidget* parent = nullptr);

    bool unpin(int handle);
    bool clearPins();
    QListWidget* list() const { return list_; }
    QLabel* status() const { return status_; }

private:
    void refresh();

    doc::ProjectDocument* doc_;
    QListWidget* list_;
    QPushButton* unpin_;
    QPushButton* clear_;
    QLabel* status_;
};

}  // namespace zm::gui
