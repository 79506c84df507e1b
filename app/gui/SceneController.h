#pragma once
// Keeps the 3D scene in step with the document: the base and the animal in their slots,
// recoloured after label edits and painting; turns viewport picks into segment selection
// and brush strokes into PaintFaces commands (one undo step per stroke).
#include "render/SceneTypes.h"

#include <QObject>
#include <QSet>

namespace zm::doc {
class ProjectDocument;
struct EnergyResult;
}  // namespace zm::doc
namespace zm {
struct TriangleMesh;
}
namespace zm::render {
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

signals:
    void placementChanged(bool available);
    void resultChanged(bool available);

private:
    void showSlot(int slot);
    QString idOf(int slot) const;
    void brushAt(const render::PickResult& pick);
    void brushSalience(const QString& id, const QVector<int>& faces, bool salient);

    doc::ProjectDocument* doc_;
    render::ShapeScene* scene_;
    render::Viewport* viewport_;
    LabelsDock* labels_;
    bool stroke_ = false;
    bool macroOpen_ = false;
    bool preview_ = false;
};

}  // namespace zm::gui
