#pragma once
// Keeps the 3D scene in step with the document: the base and the animal in their slots,
// recoloured after label edits and painting; turns viewport picks into segment selection
// and brush strokes into PaintFaces commands (one undo step per stroke).
// Pose mode (Section 9): the design result's animal handles drawn over it
// (render::HandleOverlay); dragging one (render::HandleDragger) pins it where it is
// dropped, as one undoable "Pin handle" step of the document's design set-up.
#include "render/SceneTypes.h"

#include <QObject>
#include <QSet>

#include <memory>

namespace zm::doc {
class ProjectDocument;
struct EnergyResult;
}  // namespace zm::doc
namespace zm {
struct TriangleMesh;
}
namespace zm::render {
class HandleDragger;
class HandleOverlay;
class ShapeScene;
class Viewport;
}  // namespace zm::render

namespace zm::gui {

class LabelsDock;

class SceneController : public QObject {
    Q_OBJECT
public:
    SceneController(doc::ProjectDocument* document, render::ShapeScene* scene, render::Viewport* viewport,
                    LabelsDock* labels, QObject* parent = nullptr);
    ~SceneController() override;

    /// Faces of `slot`'s shape within the brush radius of a picked point (scene coordinates).
    QVector<int> facesUnderBrush(const render::PickResult& pick, double radiusFraction) const;

    /// Shows an evaluation's placement (the animal on the base, intrusions magenta). Any later
    /// change of the base, the animal or their labels clears it (it would be stale).
    void showEvaluation(const doc::EnergyResult& result);
    void clearEvaluation();
    /// Shows the document's design result (or removes it from the view).
    void showResult();
    /// Shows a base-shape control preview (deformed base + animal proxies, base frame) in
    /// the result's place, without moving the camera; nullptr: the document's result again.
    void showControlPreview(const zm::TriangleMesh* mesh);
    bool previewShown() const { return preview_; }

    /// Pose mode: shows the result's handles and lets the mouse drag them (false without
    /// a result to pose; the mode then waits for one).
    void setPoseMode(bool on);
    bool poseMode() const { return poseMode_; }
    render::HandleOverlay* handleOverlay() const { return handles_.get(); }
    /// Null without OpenGL.
    render::HandleDragger* handleDragger() const { return dragger_; }
    /// Pins `handle` at `position` (base frame) as one undoable step.
    bool pinHandle(int handle, const std::array<double, 3>& position);

signals:
    void placementChanged(bool available);
    void resultChanged(bool available);
    /// The handles shown in pose mode changed (count 0: none shown).
    void poseHandlesChanged(int count);

private:
    void showSlot(int slot);
    QString idOf(int slot) const;
    void brushAt(const render::PickResult& pick);
    void updateHandles();
    void brushSalience(const QString& id, const QVector<int>& faces, bool salient);

    doc::ProjectDocument* doc_;
    render::ShapeScene* scene_;
    render::Viewport* viewport_;
    LabelsDock* labels_;
    bool stroke_ = false;
    bool macroOpen_ = false;
    bool preview_ = false;
    bool poseMode_ = false;
    std::unique_ptr<render::HandleOverlay> handles_;
    render::HandleDragger* dragger_ = nullptr;
};

}  // namespace zm::gui
