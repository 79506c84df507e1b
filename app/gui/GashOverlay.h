#pragma once
// View ▸ Show Gash Curves: keeps the red gash curves (GashCurves.h) of the document's
// design result in the 3D scene. They are computed off the GUI thread after every new
// result (or undo/redo to one) while the toggle is on. A result without its design
// session (a reopened project) has no curves: the status says that a new Run design
// brings them back.
#include "gui/GashCurves.h"

#include <QObject>

#include <memory>

class QAction;

namespace zm::doc {
class PluginService;
class ProjectDocument;
}  // namespace zm::doc
namespace zm::render {
class ShapeScene;
}

namespace zm::gui {

class GashOverlay : public QObject {
    Q_OBJECT
public:
    GashOverlay(doc::ProjectDocument* document, render::ShapeScene* scene, std::shared_ptr<doc::PluginService> plugins,
                QAction* toggle, QObject* parent = nullptr);
    ~GashOverlay() override;

    bool isRunning() const { return running_; }
    /// The curves shown now (null when none).
    const GashCurves* curves() const { return curves_.get(); }
    /// Recomputes for the current result (called on result changes and when switched on).
    void update();

signals:
    /// Curves were computed (segments ≥ 0) or are unavailable (-1, with the reason).
    void curvesChanged(int segments, const QString& message);

private:
    doc::ProjectDocument* doc_;
    render::ShapeScene* scene_;
    std::shared_ptr<doc::PluginService> plugins_;
    QAction* toggle_;
    std::shared_ptr<const GashCurves> curves_;
    int generation_ = 0;
    bool running_ = false;
};

}  // namespace zm::gui
