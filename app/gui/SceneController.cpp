#include "gui/SceneController.h"

#include "gui/FaceFill.h"
#include "gui/LabelsDock.h"

#include "document/Commands.h"
#include "document/EnergyJob.h"
#include "document/ProjectDocument.h"
#include "render/HandleDragger.h"
#include "render/HandleOverlay.h"
#include "render/ShapeScene.h"
#include "render/Viewport.h"
#include "render/VtkOpenGLWidget.h"

#include "core/Error.h"
#include "energy/Configuration.h"

#include <QUndoStack>

#include <memory>

namespace zm::gui {

SceneController::SceneController(doc::ProjectDocument* document, render::ShapeScene* scene, render::Viewport* viewport,
                                 LabelsDock* labels, QObject* parent)
    : QObject(parent), doc_(document), scene_(scene), viewport_(viewport), labels_(labels),
      handles_(std::make_unique<render::HandleOverlay>(scene)) {
    if (viewport_->glWidget()) {
        dragger_ = new render::HandleDragger(viewport_->glWidget(), scene_, handles_.get(), this);
        connect(dragger_, &render::HandleDragger::handleDragged, this,
                [this](int h, const render::HandleOverlay::Point&, const render::HandleOverlay::Point& to) { pinHandle(h, to); });
    }
    connect(doc_, &doc::ProjectDocument::designSetupChanged, this, &SceneController::updateHandles);
    connect(doc_, &doc::ProjectDocument::baseChanged, this, [this] {
        clearEvaluation();
        showSlot(render::BaseSlot);
    });
    connect(doc_, &doc::ProjectDocument::animalChanged, this, [this] {
        clearEvaluation();
        showSlot(render::AnimalSlot);
    });
    connect(doc_, &doc::ProjectDocument::resultChanged, this, &SceneController::showResult);
    connect(doc_, &doc::ProjectDocument::shapeEdited, this, [this](const QString& id) {
        for (int slot : {int(render::BaseSlot), int(render::AnimalSlot)}) {
            if (idOf(slot) != id) continue;
            clearEvaluation();
            const zm::Shape* s = doc_->shape(id);
            if (!s) continue;
            // An up-axis change moves the shapes (layout and views): rebuild; labels and
            // painting only recolour.
            scene_->updateColors(slot, *s);
        }
    });
    connect(labels_, &LabelsDock::highlightChanged, this, [this](int slot, int segment) { scene_->setHighlight(slot, segment); });
    connect(labels_, &LabelsDock::paintModeChanged, viewport_, &render::Viewport::setPaintMode);
    connect(viewport_, &render::Viewport::facePicked, this, [this](const render::PickResult& pick) {
        if (pick.hit()) labels_->selectFace(pick.slot, pick.face);
    });
    connect(viewport_, &render::Viewport::brushPressed, this, [this](const render::PickResult& pick) {
        stroke_ = true;
        brushAt(pick);
    });
    connect(viewport_, &render::Viewport::brushMoved, this, [this](const render::PickResult& pick) {
        if (stroke_ && !labels_->fillTool()) brushAt(pick);
    });
    connect(viewport_, &render::Viewport::brushReleased, this, [this] {
        stroke_ = false;
        if (macroOpen_) doc_->undoStack()->endMacro();
        macroOpen_ = false;
    });
}

SceneController::~SceneController() = default;

void SceneController::setPoseMode(bool on) {
    poseMode_ = on;
    if (dragger_) dragger_->setEnabled(on);
    updateHandles();
}

bool SceneController::pinHandle(int handle, const std::array<double, 3>& position) {
    if (!doc_->result() || handle < 0 || handle >= handles_->count()) return false;
    doc::DesignSetup setup = doc_->designSetup();
    setup.pins[handle] = Vec3(position[0], position[1], position[2]);
    return doc_->setDesignSetup(setup, tr("Pin handle %1 of %2").arg(handle).arg(doc_->result()->animalName));
}

void SceneController::updateHandles() {
    const doc::DesignResult* r = doc_->result();
    std::vector<render::HandleOverlay::Point> points;
    std::vector<std::pair<int, int>> bones;
    if (poseMode_ && r && !preview_ && !r->configuration.isEmpty()) {
        try {
            const Configuration phi = parseConfigurationJson(r->configuration.toStdString(), "the design result");
            for (const Vec3& h : phi.animalHandles) points.push_back({h.x(), h.y(), h.z()});
        } catch (const Error&) {
            points.clear();  // an unreadable configuration: nothing to pose
        }
        // The lines between handles are the deformer's (SDK 1.3 handleEdges(): bones, lattice
        // lines, a bend deformer's axis), whatever deformer it is.
        const int n = static_cast<int>(points.size());
        for (const auto& [a, b] : r->handleEdges)
            if (a >= 0 && b >= 0 && a < n && b < n) bones.emplace_back(a, b);
    }
    std::vector<int> pinned;
    for (const auto& [h, p] : doc_->designSetup().pins)
        if (h >= 0 && h < static_cast<int>(points.size())) {
            points[static_cast<std::size_t>(h)] = {p.x(), p.y(), p.z()};
            pinned.push_back(h);
        }
    const double radius = r ? 0.012 * r->mesh.bounds().diagonal().norm() : 0;
    if (dragger_) dragger_->cancelDrag();
    handles_->setHandles(std::move(points), std::move(bones), radius);
    handles_->setPinned(pinned);
    emit poseHandlesChanged(handles_->count());
}

void SceneController::showEvaluation(const doc::EnergyResult& result) {
    if (result.status != doc::EnergyResult::Status::Ok || !result.placedAnimal) return;
    scene_->setPlacement(result.placedAnimal.get(), result.animalZones);
    scene_->setPlacementVisible(true);
    scene_->resetCamera();
    emit placementChanged(true);
}

void SceneController::showControlPreview(const zm::TriangleMesh* mesh) {
    if (!mesh) {
        if (preview_) showResult();
        return;
    }
    preview_ = true;
    scene_->setResult(mesh);
    scene_->setResultVisible(true);
    updateHandles();  // the preview is another configuration: no handles over it
    emit resultChanged(true);
}

void SceneController::showResult() {
    preview_ = false;
    const doc::DesignResult* r = doc_->result();
    const bool had = scene_->hasResult();
    scene_->setResult(r ? &r->mesh : nullptr);
    if (r || had) scene_->resetCamera();
    updateHandles();
    emit resultChanged(r != nullptr);
}

void SceneController::clearEvaluation() {
    if (!scene_->hasPlacement()) return;
    scene_->setPlacement(nullptr);
    scene_->resetCamera();
    emit placementChanged(false);
}

QString SceneController::idOf(int slot) const { return slot == render::AnimalSlot ? doc_->animalId() : doc_->baseId(); }

void SceneController::showSlot(int slot) {
    scene_->setShape(slot, doc_->shape(idOf(slot)));
    if (scene_->hasShape(render::BaseSlot) && scene_->hasShape(render::AnimalSlot)) scene_->resetCamera();
}

QVector<int> SceneController::facesUnderBrush(const render::PickResult& pick, double radiusFraction) const {
    QVector<int> faces;
    if (!pick.hit()) return faces;
    const zm::Shape* s = doc_->shape(idOf(pick.slot));
    if (!s) return faces;
    const auto p = scene_->toShapeCoordinates(pick.slot, pick.position);
    const Vec3 centre(p[0], p[1], p[2]);
    const double r = radiusFraction * s->mesh.bounds().diagonal().norm();
    for (int f = 0; f < s->mesh.faceCount(); ++f)
        if ((s->mesh.faceCentroid(f) - centre).squaredNorm() <= r * r) faces.push_back(f);
    if (faces.isEmpty() && pick.face >= 0) faces.push_back(pick.face);
    return faces;
}

void SceneController::brushAt(const render::PickResult& pick) {
    if (!pick.hit() || pick.slot != labels_->targetSlot()) return;
    const QString id = idOf(pick.slot);
    const zm::Shape* s = doc_->shape(id);
    if (!s) return;
    const QVector<int> faces = labels_->fillTool() ? fillRegion(s->mesh, s->faceSegments, pick.face)
                                                   : facesUnderBrush(pick, labels_->brushRadius());
    if (labels_->brushTarget() != LabelsDock::BrushTarget::Segment) {
        brushSalience(id, faces, labels_->brushTarget() == LabelsDock::BrushTarget::Salient);
        return;
    }
    const int segment = labels_->paintSegment();
    bool change = false;
    for (int f : faces) change = change || !s->segmented() || s->faceSegments[static_cast<std::size_t>(f)] != segment;
    if (!change) return;
    // One stroke = one undo step: the first change of a stroke opens a macro.
    if (!macroOpen_) {
        doc_->undoStack()->beginMacro(tr("Paint faces of %1 into segment %2").arg(QString::fromStdString(s->name)).arg(segment));
        macroOpen_ = true;
    }
    doc_->paintFaces(id, faces, segment);
}

void SceneController::brushSalience(const QString& id, const QVector<int>& faces, bool salient) {
    auto command = std::make_unique<doc::PaintSalienceCommand>(doc_, id, faces, salient);
    if (command->changes() == 0) return;
    if (!macroOpen_) {  // one stroke = one undo step
        const zm::Shape* s = doc_->shape(id);
        doc_->undoStack()->beginMacro(salient ? tr("Paint salience onto %1").arg(QString::fromStdString(s->name))
                                              : tr("Erase salience from %1").arg(QString::fromStdString(s->name)));
        macroOpen_ = true;
    }
    doc_->undoStack()->push(command.release());
}

}  // namespace zm::gui
